// lm3s6965evb: the same grey4 test pattern as oled_pattern.cpp, but streamed
// through the portable SSD0323 driver (fixel/display/ssd0323.hpp) as a line
// sink, on the board's Bus glue: proves driver + glue against QEMU's OLED.
#include "fixel/display/ssd0323.hpp"
#include "lm3s6965evb/oled_panel_bus.hpp"
#include "runtime.hpp"
#include "semihost.hpp"
#include "test_pattern.hpp"

int main() {
  fw::lm3s::OledPanelBus bus;
  fixel::display::Ssd0323Panel panel(bus);
  if (panel.init() != fixel::display::BusStatus::ok) return 10;
  fixel::FrameInfo info;
  info.width = 128;
  info.height = 64;
  info.format = fixel::PixelFormat::grey4;
  info.max_band_lines = 1;
  info.stride = 64;
  if (!panel.begin_frame(info)) return 11;
  uint8_t row[64];
  for (int y = 0; y < 64; ++y) {
    for (int b = 0; b < 64; ++b)
      row[b] = static_cast<uint8_t>((fw::pattern::grey4(2 * b, y) << 4) | fw::pattern::grey4(2 * b + 1, y));
    if (!panel.write_lines(static_cast<uint16_t>(y), 1, row)) return 12;
  }
  panel.end_frame(true);
  if (panel.last_status() != fixel::display::BusStatus::ok) return 13;
  fw::frame_done_and_idle();
}
