// scene_valid: the checks that refuse a frame before anything is sent (scene_check.hpp).
#include "scene_check.hpp"

#include "fixel/config.hpp"

namespace fixel {
namespace detail {

bool scene_valid(const Scene& s, const RenderTarget& t, const RendererLimits* l, RenderStats& st) noexcept {
  if (t.width == 0 || t.height == 0 || t.band_lines == 0 || !band_set_valid(t.bands)) return refuse(st, FrameLimit::target);
  if (static_cast<int>(t.format) >= kPixelFormatCount) return refuse(st, FrameLimit::target);  // not a PixelFormat
  if (!pixel_format_compiled_in(t.format))
    return refuse(st, FrameLimit::format_compiled_out, 0, static_cast<uint32_t>(t.format));
  if (kMaxLights < 8 && s.lighting.light_count > kMaxLights)  // the full build clamps
    return refuse(st, FrameLimit::max_lights, kMaxLights, s.lighting.light_count);
  if (s.object_count > 0 && s.objects == nullptr) return refuse(st, FrameLimit::scene);
  if (!config::kBandSplit && (!band_sets_equal(t.bands, BandSet{}) || t.vertices != nullptr))
    return refuse(st, FrameLimit::band_split_compiled_out);
  if (l != nullptr) {
    if (t.width > l->max_width) return refuse(st, FrameLimit::max_width, l->max_width, t.width);
    if (t.height > l->max_height) return refuse(st, FrameLimit::max_height, l->max_height, t.height);
    if (t.band_lines > l->max_band_lines)
      return refuse(st, FrameLimit::max_band_lines, l->max_band_lines, t.band_lines);
    if (s.object_count > l->max_objects)
      return refuse(st, FrameLimit::max_objects, l->max_objects, s.object_count);
    const uint32_t bytes = (bits_per_pixel(t.format) + 7u) / 8u;
    if (bytes > l->max_bytes_per_pixel)
      return refuse(st, FrameLimit::max_bytes_per_pixel, l->max_bytes_per_pixel, bytes);
  }
  uint32_t verts = 0, tris = 0;
  for (uint16_t o = 0; o < s.object_count; ++o) {
    const SceneObject& so = s.objects[o];
    if (so.mesh == nullptr || so.material == nullptr) return refuse(st, FrameLimit::scene);
    if (!shading_compiled_in(so.shading))
      return refuse(st, FrameLimit::shading_compiled_out, 0, static_cast<uint32_t>(so.shading));
    if (so.mesh->vertex_count > 0 && so.mesh->positions == nullptr) return refuse(st, FrameLimit::scene);
    if (so.mesh->triangle_count > 0 && so.mesh->triangles == nullptr) return refuse(st, FrameLimit::scene);
    if (so.mesh->triangle_count > kMaxTotalTriangles) return refuse(st, FrameLimit::scene);
    verts += so.mesh->vertex_count;
    tris += so.mesh->triangle_count;
    if (tris > kMaxTotalTriangles) return refuse(st, FrameLimit::max_triangles, kMaxTotalTriangles, tris);
  }
  if (l != nullptr && verts > l->max_vertices) return refuse(st, FrameLimit::max_vertices, l->max_vertices, verts);
  if (l != nullptr && tris > l->max_triangles) return refuse(st, FrameLimit::max_triangles, l->max_triangles, tris);
  return true;
}

}  // namespace detail
}  // namespace fixel
