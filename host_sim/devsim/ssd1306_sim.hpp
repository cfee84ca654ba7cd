// devsim/ssd1306_sim.hpp - SSD1306 128x64 / 128x32 1-bit OLED controller.
//
// Owns: the command decoder (all parameters with D/C low), horizontal /
// vertical / page addressing with the 0x21/0x22 window and wrap-around, the
// segment remap (A0/A1) and COM scan direction (C0/C8), charge pump (8D) and
// display on; the glass of a typical module is upright at A1 + C8. Flags
// unknown commands, windows outside the RAM, and data before a window.
// visible() is rows x 128 pixels, 1 = lit.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "devsim/spi_device.hpp"

namespace fixel::devsim {

class Ssd1306Sim final : public SpiDevice {
 public:
  explicit Ssd1306Sim(unsigned rows = 64);
  void reset_line(bool asserted, uint64_t t_us) override;
  void spi_bytes(bool dc_data, const uint8_t* p, size_t n, uint64_t t_us) override;
  std::vector<uint8_t> visible() const;
  std::string display_problem() const;
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  void command_byte(uint8_t b);
  void error(const std::string& s) { if (errors_.size() < 64) errors_.push_back(s); }
  unsigned rows_;
  std::vector<uint8_t> ram_;  // 8 pages x 128 columns
  std::vector<std::string> errors_;
  bool in_reset_ = false, on_ = false, pump_ = false, seg_remap_ = false, com_dec_ = false, window_set_ = false;
  uint8_t cmd_ = 0, mode_ = 2;
  unsigned need_ = 0;
  std::vector<uint8_t> params_;
  unsigned c0_ = 0, c1_ = 127, p0_ = 0, p1_ = 7, col_ = 0, page_ = 0;
};

}  // namespace fixel::devsim
