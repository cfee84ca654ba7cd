// lm3s6965evb: draws fw::pattern::grey4 on the SSD0323 through SSI0 + GPIO C7,
// then signals the test, which compares QEMU's screendump with the pattern.
#include "lm3s6965evb/oled_bus.hpp"
#include "runtime.hpp"
#include "test_pattern.hpp"


int main() {
  using namespace fw::lm3s;
  oled_bus_init();
  // Display off, remap (horizontal address increment), start line 0,
  // offset 0, normal mode, 64 rows multiplex, display on; then the window:
  // columns 0..63 (bytes, two pixels each), rows 0..63.
  static const uint8_t kInit[] = {0xAE, 0xA0, 0x52, 0xA1, 0x00, 0xA2, 0x00, 0xA4,
                                  0xA8, 0x3F, 0xAF, 0x15, 0x00, 0x3F, 0x75, 0x00, 0x3F};
  oled_write(false, kInit, sizeof kInit);
  uint8_t row[64];
  for (int y = 0; y < 64; ++y) {
    for (int b = 0; b < 64; ++b) {
      // High nibble is the left pixel.
      row[b] = static_cast<uint8_t>((fw::pattern::grey4(2 * b, y) << 4) | fw::pattern::grey4(2 * b + 1, y));
    }
    oled_write(true, row, sizeof row);
  }
  fw::frame_done_and_idle();
}
