// geometry_pass hands out exactly the screen triangles the renderer rasterises: the same
// counts, the same coverage (through the published fill rule), oriented, with source
// weights that reproduce clipped vertices.
#include <vector>

#include "fixel_catch.hpp"
#include "raster_support.hpp"

using namespace rtest;

namespace {

struct Collected {
  std::vector<GeometryTriangle> tris;
};
void collect(void* ctx, const GeometryTriangle& t) { static_cast<Collected*>(ctx)->tris.push_back(t); }

std::vector<int> mask_of(const std::vector<GeometryTriangle>& tris, int w, int h) {
  std::vector<int> m(static_cast<size_t>(w * h), 0);
  for (const auto& g : tris) {
    const TriangleEdges e = make_edges(g.screen);
    for (int y = 0; y < h; ++y) {
      int32_t x0 = 0, x1 = 0;
      if (row_span(e, y, 0, w, &x0, &x1))
        for (int x = x0; x < x1; ++x) ++m[static_cast<size_t>(y * w + x)];
    }
  }
  return m;
}

void check_same_coverage(const Scene& s, const RenderTarget& t, RendererLimits lim = {}) {
  Collected c;
  RenderStats gs;
  REQUIRE(geometry_pass(s, t, collect, &c, &gs));
  Scene bg = s;
  bg.background = {1, 2, 3};
  const Frame f = render(bg, t, lim);
  REQUIRE(f.ok);
  CHECK(gs.triangles_in == f.stats.triangles_in);
  CHECK(gs.triangles_drawn == f.stats.triangles_drawn);
  CHECK(gs.triangles_culled == f.stats.triangles_culled);
  CHECK(gs.triangles_clipped == f.stats.triangles_clipped);
  for (const auto& g : c.tris) CHECK(signed_area2(g.screen.v[0], g.screen.v[1], g.screen.v[2]) > 0);
  const auto m = mask_of(c.tris, t.width, t.height);
  int mismatch = 0;
  uint32_t covered = 0;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const uint8_t* p = px888(f, t.width, x, y);
      const bool drawn = !(p[0] == 1 && p[1] == 2 && p[2] == 3);
      const int n = m[static_cast<size_t>(y * t.width + x)];
      covered += n > 0;
      if (drawn != (n > 0)) ++mismatch;
    }
  CHECK(mismatch == 0);
  CHECK(covered == f.stats.pixels_covered);
}

}  // namespace

TEST_CASE("geometry_pass matches the renderer on S1") {
  S1 s1(Shading::phong, 96);
  RenderTarget t;
  t.width = 96;
  t.height = 96;
  t.format = PixelFormat::rgb888;
  check_same_coverage(s1.scene, t);
}

TEST_CASE("geometry_pass matches the renderer through the near plane, with source weights") {
  auto plane = core_of(fixel::host::make_plane(16.0, 6));
  auto mat = emissive(0.3, 0.3, 0.9);
  SceneObject o;
  o.mesh = &plane->mesh;
  o.model = translate_scale(0, -0.5, 0, plane->scale);
  o.material = &mat->m;
  o.shading = Shading::flat;
  Scene s;
  s.objects = &o;
  s.object_count = 1;
  s.camera = eye_camera(40, 70, 0.05, 100);
  RenderTarget t;
  t.width = 48;
  t.height = 40;
  t.format = PixelFormat::rgb888;
  RendererLimits lim;
  lim.max_active = 200;
  check_same_coverage(s, t, lim);
  Collected c;
  RenderStats gs;
  REQUIRE(geometry_pass(s, t, collect, &c, &gs));
  int clipped = 0;
  for (const auto& g : c.tris) {
    if (!g.clipped) continue;
    ++clipped;
    for (int k = 0; k < 3; ++k) {
      const int64_t sum = int64_t{g.bary[k][0].raw} + g.bary[k][1].raw + g.bary[k][2].raw;
      CHECK(std::llabs(sum - (int64_t{1} << 30)) <= 4);
      CHECK(g.w_q16[k] >= s.camera.near_plane.raw - 2);  // in front after clipping
    }
  }
  CHECK(clipped > 0);
}
