// Pass 1, the projection: every vertex transformed and projected once into the screen
// cache (4 bytes a vertex, 2 with compact_cache; kNeedsClip marks a vertex to clip).
// Part of the renderer's one translation unit (render/frame_loop.cpp includes it):
// internal linkage, so that the compiler inlines across the jobs as in one file.
#pragma once

#include "frame.hpp"
#include "pieces.hpp"

namespace fixel {
namespace {

// Every vertex of object o transformed and projected once into the screen cache (those of
// the scene's vertices lo .. hi - 1: a VertexShare's part).
void project_object(Frame& f, uint16_t o, uint32_t lo, uint32_t hi) {
  const SceneObject& so = f.scene->objects[o];
  const Mesh& mesh = *so.mesh;
  const ObjectFrame& of = f.obj[o];
  const bool compact = !config::kXyCache || f.cache_y != nullptr;
  CachedVertex* cache = compact ? nullptr : f.cache + of.vbase;
  int16_t* cache_y = compact ? f.cache_y + of.vbase : nullptr;
  const uint32_t first = lo > of.vbase ? lo - of.vbase : 0;
  const uint32_t last = hi <= of.vbase ? 0 : hi - of.vbase < mesh.vertex_count ? hi - of.vbase : mesh.vertex_count;
  for (uint32_t v = first; v < last; ++v) {
    ScreenVertex sv;
    const Vec3<Q16_16> e = eye_position(of.xf, mesh.positions[v]);
    // A saturated eye coordinate sends the triangle to source_pieces, which refuses it.
    const bool ok = !saturated(e) && project(f.vp, e, &sv, false);  // the cache keeps x, y
    if (!config::kClipping && !ok && f.clip_vertex == kNoClipVertex) f.clip_vertex = of.vbase + v;  // FIXEL_CONFIG_CLIPPING
    if (compact) {
      cache_y[v] = ok ? static_cast<int16_t>(sv.y_q4) : kNeedsClip;
    } else {
      cache[v] = ok ? CachedVertex{static_cast<int16_t>(sv.x_q4), static_cast<int16_t>(sv.y_q4)}
                    : CachedVertex{kNeedsClip, 0};
    }
  }
}

}  // namespace
}  // namespace fixel
