// FbPanel on a frame buffer in memory, laid out as the kernel reports it
// (stride wider than the visible line, as vesafb and most drivers have):
// 16 and 32 bpp, full screen and a viewport, partial update, refused layouts.
// The same code against a real kernel: boards/fbdev/qemu_fbdev_test.cpp (driver.fbdev_qemu).
#include <cstring>
#include <vector>

#include "driver_support.hpp"
#include "fbdev/fb_panel.hpp"
#include "fixel_catch.hpp"

using namespace fixel;
using namespace fixel::boards;
using fixel::testing::gradient_frame;
using fixel::testing::push_frame;

namespace {
FbGeometry geom16(uint32_t w, uint32_t h, uint32_t stride) {
  FbGeometry g;
  g.xres = w; g.yres = h; g.bits_per_pixel = 16; g.line_length = stride;
  g.red_offset = 11; g.red_length = 5; g.green_offset = 5; g.green_length = 6; g.blue_offset = 0; g.blue_length = 5;
  return g;
}
FbGeometry geom32(uint32_t w, uint32_t h, uint32_t stride) {
  FbGeometry g;
  g.xres = w; g.yres = h; g.bits_per_pixel = 32; g.line_length = stride;
  g.red_offset = 16; g.red_length = 8; g.green_offset = 8; g.green_length = 8; g.blue_offset = 0; g.blue_length = 8;
  return g;
}
}  // namespace

TEST_CASE("fbdev: 16 and 32 bpp at the reported stride", "[fbdev]") {
  for (int bpp : {16, 32}) {
    INFO(bpp << " bpp");
    const uint32_t w = 200, h = 150, stride = w * bpp / 8 + 64;
    const FbGeometry g = bpp == 16 ? geom16(w, h, stride) : geom32(w, h, stride);
    std::vector<uint8_t> mem(stride * h, 0xAB);
    FbPanel fb(mem.data(), mem.size(), g);
    REQUIRE(fb.init() == display::BusStatus::ok);
    CHECK(fb.format() == (bpp == 16 ? PixelFormat::rgb565_le : PixelFormat::xrgb8888));
    const auto t = gradient_frame(200, 150, fb.format(), 3);
    REQUIRE(push_frame(fb, t, 7));
    size_t bad = 0;
    for (uint32_t y = 0; y < h; ++y) {
      bad += std::memcmp(mem.data() + y * stride, t.line(y), w * bpp / 8) != 0;
      for (uint32_t i = w * bpp / 8; i < stride; ++i) bad += mem[y * stride + i] != 0xAB;  // padding untouched
    }
    CHECK(bad == 0);
  }
}

TEST_CASE("fbdev: a viewport and a dirty rectangle touch only their pixels", "[fbdev]") {
  const FbGeometry g = geom16(800, 600, 1600);
  std::vector<uint8_t> mem(1600 * 600, 0);
  FbPanel fb(mem.data(), mem.size(), g, 100, 50, 240, 240);
  REQUIRE(fb.init() == display::BusStatus::ok);
  const auto a = gradient_frame(240, 240, PixelFormat::rgb565_le, 1);
  REQUIRE(push_frame(fb, a));
  const auto b = gradient_frame(240, 240, PixelFormat::rgb565_le, 2);
  fb.set_dirty(display::Rect{10, 20, 30, 40});
  REQUIRE(push_frame(fb, b));
  size_t bad = 0;
  for (uint32_t y = 0; y < 600; ++y)
    for (uint32_t x = 0; x < 800; ++x) {
      const uint8_t* p = mem.data() + y * 1600 + x * 2;
      const bool inside = x >= 100 && x < 340 && y >= 50 && y < 290;
      if (!inside) { bad += p[0] != 0 || p[1] != 0; continue; }
      const uint32_t fx = x - 100, fy = y - 50;
      const bool dirty = fx >= 10 && fx < 40 && fy >= 20 && fy < 60;
      bad += std::memcmp(p, (dirty ? b : a).line(fy) + fx * 2, 2) != 0;
    }
  CHECK(bad == 0);
}

TEST_CASE("fbdev: layouts fixel does not render are refused with the reason", "[fbdev]") {
  FbGeometry g = geom16(320, 240, 640);
  g.bits_per_pixel = 24;
  std::vector<uint8_t> mem(640 * 240);
  FbPanel fb(mem.data(), mem.size(), g);
  CHECK(fb.init() == display::BusStatus::protocol);
  CHECK(fb.error().find("24 bpp") != std::string::npos);
  FbPanel small(mem.data(), 100, geom16(320, 240, 640));
  CHECK(small.init() == display::BusStatus::protocol);
  FbPanel outside(mem.data(), mem.size(), geom16(320, 240, 640), 300, 0, 100, 100);
  CHECK(outside.init() == display::BusStatus::protocol);
  CHECK_FALSE(push_frame(outside, gradient_frame(100, 100, PixelFormat::rgb565_le)));
}
