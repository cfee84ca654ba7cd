// The minimal configuration of fixel/config.hpp on the host (tests/config/CMakeLists.txt builds
// this file against a core compiled with every option off): each compiled-out feature is
// refused with its FrameLimit and describe_failure names it; a scene within the options renders.
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fixel/renderer.hpp"
#include "fixel/spec_table.hpp"
#include "fixel_catch.hpp"

namespace {

using namespace fixel;

static_assert(!config::kGeneralLighting && !config::kWorldLights && !config::kClipping &&
                  !config::kBandSplit && !config::kCrowdedRows && !config::kShadingFlat,
              "built with the minimal options (tests/config/CMakeLists.txt)");

constexpr uint16_t kSide = 32;

Q4_12 q12(double v) { return Q4_12::from_raw(static_cast<int16_t>(v * 4096.0)); }

// `layers` copies of a square facing the camera (z = -2 - 0.01 k), two triangles each, in
// front of the identity camera; `near_z` moves vertex 0 of the first copy (to cross the near
// plane).
struct Squares {
  std::vector<MeshPosition> pos;
  std::vector<MeshNormal> nrm;
  std::vector<MeshTriangle> tri;
  Mesh mesh;
  Squares(int layers, double near_z = 0) {
    for (int k = 0; k < layers; ++k) {
      const double z = -2.0 - 0.01 * k;
      const double xy[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
      for (int i = 0; i < 4; ++i) {
        pos.push_back({q12(xy[i][0]), q12(xy[i][1]), q12(k == 0 && i == 0 && near_z != 0 ? near_z : z)});
        nrm.push_back({Q1_15::from_raw(0), Q1_15::from_raw(0), Q1_15::from_raw(32767)});
      }
      const uint16_t b = static_cast<uint16_t>(4 * k);
      tri.push_back({{b, static_cast<uint16_t>(b + 1), static_cast<uint16_t>(b + 2)}});
      tri.push_back({{b, static_cast<uint16_t>(b + 2), static_cast<uint16_t>(b + 3)}});
    }
    mesh.positions = pos.data();
    mesh.normals = nrm.data();
    mesh.triangles = tri.data();
    mesh.vertex_count = static_cast<uint16_t>(pos.size());
    mesh.triangle_count = static_cast<uint32_t>(tri.size());
  }
};

struct Fixture {
  SpecTable table{};
  Material mat{};
  SceneObject obj{};
  Scene scene{};
  RenderTarget target{};
  RendererLimits limits{};
  Fixture(const Mesh& m) {
    build_spec_table(20u << 16, table);
    const RgbQ16 half{Q16_16::ratio(1, 2), Q16_16::ratio(1, 2), Q16_16::ratio(1, 2)};
    const RgbQ16 tenth{Q16_16::ratio(1, 10), Q16_16::ratio(1, 10), Q16_16::ratio(1, 10)};
    mat = Material::phong(tenth, half, half, table);
    obj.mesh = &m;
    obj.material = &mat;
    obj.shading = Shading::gouraud;
    scene.objects = &obj;
    scene.object_count = 1;
    scene.camera.focal_px = Q16_16::from_int(32);
    scene.lighting = LightingEnv::with_ambient(tenth);
    const RgbQ16 one{Q16_16::one(), Q16_16::one(), Q16_16::one()};
    scene.lighting.add(Light::directional(one, {Q16_16::from_int(1), Q16_16::from_int(1), Q16_16::from_int(2)}));
    target.width = target.height = kSide;
    limits.max_width = limits.max_height = kSide;
    limits.max_vertices = m.vertex_count;
    limits.max_triangles = m.triangle_count;
  }
};

// Renders into a frame buffer; the sink's end_frame(ok) result in *done.
bool render(const Fixture& fx, RenderStats& st, bool* done = nullptr) {
  std::vector<uint8_t> arena(Renderer::arena_bytes(fx.limits));
  Renderer r(fx.limits, arena.data(), arena.size());
  std::vector<uint8_t> px(size_t{kSide} * kSide * 2);
  FramebufferSink sink(px.data(), kSide, kSide, PixelFormat::rgb565_be, kSide * 2);
  const bool ok = r.render(fx.scene, fx.target, sink, &st);
  if (done != nullptr) *done = sink.done();
  return ok;
}

std::string why(const RenderStats& st) {
  char buf[128];
  describe_failure(st, buf, sizeof buf);
  return buf;
}

}  // namespace

TEST_CASE("minimal build: a Gouraud scene with one directional light renders") {
  Squares sq(1);
  Fixture fx(sq.mesh);
  RenderStats st;
  bool done = false;
  REQUIRE(render(fx, st, &done));
  CHECK(done);
  CHECK(st.failed_limit == FrameLimit::none);
  CHECK(st.pixels_covered > 0);
}

TEST_CASE("minimal build: a point light (general lighting) is refused") {
  Squares sq(1);
  Fixture fx(sq.mesh);
  const RgbQ16 one{Q16_16::one(), Q16_16::one(), Q16_16::one()};
  fx.scene.lighting.lights[0] = Light::point(one, {Q16_16::zero(), Q16_16::zero(), Q16_16::zero()});
  RenderStats st;
  CHECK_FALSE(render(fx, st));
  CHECK(st.failed_limit == FrameLimit::lighting_compiled_out);
  CHECK(st.needed == 0);
  CHECK(why(st) == "object 0 needs the general lighting model, compiled out (fixel/config.hpp)");
  CHECK(std::string(frame_limit_name(st.failed_limit)) == "lighting_compiled_out");
}

TEST_CASE("minimal build: a material without a SpecTable (general lighting) is refused") {
  Squares sq(1);
  Fixture fx(sq.mesh);
  fx.mat.spec = nullptr;
  RenderStats st;
  CHECK_FALSE(render(fx, st));
  CHECK(st.failed_limit == FrameLimit::lighting_compiled_out);
}

TEST_CASE("minimal build: a world-space light is refused") {
  Squares sq(1);
  Fixture fx(sq.mesh);
  fx.scene.lighting.lights[0].space = LightSpace::world;
  RenderStats st;
  CHECK_FALSE(render(fx, st));
  CHECK(st.failed_limit == FrameLimit::world_lights_compiled_out);
  CHECK(why(st) == "light 0 is in world space, compiled out (fixel/config.hpp)");
}

TEST_CASE("minimal build: a scene crossing the near plane is refused, before any output") {
  Squares sq(1, -0.05);  // vertex 0 in front of the near plane (0.1)
  Fixture fx(sq.mesh);
  RenderStats st;
  bool done = true;
  CHECK_FALSE(render(fx, st, &done));
  CHECK_FALSE(done);
  CHECK(st.failed_limit == FrameLimit::clipping_compiled_out);
  CHECK(st.needed == 0);
  CHECK(why(st) == "vertex 0 needs clipping (near/far or guard band), compiled out (fixel/config.hpp)");
  // geometry_pass refuses it too.
  RenderStats gs;
  CHECK_FALSE(geometry_pass(fx.scene, fx.target, [](void*, const GeometryTriangle&) {}, nullptr, &gs));
  CHECK(gs.failed_limit == FrameLimit::clipping_compiled_out);
}

TEST_CASE("minimal build: a band set or a shared vertex pass is refused") {
  Squares sq(1);
  Fixture fx(sq.mesh);
  fx.target.bands = BandSet{1, 2, 1};
  RenderStats st;
  CHECK_FALSE(render(fx, st));
  CHECK(st.failed_limit == FrameLimit::band_split_compiled_out);
  CHECK(why(st) == "band sets and shared vertex passes are compiled out (fixel/config.hpp)");
}

TEST_CASE("minimal build: a row over max_active (no crowded-row path) ends the frame") {
  Squares sq(12);  // 24 triangles on every row of the squares
  Fixture fx(sq.mesh);
  fx.limits.max_active = 4;  // raised to kMaxPieces
  RenderStats st;
  bool done = true;
  CHECK_FALSE(render(fx, st, &done));
  CHECK_FALSE(done);
  CHECK(st.failed_limit == FrameLimit::max_active);
  CHECK(st.limit_value < 24);
  CHECK(st.needed == st.limit_value + 1);
  CHECK(why(st).find("max_active is ") == 0);
  // Room for every entry: the same scene renders.
  fx.limits.max_active = 32;
  RenderStats ok;
  CHECK(render(fx, ok));
  CHECK(ok.active_peak == 24);
}
