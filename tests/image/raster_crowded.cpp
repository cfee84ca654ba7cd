// Rows that more triangles cross than the active list holds (RendererLimits::max_active):
// the renderer resolves them in groups (render_crowded_row), so every scene renders
// completely. Each scene here is crowded on purpose: a convex 1000-gon fan, a 1024-segment
// sphere seen from its pole, a 1024-segment cylinder seen from the top, a dense soup of
// triangles, a 48 x 24 torus. Each is checked against the double reference with the goals of
// hostsim_scenes.cpp, and rendered at several limits, which must all give the same frame.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

#include "fixel_catch.hpp"
#include "src/compare.hpp"
#include "src/core_scene.hpp"
#include "src/limits_for.hpp"
#include "src/renderers.hpp"

using namespace fixel::host;
namespace fs = std::filesystem;

namespace {

// A scene file (and its OBJ, if any) in a directory of its own under the system temp dir.
struct TempScene {
  fs::path dir;
  explicit TempScene(const std::string& name)
      : dir(fs::temp_directory_path() / ("fixel-crowded-" + name + "-" + std::to_string(::getpid()))) {
    fs::create_directories(dir);
  }
  ~TempScene() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path write(const std::string& file, const std::string& text) const {
    std::ofstream(dir / file) << text;
    return dir / file;
  }
};

std::string scene_json(const std::string& camera, const std::string& object, int side = 160) {
  return "{ \"output\": { \"width\": " + std::to_string(side) + ", \"height\": " + std::to_string(side) +
         ", \"format\": \"rgb565\" },\n"
         "  \"background\": [0.1, 0.1, 0.2],\n"
         "  \"camera\": " + camera + ",\n"
         "  \"ambient\": 0.15,\n"
         "  \"lights\": [ { \"type\": \"directional\", \"direction\": [0.4, 1, 0.7], \"intensity\": 0.85 } ],\n"
         "  \"materials\": { \"m\": { \"ka\": [0.8, 0.5, 0.3], \"kd\": [0.8, 0.5, 0.3], \"ks\": 0.4, \"n\": 20 } },\n"
         "  \"objects\": [ " + object + " ] }\n";
}

// A convex polygon of n corners on the unit circle (z = 0), as the fan an OBJ face
// triangulates into: every triangle shares corner 1.
std::string fan_obj(int n) {
  std::ostringstream o;
  o.precision(17);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / n;
    o << "v " << std::cos(a) << " " << std::sin(a) << " 0\n";
  }
  for (int i = 2; i < n; ++i) o << "f 1 " << i << " " << i + 1 << "\n";
  return o.str();
}

// n small triangles, each in a depth slab of its own (so none intersect and the reference
// and the core agree on every winner), slightly tilted so that their shades differ.
std::string soup_obj(int n) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> pos(-0.9, 0.9), off(-0.25, 0.25), tilt(0, 0.004);
  std::ostringstream o;
  o.precision(17);
  for (int i = 0; i < n; ++i) {
    const double cx = pos(rng), cy = pos(rng), z = -1.0 + 2.0 * i / n;
    for (int k = 0; k < 3; ++k) o << "v " << cx + off(rng) << " " << cy + off(rng) << " " << z + tilt(rng) << "\n";
  }
  for (int i = 0; i < n; ++i) o << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
  return o.str();
}

struct Case {
  std::string name;
  LoadedScene ls;
};

Case load_case(const TempScene& t, const std::string& name, const std::string& json) {
  return {name, load_scene_and_meshes(t.write(name + ".json", json).string())};
}

// The frame of `cs` rendered at `limits`; the stats in *st.
std::vector<std::uint8_t> frame_at(CoreScene& cs, const fixel::RendererLimits& limits, fixel::RenderStats* st) {
  const fixel::RendererLimits keep = cs.limits;
  cs.limits = limits;
  CoreFrame frame(cs);
  *st = frame.render(cs.scene.background);
  cs.limits = keep;
  return frame.pixels();
}

std::uint64_t fnv1a(const std::vector<std::uint8_t>& v) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::uint8_t b : v) h = (h ^ b) * 1099511628211ull;
  return h;
}

// Against the double reference (hostsim_scenes.cpp's goals), then the same frame at every
// limit setting, with no triangle dropped and every covered pixel shaded once.
void check_crowded(const Case& c, bool must_crowd_default = true) {
  const RenderOutput fx = render_fixed(c.ls, PixelFormat::rgb888);
  const RenderOutput rf = render_reference(c.ls, PixelFormat::rgb888);
  const CompareStats s = compare_images(fx.rgb, rf.rgb, fx.coverage, rf.coverage);
  std::cout << c.name << ": covered " << s.pixels_covered << ", mismatch " << s.coverage_mismatch
            << ", max_abs_err " << s.max_abs_err << ", within1 " << s.pct_within_1 << " %, PSNR "
            << s.psnr_db << " dB, active_peak " << fx.stats.at("active_peak") << "\n";
  CHECK(s.pixels_covered > 0);
  CHECK(s.coverage_mismatch == 0);
  CHECK(s.max_abs_err <= 2);
  CHECK(s.pct_within_1 >= 99.9);
  CHECK(s.psnr_db >= 50.0);
  CHECK(fx.stats.at("pixels_shaded") == fx.stats.at("pixels_covered"));
  CHECK(fx.stats.at("capacity_dropped") == 0);

  const auto cs = make_core_scene(c.ls, PixelFormat::rgb565_be);
  fixel::RenderStats ref_st{};
  const std::vector<std::uint8_t> ref = frame_at(*cs, cs->limits, &ref_st);
  // Crowded at the default limit (48): the case tests what it says.
  if (must_crowd_default) CHECK(ref_st.active_peak > 48u);
  const std::uint64_t want = fnv1a(ref);
  for (const std::uint16_t active : {8, 16, 48, 254, 1000}) {
    for (const std::uint16_t pending : {1, 0}) {  // 1: raised to max_active; 0: every triangle
      fixel::RendererLimits l = cs->limits;
      l.max_active = active;
      l.max_pending = pending;
      fixel::RenderStats st{};
      const std::vector<std::uint8_t> got = frame_at(*cs, l, &st);
      INFO(c.name << ": max_active " << active << ", max_pending " << pending);
      CHECK(fnv1a(got) == want);
      CHECK(st.pixels_covered == ref_st.pixels_covered);
      CHECK(st.pixels_shaded == st.pixels_covered);
      CHECK(st.triangles_drawn == ref_st.triangles_drawn);
      CHECK(st.triangles_culled == ref_st.triangles_culled);
      CHECK(st.triangles_in == st.triangles_culled + st.triangles_drawn + st.bad_index);
      CHECK(st.zero_normals == ref_st.zero_normals);
      CHECK(st.active_peak == ref_st.active_peak);
      CHECK(st.capacity_dropped == 0);
    }
  }
  // Compact cache (culling at activation, through the clipper's path): the same frame.
  fixel::RendererLimits l = cs->limits;
  l.compact_cache = true;
  l.max_active = 16;
  fixel::RenderStats st{};
  CHECK(fnv1a(frame_at(*cs, l, &st)) == want);
  CHECK(st.triangles_drawn == ref_st.triangles_drawn);
  CHECK(st.triangles_culled == ref_st.triangles_culled);

  // limits_for's limits are enough: a complete frame, the same one.
  const fixel::RendererLimits fit = limits_for(*cs);
  CHECK(fnv1a(frame_at(*cs, fit, &st)) == want);
  CHECK(st.failed_limit == fixel::FrameLimit::none);
}

// One crowded case: the scene (camera and object JSON), and its OBJ file if any.
void crowded_case(const std::string& name, const std::string& camera, const std::string& object,
                  const std::string& obj = "", int side = 160) {
  TempScene t(name);
  if (!obj.empty()) t.write(name + ".obj", obj);
  check_crowded(load_case(t, name, scene_json(camera, object, side)));
}

const char* const kFront =
    R"({ "eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 50, "near": 0.1, "far": 20 })";

}  // namespace

TEST_CASE("crowded rows: a convex 1000-gon fan from an OBJ") {
  crowded_case("fan", kFront,
               R"({ "mesh": { "type": "obj", "file": "fan.obj" }, "material": "m", "shading": "gouraud", "cull": false })",
               fan_obj(1000));
}

TEST_CASE("crowded rows: a 1024-segment sphere seen from its pole") {
  crowded_case("sphere",
               R"({ "eye": [0, 3, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov_deg": 45, "near": 0.1, "far": 20 })",
               R"({ "mesh": { "type": "sphere", "segments": 1024, "rings": 16 }, "material": "m", "shading": "phong" })");
}

TEST_CASE("crowded rows: a 1024-segment cylinder seen from the top") {
  crowded_case("cylinder",
               R"({ "eye": [0, 4, 0.5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 45, "near": 0.1, "far": 20 })",
               R"({ "mesh": { "type": "cylinder", "segments": 1024, "radius": 1, "height": 2 }, "material": "m", "shading": "flat" })");
}

TEST_CASE("crowded rows: a dense triangle soup") {
  crowded_case("soup", kFront,
               R"({ "mesh": { "type": "obj", "file": "soup.obj" }, "material": "m", "shading": "gouraud", "cull": false })",
               soup_obj(3000));
}

TEST_CASE("crowded rows: a 48 x 24 torus at the default limits") {
  crowded_case("torus",
               R"({ "eye": [0, 2.2, 2.6], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 45, "near": 0.1, "far": 20 })",
               R"({ "mesh": { "type": "torus", "segments": 48, "rings": 24, "radius": 1, "minor_radius": 0.4 }, "material": "m", "shading": "phong", "cull": false })",
               "", 240);
}
