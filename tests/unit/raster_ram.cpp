// S1 (48 x 24 sphere, 240 x 240 RGB565, one line at a time) fits the 16 KiB renderer RAM
// budget, measured from the stats, and shades every covered pixel exactly once.
#include <cstdlib>

#include "fixel_catch.hpp"
#include "raster_support.hpp"
#include "src/image.hpp"

using namespace rtest;

namespace {

RendererLimits s1_limits(const Scene& s) {
  RendererLimits l;
  l.max_width = 240;
  l.max_height = 240;
  l.max_band_lines = 1;
  l.max_bytes_per_pixel = 2;  // RGB565
  l.max_vertices = s.objects[0].mesh->vertex_count;
  l.max_triangles = s.objects[0].mesh->triangle_count;
  l.max_active = 48;
  l.max_pending = 640;  // > the 594 triangles S1 draws: one pass over the triangle list
  l.max_objects = 1;
  return l;
}

// Optional: FIXEL_DUMP_DIR=<dir> writes the frames as PNG for a human to look at.
void maybe_dump(const Frame& f, const RenderTarget& t, const char* name) {
  const char* dir = std::getenv("FIXEL_DUMP_DIR");
  if (dir == nullptr) return;
  fixel::host::Image img(t.width, t.height);
  const size_t stride = line_bytes(t.format, t.width);
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const PixelRgb8 c = unpack_pixel(t.format, f.pixels.data() + y * stride, static_cast<uint32_t>(x));
      img.at(x, y) = {c.r, c.g, c.b};
    }
  fixel::host::write_png(std::string(dir) + "/" + name + ".png", img);
}

}  // namespace

TEST_CASE("S1 at 240x240 RGB565 needs at most 16 KiB of renderer RAM") {
  for (Shading mode : {Shading::flat, Shading::gouraud, Shading::phong}) {
    S1 s1(mode);
    RenderTarget t;
    t.format = PixelFormat::rgb565_be;
    const RendererLimits lim = s1_limits(s1.scene);
    const Frame f = render(s1.scene, t, lim);
    INFO("mode " << static_cast<int>(mode) << " ram_bytes " << f.stats.ram_bytes << " active_peak "
                 << f.stats.active_peak << " covered " << f.stats.pixels_covered);
    REQUIRE(f.ok);
    CHECK(f.stats.ram_bytes <= 16384u);
    CHECK(f.stats.ram_bytes >= Renderer::arena_bytes(lim) - 8);  // computed from the real sizes
    CHECK(f.stats.capacity_dropped == 0);
    CHECK(f.stats.active_peak <= lim.max_active);
    CHECK(f.stats.pixels_covered > 25000u);  // the sphere covers ~ pi * 100^2 pixels
    CHECK(f.stats.pixels_shaded == f.stats.pixels_covered);
    CHECK(f.stats.triangles_in == 2208u);
    CHECK(f.stats.triangles_in == f.stats.triangles_culled + f.stats.triangles_drawn +
                                      f.stats.bad_index + f.stats.capacity_dropped);
    CHECK(f.stats.triangles_drawn > 500u);
    CHECK(f.stats.triangles_clipped == 0);
    static const char* names[] = {"s1_flat", "s1_gouraud", "s1_phong"};
    maybe_dump(f, t, names[static_cast<int>(mode)]);
  }
}

TEST_CASE("compact screen cache: same frame and stats, 2 bytes less per vertex") {
  for (Shading mode : {Shading::gouraud, Shading::phong}) {
    S1 s1(mode);
    RenderTarget t;
    t.format = PixelFormat::rgb565_be;
    RendererLimits lim = s1_limits(s1.scene);
    const Frame a = render(s1.scene, t, lim);
    lim.compact_cache = true;
    const Frame b = render(s1.scene, t, lim);
    REQUIRE(a.ok);
    REQUIRE(b.ok);
    INFO("ram_bytes xy " << a.stats.ram_bytes << " compact " << b.stats.ram_bytes);
    CHECK(a.pixels == b.pixels);
    CHECK(b.stats.ram_bytes + 2 * 1106 - 8 <= a.stats.ram_bytes);
    CHECK(b.stats.ram_bytes <= 14336u);  // leaves >= 2 KiB of a 16 KiB MCU for stack and I/O
    CHECK(a.stats.triangles_culled == b.stats.triangles_culled);
    CHECK(a.stats.triangles_drawn == b.stats.triangles_drawn);
    CHECK(a.stats.degenerate == b.stats.degenerate);
    CHECK(a.stats.pixels_covered == b.stats.pixels_covered);
    CHECK(b.stats.pixels_shaded == b.stats.pixels_covered);
    CHECK(a.stats.active_peak == b.stats.active_peak);
  }
}

TEST_CASE("a shorter pending list: more passes over the triangles, the same frame and stats") {
  for (Shading mode : {Shading::gouraud, Shading::phong}) {
    S1 s1(mode);
    RenderTarget t;
    t.format = PixelFormat::rgb565_be;
    for (bool compact : {false, true}) {
      RendererLimits lim = s1_limits(s1.scene);
      lim.compact_cache = compact;
      lim.max_pending = 0;  // every triangle: one pass
      const Frame a = render(s1.scene, t, lim);
      REQUIRE(a.ok);
      for (uint16_t pending : {uint16_t{1}, uint16_t{48}, uint16_t{100}, uint16_t{640}}) {
        lim.max_pending = pending;  // 1 is raised to max_active (48)
        const Frame b = render(s1.scene, t, lim);
        INFO("compact " << compact << " max_pending " << pending << " ram_bytes " << b.stats.ram_bytes);
        REQUIRE(b.ok);
        CHECK(a.pixels == b.pixels);
        CHECK(b.stats.ram_bytes + 2 * (2208 - (pending < 48 ? 48 : pending)) == a.stats.ram_bytes);
        CHECK(a.stats.triangles_in == b.stats.triangles_in);
        CHECK(a.stats.triangles_culled == b.stats.triangles_culled);
        CHECK(a.stats.triangles_drawn == b.stats.triangles_drawn);
        CHECK(a.stats.degenerate == b.stats.degenerate);
        CHECK(b.stats.capacity_dropped == 0);
        CHECK(a.stats.pixels_covered == b.stats.pixels_covered);
        CHECK(a.stats.active_peak == b.stats.active_peak);
      }
    }
  }
}

TEST_CASE("the vertex shading cache changes neither the frame nor the stats, only the RAM") {
  // S1 as it is, with the camera so close that the near plane clips the sphere, and with a
  // second object on the same mesh (the cache is indexed by vertex across objects); some
  // normals zeroed, so those vertices take the face normal, which is never cached.
  for (int variant = 0; variant < 3; ++variant) {
    for (Shading mode : {Shading::gouraud, Shading::phong}) {
      S1 s1(mode);
      for (size_t i = 0; i < s1.mesh->core.normals.size(); i += 37) s1.mesh->core.normals[i] = {};
      s1.mesh->mesh = s1.mesh->core.view();
      SceneObject two[2] = {s1.obj, s1.obj};
      if (variant == 1) {
        s1.scene.camera = make_camera(look_at({0.1, 0.05, 1.3}, {0, 0, 0}, {0, 1, 0}), 240, 90, 0.35, 100);
      } else if (variant == 2) {
        two[0].model = translate_scale(-0.6, 0, 0, s1.mesh->scale * 0.5);
        two[1].model = translate_scale(0.6, 0.1, -0.2, s1.mesh->scale * 0.5);
        s1.scene.objects = two;
        s1.scene.object_count = 2;
      }
      RenderTarget t;
      t.format = PixelFormat::rgb565_be;
      RendererLimits lim;
      lim.max_active = 254;
      lim.shade_cache = 0;
      const Frame a = render(s1.scene, t, lim);
      REQUIRE(a.ok);
      INFO("variant " << variant << " drawn " << a.stats.triangles_drawn << " clipped "
                      << a.stats.triangles_clipped << " zero normals " << a.stats.zero_normals);
      CHECK(a.stats.zero_normals > 0);
      if (variant == 1) CHECK(a.stats.triangles_clipped > 0);
      for (uint16_t slots : {uint16_t{1}, uint16_t{3}, uint16_t{64}, uint16_t{4096}}) {
        lim.shade_cache = slots;
        const Frame b = render(s1.scene, t, lim);
        INFO("variant " << variant << " mode " << static_cast<int>(mode) << " slots " << slots);
        REQUIRE(b.ok);
        CHECK(a.pixels == b.pixels);
        const uint32_t pow2 = slots == 3 ? 2u : slots;  // rounded down to a power of two
        CHECK(b.stats.ram_bytes == a.stats.ram_bytes + (12u * pow2 + 7u) / 8u * 8u);  // 12 B a slot, padded to 8
        CHECK(a.stats.triangles_drawn == b.stats.triangles_drawn);
        CHECK(a.stats.triangles_clipped == b.stats.triangles_clipped);
        CHECK(a.stats.zero_normals == b.stats.zero_normals);
        CHECK(a.stats.pixels_covered == b.stats.pixels_covered);
        CHECK(b.stats.pixels_shaded == b.stats.pixels_covered);
      }
    }
  }
}
