#include "src/limits_for.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <vector>

#include "fixel/checksum_sink.hpp"
#include "model/errors.hpp"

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

namespace {

template <class T>
void set_field(T& field, const std::string& name, long value) {
  if (value < 0 || static_cast<unsigned long>(value) > std::numeric_limits<T>::max())
    throw InputError("--limit " + name + ": " + std::to_string(value) + " is outside 0.." +
                     std::to_string(static_cast<unsigned long>(std::numeric_limits<T>::max())));
  field = static_cast<T>(value);
}

}  // namespace

void set_limit(fixel::RendererLimits& l, const std::string& name, long value) {
  if (name == "max_width") return set_field(l.max_width, name, value);
  if (name == "max_height") return set_field(l.max_height, name, value);
  if (name == "max_band_lines") return set_field(l.max_band_lines, name, value);
  if (name == "max_bytes_per_pixel") return set_field(l.max_bytes_per_pixel, name, value);
  if (name == "max_vertices") return set_field(l.max_vertices, name, value);
  if (name == "max_triangles") return set_field(l.max_triangles, name, value);
  if (name == "max_active") return set_field(l.max_active, name, value);
  if (name == "max_pending") return set_field(l.max_pending, name, value);
  if (name == "max_objects") return set_field(l.max_objects, name, value);
  if (name == "shade_cache") return set_field(l.shade_cache, name, value);
  if (name == "compact_cache") {
    if (value != 0 && value != 1) throw InputError("--limit compact_cache: expected 0 or 1");
    l.compact_cache = value == 1;
    return;
  }
  throw InputError("--limit " + name +
                   ": unknown limit (expected max_width, max_height, max_band_lines, max_bytes_per_pixel, "
                   "max_vertices, max_triangles, max_active, max_pending, max_objects, shade_cache, compact_cache)");
}

std::pair<std::string, long> parse_limit(const std::string& text) {
  const size_t eq = text.find('=');
  char* end = nullptr;
  const std::string value = eq == std::string::npos ? "" : text.substr(eq + 1);
  const long v = value.empty() ? -1 : std::strtol(value.c_str(), &end, 10);
  if (eq == std::string::npos || value.empty() || *end != '\0')
    throw InputError("--limit " + text + ": expected NAME=VALUE, e.g. max_active=48");
  fixel::RendererLimits probe;
  set_limit(probe, text.substr(0, eq), v);  // checks the name and the range now
  return {text.substr(0, eq), v};
}

}  // namespace fixel::host
