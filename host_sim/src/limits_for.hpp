// limits_for: the RendererLimits one scene needs on one target, measured (host only: it
// renders the frame once with generous limits and reads the stats).
// Owns: limits_for. The limits are exact for everything the scene's arrays and the target
// fix (width, height, band, bytes per pixel, objects, vertices, triangles) and measured for
// the rest: max_active is the frame's active_peak (no row rendered in groups; at most 254,
// the list's size limit: more crowded rows stay complete, only slower) and max_pending the
// triangles collected (one pass over the triangle list). The vertex shading cache stays at
// its default and the screen cache is the full one.
#pragma once

#include <string>
#include <utility>

#include "fixel/renderer.hpp"
#include "src/core_scene.hpp"

namespace fixel::host {

fixel::RendererLimits limits_for(const fixel::Scene& scene, const fixel::RenderTarget& target);

// Sets the RendererLimits field called `name` (max_width, max_height, max_band_lines,
// max_bytes_per_pixel, max_vertices, max_triangles, max_active, max_pending, max_objects,
// shade_cache, compact_cache) to `value`; throws InputError for another name or a value out
// of the field's range.
void set_limit(fixel::RendererLimits& l, const std::string& name, long value);
// "NAME=VALUE" (fixel-sim --limit) as a pair for LoadedScene::limit_overrides, checked by
// set_limit; throws InputError naming the option.
std::pair<std::string, long> parse_limit(const std::string& text);
inline fixel::RendererLimits limits_for(const CoreScene& cs) { return limits_for(cs.scene, cs.target); }

}  // namespace fixel::host
