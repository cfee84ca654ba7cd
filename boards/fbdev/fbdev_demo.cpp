// fixel-fbdev-demo: the statically linked program the fbdev test runs inside a
// real Linux kernel (qemu-system-x86_64, vesafb 800x600x16). It opens the
// frame buffer, takes the console off the screen, and renders the demo scene
// (fb_scene.hpp: host_sim/scenes/default.json at 800x600) with the
// fixed-point core, line by line through FbPanel (the fbdev board glue's line
// sink) straight into the mapped frame buffer at its reported stride. Then it
// prints "FIXEL-FB-DONE <w> <h> <bpp> <stride> <covered> <triangles>" on the
// console and waits, so that the host can take a screendump and compare it
// with its own render of the same scene (qemu_fbdev_test.cpp).
//   usage: fixel-fbdev-demo [/dev/fbN]
#include <unistd.h>

#include <cstdio>

#include "fbdev/fb_device.hpp"
#include "fbdev/fb_panel.hpp"
#include "fbdev/fb_scene.hpp"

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
  const auto& g = fb->geometry();
  if (g.xres < boards::fbscene::width() || g.yres < boards::fbscene::height()) {
    std::printf("FIXEL-FB-ERROR %ux%u screen is smaller than the %ux%u scene\n", g.xres, g.yres,
                unsigned{boards::fbscene::width()}, unsigned{boards::fbscene::height()});
    return 1;
  }
  fb->hide_console();
  // The scene's size at the screen's origin (the whole screen in the test's 800x600 mode).
  boards::FbPanel panel(fb->memory(), fb->size(), g, 0, 0, boards::fbscene::width(),
                        boards::fbscene::height());
  if (panel.init() != display::BusStatus::ok) {
    std::printf("FIXEL-FB-ERROR %s\n", panel.error().c_str());
    return 1;
  }
  RenderStats rs{};
  if (!boards::fbscene::render(panel, panel.format(), &rs)) {
    char why[160];
    describe_failure(rs, why, sizeof why);
    std::printf("FIXEL-FB-ERROR frame incomplete: %s (%s)\n", why, panel.error().c_str());
    return 1;
  }
  std::printf("FIXEL-FB-DONE %u %u %u %u %u %u\n", g.xres, g.yres, g.bits_per_pixel, g.line_length,
              unsigned{rs.pixels_covered}, unsigned{rs.triangles_drawn});
  std::fflush(stdout);
  for (;;) pause();
}
