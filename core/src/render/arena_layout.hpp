// What the caller's arena holds for one frame (the per-object, per-vertex, per-row and
// per-slot arrays) and where each starts: layout_for, also Renderer::arena_bytes.
// Part of the renderer's one translation unit (render/frame_loop.cpp includes it):
// internal linkage, so that the compiler inlines across the jobs as in one file.
#pragma once

#include "fixel/lighting_fast.hpp"
#include "fixel/raster_active.hpp"
#include "fixel/renderer.hpp"

namespace fixel {
namespace {

constexpr int16_t kNeedsClip = INT16_MIN;

struct CachedVertex {
  int16_t x_q4, y_q4;  // x_q4 == kNeedsClip: outside near/far/guard band
};

// One slot of the vertex shading cache (RendererLimits::shade_cache): a source vertex's
// Gouraud colour (Rgb15, UQ1.15) or its Phong normal as set_planes takes it (Q1.15), and its
// depth. Stored only from unclipped triangles, where the depth is the vertex's own.
struct ShadeSlot {
  uint16_t tag;      // global vertex index + 1; 0: empty
  uint16_t v[3];
  UQ4_28 z;          // near / w (ScreenVertex::z)
};
static_assert(sizeof(ShadeSlot) == 12, "the RAM formula in renderer.hpp counts 12 B per slot");

struct ObjectFrame {
  ObjectXform xf;
  FastShading fast;
  uint32_t vbase, tbase;
  bool fast_ok;
};

// A slot's span on the current row, clipped to the screen: [lo, hi), empty when lo >= hi
// (active_span's result, set whenever the entry's walks move: the row sort and the sweep then
// read these 4 bytes instead of the 136-byte entry).
struct SpanBounds {
  uint16_t lo, hi;  // in [0, width]
};

struct Layout {
  size_t objects, cache, shade, rows, pending, depth, winner, band, active, xorder, bounds, total;
};

size_t align8(size_t v) noexcept { return (v + 7u) & ~size_t{7}; }

// Entries of the pending list: max_pending (0: max_triangles), at least max_active (shorter
// lists only cost passes), at most max_triangles.
uint32_t pending_capacity(const RendererLimits& l) noexcept {
  uint32_t p = l.max_pending == 0 ? l.max_triangles : l.max_pending;
  if (p < l.max_active) p = l.max_active;
  return p < l.max_triangles ? p : l.max_triangles;
}

// Slots of the vertex shading cache: shade_cache rounded down to a power of two (0: none).
uint32_t shade_slots(const RendererLimits& l) noexcept {
  uint32_t n = l.shade_cache;
  while ((n & (n - 1)) != 0) n &= n - 1;
  return n;
}

Layout layout_for(const RendererLimits& l) noexcept {
  Layout o{};
  size_t at = 0;
  auto take = [&at](size_t bytes) {
    const size_t here = at;
    at = align8(at + bytes);
    return here;
  };
  o.objects = take(sizeof(ObjectFrame) * l.max_objects);
  o.cache = take((l.compact_cache ? sizeof(int16_t) : sizeof(CachedVertex)) * l.max_vertices);
  o.shade = take(sizeof(ShadeSlot) * shade_slots(l));
  o.rows = take(sizeof(uint16_t) * l.max_height);
  o.pending = take(sizeof(uint16_t) * pending_capacity(l));
  o.depth = take(sizeof(int32_t) * l.max_width);
  o.winner = take(sizeof(uint8_t) * l.max_width);
  o.band = take(size_t{l.max_band_lines} * l.max_width * l.max_bytes_per_pixel);
  o.active = take(sizeof(ActiveTriangle) * l.max_active);
  o.xorder = take(sizeof(uint8_t) * l.max_active);
  o.bounds = take(sizeof(SpanBounds) * l.max_active);
  o.total = at;
  return o;
}

}  // namespace
}  // namespace fixel
