// micro:bit: streams a 240x240 RGB565 fw::pattern::rgb565 frame line by line
// over semihosting (big-endian pixels, as SPI panels take them), reports its
// memory use, and exits 0. The test reassembles and compares the frame.
#include "line_out.hpp"
#include "runtime.hpp"
#include "test_pattern.hpp"

int main() {
  constexpr int kW = 240, kH = 240;
  uint8_t line[kW * 2];
  fw::frame_begin("pattern", kW, kH, "rgb565be");
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const uint16_t p = fw::pattern::rgb565(x, y, kW, kH);
      line[2 * x] = static_cast<uint8_t>(p >> 8);
      line[2 * x + 1] = static_cast<uint8_t>(p & 0xFF);
    }
    fw::line_out(y, line, sizeof line);
  }
  fw::frame_end("pattern");
  fw::report_memory();
  return 0;
}
