// Depth: interpenetrating triangles, coplanar ties (first submitted wins), and geometry
// crossing the near and far planes (clipped, never dropped or wrapped).
#include "fixel_catch.hpp"
#include "raster_support.hpp"

using namespace rtest;

namespace {

constexpr int kW = 64, kH = 48;

RenderTarget target() {
  RenderTarget t;
  t.width = kW;
  t.height = kH;
  t.format = PixelFormat::rgb888;
  return t;
}

bool is(const uint8_t* p, int r, int g, int b) { return p[0] == r && p[1] == g && p[2] == b; }

// A quad in the model's XY plane, [-1, 1]^2, two triangles, counter-clockwise seen from +Z.
std::unique_ptr<TestMesh> quad() {
  return mesh_of({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
}

}  // namespace

TEST_CASE("interpenetrating planes: each wins on its nearer side") {
  // A: z = -3 + 0.5 x, B: z = -3 - 0.5 x. Left of x = 0 B is nearer, right of it A.
  auto qa = mesh_of({{-1, -1, -3.5}, {1, -1, -2.5}, {1, 1, -2.5}, {-1, 1, -3.5}}, {{0, 1, 2}, {0, 2, 3}});
  auto qb = mesh_of({{-1, -1, -2.5}, {1, -1, -3.5}, {1, 1, -3.5}, {-1, 1, -2.5}}, {{0, 1, 2}, {0, 2, 3}});
  auto red = emissive(1, 0, 0), blue = emissive(0, 0, 1);
  SceneObject objs[2];
  objs[0].mesh = &qa->mesh;
  objs[0].model = translate_scale(0, 0, 0, qa->scale);
  objs[0].material = &red->m;
  objs[0].shading = Shading::flat;
  objs[1] = objs[0];
  objs[1].mesh = &qb->mesh;
  objs[1].model = translate_scale(0, 0, 0, qb->scale);
  objs[1].material = &blue->m;
  Scene s;
  s.objects = objs;
  s.object_count = 2;
  s.camera = eye_camera(kH);
  const Frame f = render(s, target());
  REQUIRE(f.ok);
  int reds = 0, blues = 0, wrong = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const uint8_t* p = px888(f, kW, x, y);
      if (is(p, 0, 0, 0)) continue;
      const bool left = x < kW / 2 - 1, right = x > kW / 2;
      if (is(p, 255, 0, 0)) ++reds;
      if (is(p, 0, 0, 255)) ++blues;
      if ((left && !is(p, 0, 0, 255)) || (right && !is(p, 255, 0, 0))) ++wrong;
    }
  CHECK(reds > 200);
  CHECK(blues > 200);
  CHECK(wrong == 0);
}

TEST_CASE("coplanar ties go to the triangle submitted first") {
  auto q = quad();
  auto red = emissive(1, 0, 0), green = emissive(0, 1, 0);
  for (int first = 0; first < 2; ++first) {
    SceneObject objs[2];
    for (int i = 0; i < 2; ++i) {
      objs[i].mesh = &q->mesh;
      objs[i].model = translate_scale(0, 0, -3, q->scale);
      objs[i].shading = Shading::flat;
    }
    objs[0].material = first == 0 ? &red->m : &green->m;
    objs[1].material = first == 0 ? &green->m : &red->m;
    Scene s;
    s.objects = objs;
    s.object_count = 2;
    s.camera = eye_camera(kH);
    const Frame f = render(s, target());
    REQUIRE(f.ok);
    REQUIRE(f.stats.pixels_covered > 300u);
    int firsts = 0, others = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const uint8_t* p = px888(f, kW, x, y);
        if (is(p, 0, 0, 0)) continue;
        const bool r = is(p, 255, 0, 0);
        ((first == 0) == r ? firsts : others)++;
      }
    CHECK(static_cast<uint32_t>(firsts) == f.stats.pixels_covered);
    CHECK(others == 0);
    CHECK(f.stats.pixels_shaded == f.stats.pixels_covered);
  }
}

TEST_CASE("a floor crossing the near plane is clipped, not dropped or wrapped") {
  // Floor y = -1 from z = +8 (behind the eye) to z = -8, camera at the origin.
  auto floor = mesh_of({{-8, -1, 8}, {8, -1, 8}, {8, -1, -8}, {-8, -1, -8}}, {{0, 1, 2}, {0, 2, 3}});
  auto grey = emissive(0.5, 0.5, 0.5);
  SceneObject o;
  o.mesh = &floor->mesh;
  o.model = translate_scale(0, 0, 0, floor->scale);
  o.material = &grey->m;
  o.shading = Shading::flat;
  Scene s;
  s.objects = &o;
  s.object_count = 1;
  s.camera = eye_camera(kH, 60, 0.1, 100);
  const Frame f = render(s, target());
  REQUIRE(f.ok);
  CHECK(f.stats.triangles_clipped >= 1);
  // One of the two triangles is in front of the eye only far off to the right: culled.
  CHECK(f.stats.triangles_drawn >= 1);
  // The floor's far edge (z = -8, y = -1) projects to row H/2 + focal / 8; everything below
  // it down to the bottom is floor (its near part is behind the near plane but still below
  // the screen), nothing above it (a wrapped vertex would paint the top half).
  const double focal = (kH / 2.0) / std::tan(30.0 * 3.14159265358979 / 180.0);
  const int horizon = static_cast<int>(kH / 2.0 + focal / 8.0);
  for (int y = 0; y < kH; ++y) {
    int covered = 0;
    for (int x = 0; x < kW; ++x) covered += !is(px888(f, kW, x, y), 0, 0, 0);
    INFO("row " << y << " horizon " << horizon);
    if (y < horizon - 1) CHECK(covered == 0);
    if (y > horizon + 1) CHECK(covered == kW);
  }
}

TEST_CASE("geometry beyond the far plane is cut at the far plane") {
  auto floor = mesh_of({{-8, -1, -1}, {8, -1, -1}, {8, -1, -200}, {-8, -1, -200}}, {{0, 1, 2}, {0, 2, 3}});
  auto grey = emissive(0.5, 0.5, 0.5);
  SceneObject o;
  o.mesh = &floor->mesh;
  o.model = translate_scale(0, 0, 0, floor->scale);
  o.material = &grey->m;
  o.shading = Shading::flat;
  Scene s;
  s.objects = &o;
  s.object_count = 1;
  s.camera = eye_camera(kH, 60, 0.1, 10);  // far = 10
  const Frame f = render(s, target());
  REQUIRE(f.ok);
  CHECK(f.stats.triangles_clipped >= 1);
  // Rows whose floor point is farther than 10 are empty: y_screen = H/2 + focal / w.
  const double focal = (kH / 2.0) / std::tan(30.0 * 3.14159265358979 / 180.0);
  const int far_row = static_cast<int>(kH / 2.0 + focal / 10.0);
  int above = 0, below = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 8; x < kW - 8; ++x) {
      const bool c = !is(px888(f, kW, x, y), 0, 0, 0);
      if (y < far_row - 1 && c) ++above;
      if (y > far_row + 1 && !c) ++below;
    }
  CHECK(above == 0);
  CHECK(below == 0);
}
