// The scene fixel-fbdev-demo renders into a real kernel's /dev/fb0
// (boards/fbdev/fb_scene.hpp, checked against the screendump by
// driver.fbdev_qemu) is host_sim's default.json at 800x600: its render equals
// render_fixed's frame of that scene file at that size byte for byte, so the
// QEMU test compares a real scene, not a test pattern. And the guest's path,
// the scene through FbPanel on a frame buffer laid out as vesafb reports it
// (16 bpp, stride 1600) or wider / 32 bpp, writes exactly that frame.
#include <cstring>
#include <set>
#include <vector>

#include "fbdev/fb_panel.hpp"
#include "fbdev/fb_scene.hpp"
#include "fixel/framebuffer.hpp"
#include "fixel_catch.hpp"
#include "src/renderers.hpp"

using namespace fixel;
using namespace fixel::boards;

namespace {

std::vector<uint8_t> memory_render(PixelFormat f, RenderStats* st) {
  std::vector<uint8_t> px;
  REQUIRE(fbscene::render_to_memory(f, &px, st));
  return px;
}

FbGeometry geometry(uint32_t bpp, uint32_t stride) {
  FbGeometry g;
  g.xres = 800, g.yres = 600, g.bits_per_pixel = bpp, g.line_length = stride;
  if (bpp == 16) {
    g.red_offset = 11, g.red_length = 5, g.green_offset = 5, g.green_length = 6, g.blue_length = 5;
  } else {
    g.red_offset = 16, g.red_length = 8, g.green_offset = 8, g.green_length = 8, g.blue_length = 8;
  }
  return g;
}

}  // namespace

TEST_CASE("the fbdev demo scene is default.json at 800x600, as fixel-sim renders it",
          "[fbdev][scene]") {
  CHECK(fbscene::width() == 800);
  CHECK(fbscene::height() == 600);
  CHECK(fbscene::generated_format() == PixelFormat::rgb565_le);
  RenderStats st{};
  const auto got = memory_render(PixelFormat::rgb565_le, &st);
  CHECK(st.capacity_dropped == 0);
  CHECK(st.bad_index == 0);
  CHECK(st.pixels_covered > 100000);  // the sphere, the torus and the floor, not an empty frame

  host::LoadedScene ls =
      host::load_scene_and_meshes(std::string(FIXEL_SOURCE_DIR) + "/host_sim/scenes/default.json");
  ls.scene.width = 800;
  ls.scene.height = 600;
  ls.scene.format = PixelFormat::rgb565_le;
  const host::RenderOutput want = host::render_fixed(ls, PixelFormat::rgb565_le);
  REQUIRE(want.packed.size() == got.size());
  size_t bad = 0;
  for (size_t i = 0; i < got.size(); ++i) bad += got[i] != want.packed[i];
  CHECK(bad == 0);
  CHECK(want.stats.at("pixels_covered") == long{st.pixels_covered});

  std::set<uint16_t> colours;
  for (size_t i = 0; i + 1 < got.size(); i += 2)
    colours.insert(static_cast<uint16_t>(got[i] | got[i + 1] << 8));
  CHECK(colours.size() > 200);  // shaded, not flat fills (443 when written)
}

TEST_CASE("the demo's path: the scene through FbPanel lands exactly at the frame buffer's stride",
          "[fbdev][scene]") {
  struct Layout {
    uint32_t bpp, stride;
  };
  for (const Layout l : {Layout{16, 1600}, Layout{16, 1664}, Layout{32, 3200}, Layout{32, 3328}}) {
    INFO(l.bpp << " bpp, stride " << l.stride);
    std::vector<uint8_t> mem(size_t(l.stride) * 600, 0x5A);
    FbPanel panel(mem.data(), mem.size(), geometry(l.bpp, l.stride), 0, 0, fbscene::width(),
                  fbscene::height());
    REQUIRE(panel.init() == display::BusStatus::ok);
    RenderStats st{};
    REQUIRE(fbscene::render(panel, panel.format(), &st));
    const auto want = memory_render(panel.format(), nullptr);
    const size_t lb = line_bytes(panel.format(), 800);
    size_t bad_lines = 0, padding = 0;
    for (uint32_t y = 0; y < 600; ++y) {
      bad_lines += std::memcmp(mem.data() + size_t(y) * l.stride, want.data() + y * lb, lb) != 0;
      for (size_t i = lb; i < l.stride; ++i) padding += mem[size_t(y) * l.stride + i] != 0x5A;
    }
    CHECK(bad_lines == 0);
    CHECK(padding == 0);
  }
}
