// The double reference behind the RenderOutput interface. Coverage comes from
// the core's geometry pass (fixel::geometry_pass: the core's snapped screen
// vertices and clip weights), so both renderers cover identical pixels by
// construction and compare measures the arithmetic alone; depth, perspective
// interpolation and lighting are the reference's own, in double. 8-bit values
// are floor(255 c + 1/2) of each clamped channel, then quantised to the target
// format with the core's packing, so both renderers share that last step.
#include <algorithm>
#include <cmath>

#include "model/errors.hpp"
#include "reference/scene_ref.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"

namespace fixel::host {
namespace {

std::vector<const Mesh*> mesh_ptrs(const LoadedScene& ls) {
  std::vector<const Mesh*> v;
  for (const auto& m : ls.meshes) v.push_back(m.get());
  return v;
}

std::uint8_t to8(double c) {
  return static_cast<std::uint8_t>(std::floor(std::clamp(c, 0.0, 1.0) * 255 + 0.5));
}

// Timing loop: the complete double pipeline, its own geometry pass included.
class ReferenceLoop final : public FrameLoop {
 public:
  explicit ReferenceLoop(const LoadedScene& ls) : ls_(ls), meshes_(mesh_ptrs(ls)) {}
  void frame() override {
    covered_ = ref::render_scene(ls_.scene, meshes_, fixel::kSubpixelBits).stats.pixels_covered;
  }
  long pixels_covered() const override { return covered_; }

 private:
  const LoadedScene& ls_;
  std::vector<const Mesh*> meshes_;
  long covered_ = 0;
};

void collect(void* ctx, const fixel::GeometryTriangle& t) {
  auto* g = static_cast<ref::GeometryPass*>(ctx);
  ref::GeometryTri r;
  r.object = t.object;
  r.face = t.triangle;
  for (size_t k = 0; k < 3; ++k) {
    r.x[k] = t.screen.v[k].x_q4;
    r.y[k] = t.screen.v[k].y_q4;
    for (size_t j = 0; j < 3; ++j)
      r.bary[k][j] = std::ldexp(static_cast<double>(t.bary[k][j].raw), -30);
  }
  g->tris.push_back(r);
}

}  // namespace

ref::GeometryPass core_geometry(const LoadedScene& ls) {
  const auto cs = make_core_scene(ls, PixelFormat::rgb888);
  ref::GeometryPass g;
  fixel::RenderStats st{};
  if (!fixel::geometry_pass(cs->scene, cs->target, collect, &g, &st))
    throw InputError(
        ls.scene.path +
        ": the core's geometry pass refused the scene (camera or size outside its safe ranges)");
  g.triangles_in = st.triangles_in;
  g.triangles_culled = st.triangles_culled;
  g.triangles_clipped = st.triangles_clipped;
  g.triangles_drawn = st.triangles_drawn;
  return g;
}

RenderOutput reference_output(const LoadedScene& ls, const ref::RefFrame& f, PixelFormat format) {
  Image rgb8(f.width, f.height);
  for (size_t i = 0; i < f.colour.size(); ++i)
    rgb8.px[i] = {to8(f.colour[i][0]), to8(f.colour[i][1]), to8(f.colour[i][2])};
  RenderOutput r;
  r.format = format;
  r.width = f.width;
  r.height = f.height;
  r.packed = pack_frame(rgb8, format, ls.scene.dither);
  r.rgb = unpack_frame(r.packed, f.width, f.height, format);
  r.coverage = f.covered;
  r.stats = {{"triangles_in", f.stats.triangles_in},
             {"triangles_culled", f.stats.triangles_culled},
             {"triangles_clipped", f.stats.triangles_clipped},
             {"triangles_drawn", f.stats.triangles_drawn},
             {"pixels_covered", f.stats.pixels_covered},
             {"pixels_shaded", f.stats.pixels_shaded}};
  return r;
}

RenderOutput render_reference(const LoadedScene& ls, PixelFormat format) {
  const ref::GeometryPass g = core_geometry(ls);
  return reference_output(ls, ref::render_scene(ls.scene, mesh_ptrs(ls), fixel::kSubpixelBits, &g),
                          format);
}

RenderOutput render_reference_own_geometry(const LoadedScene& ls, PixelFormat format) {
  return reference_output(ls, ref::render_scene(ls.scene, mesh_ptrs(ls), fixel::kSubpixelBits),
                          format);
}

std::unique_ptr<FrameLoop> make_reference_loop(const LoadedScene& ls) {
  return std::make_unique<ReferenceLoop>(ls);
}

}  // namespace fixel::host
