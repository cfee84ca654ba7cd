#include "fbdev/fb_scene.hpp"

#include <vector>

#include "fb_scene_data.hpp"  // generated: namespace fw::scenes::fbdev_default

namespace fixel::boards::fbscene {

namespace data = fw::scenes::fbdev_default;

uint16_t width() {
  return data::kWidth;
}
uint16_t height() {
  return data::kHeight;
}
PixelFormat generated_format() {
  return data::kFormat;
}
bool dither() {
  return data::kDither;
}
const Scene& scene() {
  return data::kScene;
}

RendererLimits limits() {
  RendererLimits l;
  l.max_width = data::kWidth;
  l.max_height = data::kHeight;
  l.max_band_lines = 1;
  l.max_bytes_per_pixel = 4;
  l.max_vertices = data::kVertexCount;
  l.max_triangles = data::kTriangleCount;
  l.max_active = 254;  // Linux has RAM to spare; as host_sim's make_core_scene
  l.max_objects = static_cast<uint16_t>(data::kObjectCount);
  return l;
}

RenderTarget target(PixelFormat f) {
  RenderTarget t;
  t.width = data::kWidth;
  t.height = data::kHeight;
  t.format = f;
  t.dither = data::kDither;
  t.band_lines = 1;
  return t;
}

bool render(LineSink& sink, PixelFormat f, RenderStats* stats) {
  const RendererLimits l = limits();
  std::vector<uint8_t> arena(Renderer::arena_bytes(l));
  Renderer r(l, arena.data(), arena.size());
  RenderStats st{};
  const bool ok = r.ok() && r.render(data::kScene, target(f), sink, &st);
  if (stats) *stats = st;
  return ok;
}

bool render_to_memory(PixelFormat f, std::vector<uint8_t>* out, RenderStats* stats) {
  const size_t stride = line_bytes(f, width());
  out->assign(stride * height(), 0);
  FramebufferSink sink(out->data(), width(), height(), f, stride);
  return render(sink, f, stats) && sink.done();
}

}  // namespace fixel::boards::fbscene
