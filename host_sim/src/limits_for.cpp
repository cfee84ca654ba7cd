#include "src/limits_for.hpp"

#include <algorithm>
#include <vector>

#include "fixel/checksum_sink.hpp"

namespace fixel::host {

fixel::RendererLimits limits_for(const fixel::Scene& scene, const fixel::RenderTarget& target) {
  fixel::RendererLimits l;
  l.max_width = target.width;
  l.max_height = target.height;
  l.max_band_lines = std::max<std::uint16_t>(1, target.band_lines);
  l.max_bytes_per_pixel = static_cast<std::uint8_t>((fixel::bits_per_pixel(target.format) + 7) / 8);
  l.max_objects = std::max<std::uint16_t>(1, scene.object_count);
  std::uint32_t vertices = 0, triangles = 0;
  for (std::uint16_t o = 0; o < scene.object_count; ++o) {
    if (scene.objects[o].mesh == nullptr) continue;
    vertices += scene.objects[o].mesh->vertex_count;
    triangles += scene.objects[o].mesh->triangle_count;
  }
  l.max_vertices = vertices;
  l.max_triangles = triangles;

  // The measured part: one frame with room for everything.
  fixel::RendererLimits wide = l;
  wide.max_active = 254;
  wide.max_pending = 0;
  std::vector<std::uint8_t> arena(fixel::Renderer::arena_bytes(wide));
  fixel::Renderer r(wide, arena.data(), arena.size());
  fixel::ChecksumSink sink;
  fixel::RenderStats st{};
  if (!r.render(scene, target, sink, &st)) return l;  // what the frame lacks is not a limit here
  l.max_active = static_cast<std::uint16_t>(std::clamp<std::uint32_t>(st.active_peak, 1, 254));
  // Every triangle not culled in the first pass goes through the pending list (with the
  // full screen cache those are exactly the drawn ones).
  l.max_pending = static_cast<std::uint16_t>(std::max<std::uint32_t>(1, st.triangles_drawn));
  return l;
}

}  // namespace fixel::host
