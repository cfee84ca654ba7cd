// fixel/display/ssd1351.hpp - driver for the SSD1351 128x128 RGB565 OLED.
//
// Owns: its init sequence (with the 0xFD command-lock unlock the datasheet
// requires before A2/B1/B3/BB/BE/C1), the remap byte per rotation, and
// 0x15/0x75/0x5C window streaming. Parameters travel with D/C high.
// Remap (command 0xA0): bit0 vertical address increment, bit1 column remap,
// bit2 colour order C-B-A, bit4 COM scan reversed, bit5 COM split, bits 7..6
// colour depth (01 = 65k). A module's glass is wired so that 0x74 is upright;
// rotations add vertical increment and column remap, and flip the COM scan.
#pragma once
#include <stdint.h>

#include "fixel/display/bus.hpp"
#include "fixel/display/init_seq.hpp"
#include "fixel/display/panel.hpp"

namespace fixel::display {

namespace ssd1351 {
constexpr uint8_t SET_COLUMN = 0x15;
constexpr uint8_t SET_ROW = 0x75;
constexpr uint8_t WRITE_RAM = 0x5C;
constexpr uint8_t SET_REMAP = 0xA0;
constexpr uint8_t COMMAND_LOCK = 0xFD;
constexpr uint8_t DISPLAY_ON = 0xAF;
constexpr uint8_t DISPLAY_OFF = 0xAE;
}  // namespace ssd1351

class Ssd1351Panel final : public BusPanel {
 public:
  Ssd1351Panel(Bus& bus, uint8_t rotation, uint16_t rows = 128) noexcept;
  BusStatus init() noexcept override;
  uint16_t width() const noexcept override { return vertical() ? rows_ : 128; }
  uint16_t height() const noexcept override { return vertical() ? 128 : rows_; }
  PixelFormat format() const noexcept override { return PixelFormat::rgb565_be; }
  bool begin_frame(const FrameInfo& info) noexcept override;
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override;
  uint8_t remap() const noexcept;

 private:
  bool vertical() const noexcept { return (rotation_ & 1u) != 0; }
  uint8_t rotation_;
  uint16_t rows_;
  size_t stride_ = 0;
};

}  // namespace fixel::display
