// host_sim/show/real_board.hpp - a board of boards.json on its real host transport.
//
// Owns: opening the transport a board names (spidev + libgpiod lines, FT232H
// over libusb, GUD over libusb, /dev/fbN) with a clear error when it is
// absent, not permitted or not built in, putting the board's panel driver on
// it, and recovery between frames (re-init after an FT232H reconnect, reopen
// of a GUD device).
#pragma once
#include <memory>
#include <string>

#include "common/board_desc.hpp"
#include "fixel/display/panel.hpp"

namespace fixel::boards {

class RealBoard {
 public:
  virtual ~RealBoard() = default;
  virtual display::Panel& panel() = 0;
  // Called after a failed frame: reconnect / re-init where that is sensible.
  // Returns false when the board is gone for good.
  virtual bool recover() = 0;
  virtual uint64_t wire_bytes() const = 0;
  virtual std::string last_error() const = 0;
};

// Throws BoardError with the reason when the board cannot be opened.
std::unique_ptr<RealBoard> open_real_board(const BoardDesc& d);

}  // namespace fixel::boards
