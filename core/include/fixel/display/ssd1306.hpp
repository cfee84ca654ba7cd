// fixel/display/ssd1306.hpp - driver for the SSD1306 128x64 / 128x32 1-bit OLED.
//
// Owns: its init sequence (charge pump on, horizontal addressing mode), the
// segment/COM remap per rotation (0 or 2; the controller cannot exchange
// axes), and the page conversion: the renderer's mono1 lines (x = 0 in bit 7)
// are collected eight at a time into one page, where each byte holds a column
// of eight pixels, top pixel in bit 0. A dirty rectangle is widened to whole
// pages (multiples of 8 rows). All parameters travel with D/C low.
#pragma once
#include <stdint.h>

#include "fixel/display/bus.hpp"
#include "fixel/display/panel.hpp"

namespace fixel::display {

namespace ssd1306 {
constexpr uint8_t SET_COLUMN_ADDR = 0x21;
constexpr uint8_t SET_PAGE_ADDR = 0x22;
constexpr uint8_t SEG_REMAP_OFF = 0xA0;
constexpr uint8_t SEG_REMAP_ON = 0xA1;
constexpr uint8_t COM_SCAN_INC = 0xC0;
constexpr uint8_t COM_SCAN_DEC = 0xC8;
}  // namespace ssd1306

class Ssd1306Panel final : public BusPanel {
 public:
  Ssd1306Panel(Bus& bus, uint8_t rotation, uint16_t rows = 64) noexcept;
  BusStatus init() noexcept override;
  uint16_t width() const noexcept override { return 128; }
  uint16_t height() const noexcept override { return rows_; }
  PixelFormat format() const noexcept override { return PixelFormat::mono1; }
  bool begin_frame(const FrameInfo& info) noexcept override;
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override;

 private:
  bool flipped_;
  uint16_t rows_;
  size_t stride_ = 0;
  uint8_t page_[128] = {};  // one page being assembled (RAM: 128 bytes)
};

}  // namespace fixel::display
