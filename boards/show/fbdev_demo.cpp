// fixel-fbdev-demo: the statically linked program the fbdev test runs inside
// a real Linux kernel (qemu-system-x86_64, vesafb). It opens /dev/fb0, takes
// the console off the screen, streams a test frame through FbPanel (the same
// line-sink path the renderer uses), prints "FIXEL-FB-DONE <w> <h> <bpp>
// <stride>" on the console and waits, so the host can take a screendump.
// The frame is fixel::testing's gradient pattern, computed identically on the
// host: see tests/driver/fbdev_qemu.cpp.
#include <unistd.h>

#include <cstdio>
#include <vector>

#include "fbdev/fb_device.hpp"
#include "fbdev/fb_panel.hpp"
#include "fixel/pixel_format.hpp"

using namespace fixel;

int main(int argc, char** argv) {
  const char* dev = argc > 1 ? argv[1] : "/dev/fb0";
  display::BusStatus st;
  std::string why;
  auto fb = boards::FbDevice::open(dev, &st, &why);
  if (!fb) {
    std::printf("FIXEL-FB-ERROR %s\n", why.c_str());
    return 1;
  }
  fb->hide_console();
  const auto& g = fb->geometry();
  boards::FbPanel panel(fb->memory(), fb->size(), g);
  if (panel.init() != display::BusStatus::ok) {
    std::printf("FIXEL-FB-ERROR %s\n", panel.error().c_str());
    return 1;
  }
  // Pattern (same formula as the host side of the test): r = x, g = y, b = x ^ y, scaled.
  const uint32_t w = panel.width(), h = panel.height();
  const size_t lb = line_bytes(panel.format(), w);
  std::vector<uint8_t> band(lb * 8);
  std::vector<PixelRgb8> px(w);
  FrameInfo info{static_cast<uint16_t>(w), static_cast<uint16_t>(h), panel.format(), 8, lb};
  if (!panel.begin_frame(info)) { std::printf("FIXEL-FB-ERROR frame refused\n"); return 1; }
  for (uint32_t y0 = 0; y0 < h; y0 += 8) {
    const uint32_t n = y0 + 8 > h ? h - y0 : 8;
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t y = y0 + i;
      for (uint32_t x = 0; x < w; ++x)
        px[x] = PixelRgb8{static_cast<uint8_t>(x * 255 / (w - 1)), static_cast<uint8_t>(y * 255 / (h - 1)),
                          static_cast<uint8_t>((x ^ y) & 0xFF)};
      pack_span(panel.format(), px.data(), w, band.data() + i * lb, 0, y, false);
    }
    panel.write_lines(static_cast<uint16_t>(y0), static_cast<uint16_t>(n), band.data());
  }
  panel.end_frame(true);
  std::printf("FIXEL-FB-DONE %u %u %u %u\n", g.xres, g.yres, g.bits_per_pixel, g.line_length);
  std::fflush(stdout);
  for (;;) pause();
}
