// limits_for (host_sim/src/limits_for.hpp) on every shipped scene (host_sim/scenes/*.json,
// firmware/scenes/*.json): its limits render the frame completely (render() true, nothing
// dropped, the same frame as with host_sim's generous limits, no row rendered in groups;
// at max_active 8 the same frame again, in groups), and its exact limits are tight: one less
// fails the frame, naming that limit and the value.
#include <filesystem>
#include <iostream>

#include "fixel_catch.hpp"
#include "src/core_scene.hpp"
#include "src/limits_for.hpp"
#include "src/renderers.hpp"

using namespace fixel::host;
namespace fs = std::filesystem;

namespace {

// The frame of `cs` at `limits` (throws FrameIncomplete when it is not complete).
std::vector<std::uint8_t> frame_at(CoreScene& cs, const fixel::RendererLimits& limits, fixel::RenderStats* st) {
  const fixel::RendererLimits keep = cs.limits;
  cs.limits = limits;
  try {
    CoreFrame frame(cs);
    *st = frame.render(cs.scene.background);
    cs.limits = keep;
    return frame.pixels();
  } catch (...) {
    cs.limits = keep;
    throw;
  }
}

void check_tight(CoreScene& cs, fixel::RendererLimits l, std::uint32_t fixel::RendererLimits::*field,
                 fixel::FrameLimit which) {
  const std::uint32_t want = l.*field;
  l.*field = want - 1;
  fixel::RenderStats st{};
  try {
    frame_at(cs, l, &st);
    FAIL("one " << fixel::frame_limit_name(which) << " less still rendered");
  } catch (const FrameIncomplete& e) {
    CHECK(e.stats.failed_limit == which);
    CHECK(e.stats.limit_value == want - 1);
    CHECK(e.stats.needed == want);
  }
}

void check_scene(const fs::path& path) {
  INFO(path.string());
  const LoadedScene ls = load_scene_and_meshes(path.string());
  const auto cs = make_core_scene(ls, ls.scene.format);
  fixel::RenderStats wide{}, fit_st{};
  const std::vector<std::uint8_t> want = frame_at(*cs, cs->limits, &wide);
  const fixel::RendererLimits fit = limits_for(*cs);
  const std::vector<std::uint8_t> got = frame_at(*cs, fit, &fit_st);
  std::cout << path.filename().string() << ": max_active " << fit.max_active << ", max_pending "
            << fit.max_pending << ", vertices " << fit.max_vertices << ", triangles " << fit.max_triangles
            << ", arena " << fixel::Renderer::arena_bytes(fit) << " B\n";
  CHECK(got == want);
  CHECK(fit_st.failed_limit == fixel::FrameLimit::none);
  CHECK(fit_st.capacity_dropped == 0);
  CHECK(wide.capacity_dropped == 0);
  CHECK(fit_st.pixels_shaded == fit_st.pixels_covered);
  CHECK(fit_st.active_peak <= fit.max_active);  // no row needed groups
  CHECK(fit.max_width == cs->target.width);
  CHECK(fit.max_height == cs->target.height);
  CHECK(fit.max_objects == cs->scene.object_count);
  // Far fewer slots than the busiest row needs (clipped pieces too, near-clip.json): rows in
  // groups, the same frame; with the compact cache as well.
  for (const bool compact : {false, true}) {
    fixel::RendererLimits crowded = fit;
    crowded.max_active = 8;
    crowded.compact_cache = compact;
    fixel::RenderStats cst{};
    CHECK(frame_at(*cs, crowded, &cst) == want);
    CHECK(cst.triangles_drawn == wide.triangles_drawn);
    CHECK(cst.pixels_shaded == cst.pixels_covered);
  }
  check_tight(*cs, fit, &fixel::RendererLimits::max_vertices, fixel::FrameLimit::max_vertices);
  check_tight(*cs, fit, &fixel::RendererLimits::max_triangles, fixel::FrameLimit::max_triangles);
}

void check_dir(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    check_scene(e.path());
    ++n;
  }
  CHECK(n >= 4);
}

}  // namespace

TEST_CASE("limits_for is enough for every host_sim scene") {
  check_dir(fs::path(FIXEL_SOURCE_DIR) / "host_sim" / "scenes");
}

TEST_CASE("limits_for is enough for every firmware scene") {
  check_dir(fs::path(FIXEL_SOURCE_DIR) / "firmware" / "scenes");
}
