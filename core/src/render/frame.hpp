// Frame: everything one frame needs (pointers into the arena, the band, the active list),
// and its small accessors every job uses (a slot's span bounds, the shading cache's slots).
// Part of the renderer's one translation unit (render/frame_loop.cpp includes it):
// internal linkage, so that the compiler inlines across the jobs as in one file.
#pragma once

#include "arena_layout.hpp"
#include "fixel/raster_span.hpp"

namespace fixel {
namespace {

// Everything one frame needs, on the stack of render().
struct Frame {
  const Scene* scene;
  RenderTarget tgt;
  Viewport vp;
  RenderStats* st;
  RenderStats uncounted;  // where the repeated scans of the triangle list count
  ObjectFrame* obj;
  CachedVertex* cache;   // xy cache (default)
  int16_t* cache_y;      // compact cache: y only (RendererLimits::compact_cache)
  ShadeSlot* shade;      // vertex shading cache, direct-mapped by global vertex index
  uint32_t shade_mask;   // its slots - 1 (shade null when it has none)
  uint16_t* row_end;     // per row of the band: one past its last pending entry
  uint16_t* pending;     // the band's triangles (global index), by first row
  uint32_t max_pending;
  int32_t band_begin, band_end;  // rows [band_begin, band_end) are collected
  uint32_t row_more;             // > 0: row band_begin has more triangles than these
  int32_t* depth;
  uint8_t* winner;
  uint8_t* band;
  size_t stride;
  ActiveTriangle* act;   // slots; a free slot has shading == kFreeSlot
  uint8_t* xorder;       // the n_act used slots, sorted by span start before each row
  SpanBounds* bounds;    // per slot: its span on the current row
  int n_act;
  int n_sorted;          // xorder[0 .. n_sorted) is sorted (the rest: activated since)
  int max_act;
  int free_hint;         // where the search for a free slot starts
  // Rows that more entries cross than the list holds (render_crowded_row): while `crowded`,
  // each row is rebuilt from a scan of the triangle list instead of the pending list.
  bool crowded;
  bool no_room;          // set by an activation that did not fit (nothing was taken)
  bool rescan;           // activating for render_crowded_row: pieces off the row take no slot
  uint32_t count_from;   // crowded: triangles of this row from this index on are counted
  uint32_t clip_vertex;  // the first vertex (scene index) the projection found to need clipping
};

constexpr uint32_t kNoClipVertex = 0xFFFFFFFFu;

constexpr uint8_t kFreeSlot = 0xFF;

// Sets the slot's SpanBounds from its walks: active_span's bounds over the screen's width,
// stored without active_span's test (through it S1 Gouraud took 2.4 instructions a pixel
// more), so the bounds are empty exactly when active_span's are.
__attribute__((always_inline)) inline void set_bounds(Frame& f, uint8_t slot) noexcept {
  int32_t lo = 0, hi = 0;
  clamped_row_bounds(f.act[slot], 0, f.vp.width, &lo, &hi);
  f.bounds[slot] = {static_cast<uint16_t>(lo), static_cast<uint16_t>(hi)};
}

// The vertex shading cache's slot for global vertex gv (null without a cache, or for an index
// the 16-bit tag cannot name), and whether it holds that vertex.
// Direct-mapped on gv ^ (gv >> 6): consecutive vertices still take distinct slots (within each
// aligned run of 64), and a UV sphere whose rings are 64 j + 1 vertices apart no longer has a
// quad's two rings collide (192 segments: two of a quad's vertices shared a slot, and 1.96 of
// every drawn triangle's 3 vertices missed; 1.13 with the fold).
inline ShadeSlot* shade_slot(const Frame& f, uint32_t gv) noexcept {
  return f.shade != nullptr && gv < 0xFFFFu ? &f.shade[(gv ^ (gv >> 6)) & f.shade_mask] : nullptr;
}
inline uint16_t shade_tag(uint32_t gv) noexcept { return static_cast<uint16_t>(gv + 1u); }

}  // namespace
}  // namespace fixel
