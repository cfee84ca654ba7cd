// fixel/display/ssd0323.hpp - driver for the SSD0323 128x64 4-bit grey OLED
// (the OSRAM Pictiva panel of the lm3s6965evb, which QEMU emulates).
//
// Owns: its init sequence, and the 0x15 (column start/end, in bytes of two
// pixels) / 0x75 (row start/end) window with the data stream of grey4 lines
// (two pixels per byte, left pixel in the high nibble). All command
// parameters travel with D/C low; only GRAM data has D/C high. The remap
// byte keeps horizontal address increment (bit 2 clear): QEMU and the
// controller then wrap column -> row exactly like the driver streams.
// Rotation 0 only (QEMU does not model the remap bits). A dirty rectangle is
// widened to whole bytes (even x).
#pragma once
#include <stdint.h>

#include "fixel/display/bus.hpp"
#include "fixel/display/panel.hpp"

namespace fixel::display {

namespace ssd0323 {
constexpr uint8_t SET_COLUMN = 0x15;
constexpr uint8_t SET_ROW = 0x75;
constexpr uint8_t SET_REMAP = 0xA0;
constexpr uint8_t DISPLAY_ON = 0xAF;
constexpr uint8_t DISPLAY_OFF = 0xAE;
constexpr uint8_t kRemap = 0x52;  // nibble order, COM remap, COM split; horizontal increment
}  // namespace ssd0323

class Ssd0323Panel final : public BusPanel {
 public:
  explicit Ssd0323Panel(Bus& bus) noexcept : BusPanel(bus) {}
  BusStatus init() noexcept override;
  uint16_t width() const noexcept override { return 128; }
  uint16_t height() const noexcept override { return 64; }
  PixelFormat format() const noexcept override { return PixelFormat::grey4; }
  bool begin_frame(const FrameInfo& info) noexcept override;
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override;

 private:
  size_t stride_ = 0;
};

}  // namespace fixel::display
