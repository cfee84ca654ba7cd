// Clipping: a camera inside a closed mesh, triangles behind the eye, a triangle with one
// vertex behind the eye, and coordinates far outside the guard band.
#include "fixel_catch.hpp"
#include "model/mesh.hpp"
#include "raster_support.hpp"

using namespace rtest;

namespace {

constexpr int kW = 48, kH = 40;

RenderTarget target() {
  RenderTarget t;
  t.width = kW;
  t.height = kH;
  t.format = PixelFormat::rgb888;
  return t;
}

Scene one_object(SceneObject& o, const Camera& cam) {
  Scene s;
  s.objects = &o;
  s.object_count = 1;
  s.camera = cam;
  return s;
}

}  // namespace

TEST_CASE("camera inside a cube sees the inside everywhere (culling off), nothing with culling on") {
  auto cube = core_of(fixel::host::make_cube(2.0, 2));
  auto mat = emissive(0.2, 0.6, 0.4);
  SceneObject o;
  o.mesh = &cube->mesh;
  o.model = translate_scale(0.1, -0.2, 0.15, cube->scale);  // eye off-centre inside
  o.material = &mat->m;
  o.shading = Shading::flat;
  o.cull_backfaces = false;
  RendererLimits lim;
  lim.max_active = 128;
  const Frame f = render(one_object(o, eye_camera(kH, 90)), target(), lim);
  REQUIRE(f.ok);
  CHECK(f.stats.pixels_covered == static_cast<uint32_t>(kW * kH));
  CHECK(f.stats.triangles_clipped > 0);
  CHECK(f.stats.capacity_dropped == 0);
  o.cull_backfaces = true;  // every face is seen from behind
  const Frame g = render(one_object(o, eye_camera(kH, 90)), target(), lim);
  REQUIRE(g.ok);
  CHECK(g.stats.pixels_covered == 0);
}

TEST_CASE("triangles entirely behind the eye are culled; one vertex behind is clipped") {
  auto mat = emissive(1, 1, 1);
  // Behind: z > 0.
  auto behind = mesh_of({{-1, -1, 2}, {1, -1, 2}, {0, 1, 2}}, {{0, 2, 1}, {0, 1, 2}});
  SceneObject o;
  o.mesh = &behind->mesh;
  o.model = translate_scale(0, 0, 0, behind->scale);
  o.material = &mat->m;
  o.shading = Shading::flat;
  o.cull_backfaces = false;
  const Frame f = render(one_object(o, eye_camera(kH)), target());
  REQUIRE(f.ok);
  CHECK(f.stats.pixels_covered == 0);
  CHECK(f.stats.triangles_culled == 2);
  // One vertex behind the eye, two in front: a long triangle pointing at the viewer.
  auto cross = mesh_of({{-1, -0.5, -3}, {1, -0.5, -3}, {0, -0.5, 2}}, {{0, 1, 2}, {0, 2, 1}});
  o.mesh = &cross->mesh;
  o.model = translate_scale(0, 0, 0, cross->scale);
  const Frame g = render(one_object(o, eye_camera(kH)), target());
  REQUIRE(g.ok);
  CHECK(g.stats.triangles_clipped == 2);
  CHECK(g.stats.pixels_covered > 0);
  // The plane y = -0.5 is below the eye: nothing may appear in the upper half.
  for (int y = 0; y < kH / 2; ++y)
    for (int x = 0; x < kW; ++x) CHECK(px888(g, kW, x, y)[0] == 0);
  // And the bottom row centre is covered (the triangle reaches the viewer's feet).
  CHECK(px888(g, kW, kW / 2, kH - 1)[0] == 255);
}

TEST_CASE("huge coordinates are clipped to the guard band and still cover the screen") {
  auto mat = emissive(1, 0.5, 0);
  auto tri = mesh_of({{-7, -7, -0.01}, {7, -7, -0.01}, {0, 7, -0.01}}, {{0, 1, 2}});
  SceneObject o;
  o.mesh = &tri->mesh;
  // Scale 2000: vertices at +-14000 eye units at z = -20, ~24000 pixels off screen.
  o.model = translate_scale(0, 0, 0, tri->scale * 2000);
  o.material = &mat->m;
  o.shading = Shading::flat;
  const Frame f = render(one_object(o, eye_camera(kH, 60, 1, 30000)), target());
  REQUIRE(f.ok);
  CHECK(f.stats.triangles_clipped == 1);
  CHECK(f.stats.pixels_covered == static_cast<uint32_t>(kW * kH));
  // Same triangle, small: not clipped, fully inside.
  o.model = translate_scale(0, 0, -4, tri->scale * 0.2);
  o.model.m[2][2] = q16(tri->scale);  // keep z = -4.01
  const Frame g = render(one_object(o, eye_camera(kH, 60, 1, 30000)), target());
  REQUIRE(g.ok);
  CHECK(g.stats.triangles_clipped == 0);
  CHECK(g.stats.pixels_covered > 0);
  CHECK(g.stats.pixels_covered < static_cast<uint32_t>(kW * kH));
}

TEST_CASE("clipped neighbours stay watertight") {
  // A grid floor crossing the near plane: every pixel below the horizon covered once.
  auto plane = core_of(fixel::host::make_plane(16.0, 9));
  auto mat = emissive(0.3, 0.3, 0.9);
  SceneObject o;
  o.mesh = &plane->mesh;
  o.model = translate_scale(0, -0.5, 0, plane->scale);
  o.material = &mat->m;
  o.shading = Shading::flat;
  RendererLimits lim;
  lim.max_active = 200;
  const Frame f = render(one_object(o, eye_camera(kH, 70, 0.05, 100)), target(), lim);
  REQUIRE(f.ok);
  CHECK(f.stats.triangles_clipped > 0);
  CHECK(f.stats.capacity_dropped == 0);
  // Rows well below the horizon are full (a crack would leave a background pixel).
  for (int y = kH / 2 + 4; y < kH; ++y)
    for (int x = 0; x < kW; ++x) CHECK(px888(f, kW, x, y)[2] != 0);
}
