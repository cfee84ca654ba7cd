// devsim/ssd0323_sim.hpp - SSD0323 128x64 4-bit grey OLED (lm3s6965evb).
//
// Owns: a model that behaves like QEMU's hw/display/ssd0323.c where both
// agree with the datasheet: all command parameters with D/C low, GRAM of 80
// rows x 64 bytes (two pixels per byte, left pixel in the high nibble),
// 0x15 column start/end in bytes, 0x75 row start/end, data with D/C high
// written at the pointer, which walks the window column-first (or row-first
// with remap bit 2) and wraps to the window start. Unlike QEMU, it flags
// unknown commands, windows outside the RAM (QEMU silently takes them modulo
// 64 / 80), vertical increment, and data before any window was set.
// visible() is the 128x64 image in grey4 bytes, as QEMU's screendump shows it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "devsim/spi_device.hpp"

namespace fixel::devsim {

class Ssd0323Sim final : public SpiDevice {
 public:
  Ssd0323Sim();
  void reset_line(bool asserted, uint64_t t_us) override;
  void spi_bytes(bool dc_data, const uint8_t* p, size_t n, uint64_t t_us) override;
  // 64 rows x 64 bytes: rows 0..63 of GRAM.
  std::vector<uint8_t> visible() const;
  std::string display_problem() const { return on_ ? "" : "display off (no 0xAF)"; }
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  void command_byte(uint8_t b);
  void error(const std::string& s) { if (errors_.size() < 64) errors_.push_back(s); }
  uint8_t gram_[80 * 64];
  std::vector<std::string> errors_;
  bool in_reset_ = false, on_ = false, window_set_ = false;
  uint8_t cmd_ = 0, remap_ = 0;
  unsigned cmd_len_ = 0;
  uint8_t cmd_data_[8] = {};
  unsigned col_ = 0, col_start_ = 0, col_end_ = 63, row_ = 0, row_start_ = 0, row_end_ = 79;
};

}  // namespace fixel::devsim
