// compare on every shipped scene (host_sim/scenes/*.json) against the accuracy
// goals of the host_sim issue: RGB888 max_abs_err <= 2 LSB, >= 99.9 % of
// covered pixels within 1 LSB, PSNR >= 50 dB, >= 99 % of covered pixels
// identical to the reference quantised to RGB565 the same way, and no
// coverage mismatch. Each test prints its figures, so the margin is visible.
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>

#include "fixel_catch.hpp"
#include "src/compare.hpp"
#include "src/renderers.hpp"

using namespace fixel::host;
namespace fs = std::filesystem;

namespace {

const fs::path kScenes = fs::path(FIXEL_SOURCE_DIR) / "host_sim" / "scenes";

// The scenes the cases below cover; a test checks the directory holds exactly these.
const std::set<std::string> kCovered = {"default",         "s1-sphere",    "spec-sweep",
                                        "coloured-lights", "point-lights", "near-clip",
                                        "high-poly",       "obj-model"};

void check_scene(const std::string& stem, std::optional<ShadingSpec> shading = std::nullopt) {
  LoadedScene ls = load_scene_and_meshes((kScenes / (stem + ".json")).string());
  if (shading) override_shading(ls.scene, *shading);
  const RenderOutput fx = render_fixed(ls, PixelFormat::rgb888);
  const RenderOutput rf = render_reference(ls, PixelFormat::rgb888);
  const CompareStats s = compare_images(fx.rgb, rf.rgb, fx.coverage, rf.coverage);
  const RenderOutput fq = render_fixed(ls, PixelFormat::rgb565_be);
  const RenderOutput rq = render_reference(ls, PixelFormat::rgb565_be);
  long same = 0, compared = 0;
  for (size_t i = 0; i < fq.coverage.size(); ++i) {
    if (!fq.coverage[i] && !rq.coverage[i]) continue;
    ++compared;
    same += fq.rgb.px[i] == rq.rgb.px[i];
  }
  const double pct565 =
      compared ? 100.0 * static_cast<double>(same) / static_cast<double>(compared) : 100.0;
  std::cout << stem << (shading ? std::string(" (") + to_string(*shading) + ")" : "")
            << ": covered " << s.pixels_covered << ", mismatch " << s.coverage_mismatch
            << ", max_abs_err " << s.max_abs_err << ", within1 " << s.pct_within_1 << " %, PSNR "
            << s.psnr_db << " dB, rgb565 identical " << pct565 << " %, histogram "
            << histogram_text(s) << "\n";
  CHECK(s.pixels_covered > 0);
  CHECK(s.coverage_mismatch == 0);
  CHECK(s.max_abs_err <= 2);
  CHECK(s.pct_within_1 >= 99.9);
  CHECK(s.psnr_db >= 50.0);
  CHECK(pct565 >= 99.0);
  CHECK(fx.stats.at("pixels_shaded") == fx.stats.at("pixels_covered"));
  CHECK(fx.stats.at("pixels_covered") == s.pixels_covered);
  CHECK(fx.stats.at("capacity_dropped") == 0);  // a full active list would drop triangles
  CHECK(fx.stats.at("bad_index") == 0);
}

}  // namespace

TEST_CASE("the shipped scenes are exactly the ones tested here") {
  std::set<std::string> found;
  for (const auto& e : fs::directory_iterator(kScenes))
    if (e.path().extension() == ".json") found.insert(e.path().stem().string());
  CHECK(found == kCovered);
}

TEST_CASE("compare goals: default") {
  check_scene("default");
}
TEST_CASE("compare goals: s1-sphere phong") {
  check_scene("s1-sphere", ShadingSpec::phong);
}
TEST_CASE("compare goals: s1-sphere gouraud") {
  check_scene("s1-sphere", ShadingSpec::gouraud);
}
TEST_CASE("compare goals: s1-sphere flat") {
  check_scene("s1-sphere", ShadingSpec::flat);
}
TEST_CASE("compare goals: spec-sweep") {
  check_scene("spec-sweep");
}
TEST_CASE("compare goals: coloured-lights") {
  check_scene("coloured-lights");
}
TEST_CASE("compare goals: point-lights") {
  check_scene("point-lights");
}
TEST_CASE("compare goals: near-clip") {
  check_scene("near-clip");
}
TEST_CASE("compare goals: high-poly") {
  check_scene("high-poly");
}
TEST_CASE("compare goals: obj-model") {
  check_scene("obj-model");
}
