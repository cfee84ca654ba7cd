// devsim/ssd1351_sim.hpp - SSD1351 128x128 RGB OLED controller + glass.
//
// Owns: the command decoder (parameters with D/C high), the command lock
// (A2, B1, B3, BB, BE, C1 are refused until FD B1), the 0x15/0x75 window
// with horizontal or vertical address increment and wrap-around, the remap
// byte (column remap, COM scan direction, colour order, 65k colour depth)
// and the glass of a typical module (upright at remap 0x74: glass row =
// 127 - COM). Flags wrong parameter counts, data before a command, locked
// commands, windows outside 0..127, non-65k colour depth, commands during the
// reset delay.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "devsim/spi_device.hpp"

namespace fixel::devsim {

class Ssd1351Sim final : public SpiDevice {
 public:
  Ssd1351Sim();
  void reset_line(bool asserted, uint64_t t_us) override;
  void spi_bytes(bool dc_data, const uint8_t* p, size_t n, uint64_t t_us) override;
  // 128x128 RGB565 values as the glass shows them, row-major.
  std::vector<uint16_t> visible() const;
  std::string display_problem() const;
  const std::vector<std::string>& errors() const { return errors_; }
  uint8_t remap() const { return remap_; }

 private:
  void begin(uint8_t cmd, uint64_t t);
  void end();
  void param(uint8_t b);
  void pixel(uint8_t b);
  void error(const std::string& s) { if (errors_.size() < 64) errors_.push_back(s); }
  std::vector<uint16_t> ram_;
  std::vector<std::string> errors_;
  bool in_reset_ = false, have_cmd_ = false, writing_ = false, on_ = false, unlocked_ = false;
  uint64_t ready_at_ = 0;
  uint8_t cmd_ = 0, remap_ = 0x40, hi_ = 0;
  bool have_hi_ = false;
  std::vector<uint8_t> params_;
  uint8_t c0_ = 0, c1_ = 127, r0_ = 0, r1_ = 127, col_ = 0, row_ = 0;
};

}  // namespace fixel::devsim
