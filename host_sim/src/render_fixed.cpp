// The fixed-point core behind the RenderOutput interface. Coverage is read
// from the core's own output: the frame is rendered again over black and over
// white backgrounds, and a pixel is uncovered exactly when both show their
// background (shading does not depend on the background, so a covered pixel
// cannot match both).
#include "fixel/pixel_format.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"

namespace fixel::host {
namespace {

std::map<std::string, long> stats_map(const fixel::RenderStats& s) {
  return {{"triangles_in", s.triangles_in},
          {"triangles_culled", s.triangles_culled},
          {"triangles_clipped", s.triangles_clipped},
          {"triangles_drawn", s.triangles_drawn},
          {"pixels_covered", s.pixels_covered},
          {"pixels_shaded", s.pixels_shaded},
          {"ram_bytes", s.ram_bytes},
          {"bad_index", s.bad_index},
          {"degenerate", s.degenerate},
          {"zero_normals", s.zero_normals},
          {"capacity_dropped", s.capacity_dropped},
          {"active_peak", s.active_peak}};
}

class FixedLoop final : public FrameLoop {
 public:
  FixedLoop(const LoadedScene& ls, PixelFormat f) : cs_(make_core_scene(ls, f)), frame_(*cs_) {}
  void frame() override { covered_ = frame_.render(cs_->scene.background).pixels_covered; }
  long pixels_covered() const override { return covered_; }

 private:
  std::unique_ptr<CoreScene> cs_;
  CoreFrame frame_;
  long covered_ = 0;
};

}  // namespace

RenderOutput render_fixed(const LoadedScene& ls, PixelFormat format) {
  const auto cs = make_core_scene(ls, format);
  CoreFrame frame(*cs);
  RenderOutput r;
  r.format = format;
  r.width = ls.scene.width;
  r.height = ls.scene.height;
  r.stats = stats_map(frame.render(cs->scene.background));
  r.packed = frame.pixels();
  r.rgb = unpack_frame(r.packed, r.width, r.height, format);

  const fixel::PixelRgb8 black{0, 0, 0}, white{255, 255, 255};
  frame.render(black);
  const Image on_black = unpack_frame(frame.pixels(), r.width, r.height, format);
  frame.render(white);
  const Image on_white = unpack_frame(frame.pixels(), r.width, r.height, format);
  const Image bg_black =
      unpack_frame(pack_frame(Image(r.width, r.height, {0, 0, 0}), format, ls.scene.dither),
                   r.width, r.height, format);
  const Image bg_white =
      unpack_frame(pack_frame(Image(r.width, r.height, {255, 255, 255}), format, ls.scene.dither),
                   r.width, r.height, format);
  r.coverage.assign(r.rgb.px.size(), 0);
  for (size_t i = 0; i < r.coverage.size(); ++i)
    r.coverage[i] = !(on_black.px[i] == bg_black.px[i] && on_white.px[i] == bg_white.px[i]);
  return r;
}

std::unique_ptr<FrameLoop> make_fixed_loop(const LoadedScene& ls, PixelFormat format) {
  return std::make_unique<FixedLoop>(ls, format);
}

std::unique_ptr<FrameLoop> make_frame_loop(RendererKind k, const LoadedScene& ls,
                                           PixelFormat format) {
  return k == RendererKind::fixed ? make_fixed_loop(ls, format) : make_reference_loop(ls);
}

}  // namespace fixel::host
