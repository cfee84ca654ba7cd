// versatilepb: fills a 320x240 RGB565 frame buffer with fw::pattern::rgb565
// and has the PL110 scan it out; the test compares QEMU's screendump.
#include "runtime.hpp"
#include "test_pattern.hpp"
#include "versatilepb/pl110.hpp"

namespace {
using namespace fw::versatilepb;
alignas(8) uint16_t g_frame[kLcdWidth * kLcdHeight];
}  // namespace

int main() {
  for (int y = 0; y < kLcdHeight; ++y)
    for (int x = 0; x < kLcdWidth; ++x) g_frame[y * kLcdWidth + x] = fw::pattern::rgb565(x, y, kLcdWidth, kLcdHeight);
  pl110_init(g_frame);
  fw::frame_done_and_idle();
}
