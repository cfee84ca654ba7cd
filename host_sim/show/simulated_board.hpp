// host_sim/show/simulated_board.hpp - a board of boards.json on device simulators.
//
// Owns: building, for a board description, its real panel driver on the
// simulated link of its transport: spidev-like boards on SimBus into the
// panel simulator, FT232H boards through the MPSSE simulator, GUD boards on
// the GUD device simulator, fbdev on an 800x600x16 memory frame buffer; and
// reading back what the glass shows, un-rotated into the frame's coordinates
// and packed in the frame's format, so it compares byte for byte with the
// rendered frame. fixel-sim panel and fixel-show --sim use it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/board_desc.hpp"
#include "fixel/display/panel.hpp"

namespace fixel::boards {

class SimulatedBoard {
 public:
  virtual ~SimulatedBoard() = default;
  virtual display::Panel& panel() = 0;
  // What the viewer sees, in frame orientation, line_bytes(format, width) per line.
  virtual std::vector<uint8_t> shown_frame() const = 0;
  // Protocol errors every simulator on the path reported, and why the glass is dark (if it is).
  virtual std::vector<std::string> errors() const = 0;
  virtual std::string display_problem() const = 0;
  // Bytes the link carried (SPI bytes, or USB bytes for FT232H / GUD).
  virtual uint64_t wire_bytes() const = 0;
};

// False for the boards that only firmware drives (MCU transports other than the lm3s6965evb's
// SSD0323, which has a device simulator).
bool has_simulated_path(const BoardDesc& d);

// Throws BoardError when the board has no simulated path (has_simulated_path is false).
std::unique_ptr<SimulatedBoard> make_simulated_board(const BoardDesc& d);

}  // namespace fixel::boards
