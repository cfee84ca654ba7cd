// Visibility and shading of one row (render_row): the sweep of the sorted spans, a span
// that overlaps no other shaded directly, overlapping ones resolved per pixel (nearest wins,
// ties to the first submitted), then each run shaded by the span loop (raster/).
// Part of the renderer's one translation unit (render/frame_loop.cpp includes it):
// internal linkage, so that the compiler inlines across the jobs as in one file.
#pragma once

#include "active_list.hpp"
#include "fixel/raster_span.hpp"

namespace fixel {
namespace {

struct RowShader {
  Frame& f;
  int32_t y;
  uint8_t* line;
  uint32_t covered = 0, shaded = 0;
  // The span context, built once a row per object: kept in Frame across rows instead, and
  // read through the reference, it measured 1.3 instructions a pixel slower (S1 Gouraud).
  int ctx_object = -1;  // the object `ctx` was built for
  SpanContext ctx{};

  void background(int32_t x0, int32_t x1) noexcept {
    if (x1 > x0) fill_run(f.tgt.format, f.tgt.dither, f.scene->background, y, x0, x1, line);
  }
  // always_inline, as flush below: once per span; at -Os (Cortex-M0) GCC would call them.
  __attribute__((always_inline)) void span(uint8_t slot, int32_t x0, int32_t x1) noexcept {
    const ActiveTriangle& a = f.act[slot];
    covered += static_cast<uint32_t>(x1 - x0);
    // Flat runs are filled here, not through shade_span's flat case: the call and its
    // dispatch cost S1-flat about 11 instructions a covered pixel (callgrind).
    if (a.shading == static_cast<uint8_t>(Shading::flat)) {
      fill_run(f.tgt.format, f.tgt.dither, a.v.flat, y, x0, x1, line);
      shaded += static_cast<uint32_t>(x1 - x0);
      return;
    }
    if (a.object != ctx_object) {
      const SceneObject& so = f.scene->objects[a.object];
      const ObjectFrame& of = f.obj[a.object];
      // Only Phong spans read the fast shading (Gouraud lit its vertices at activation).
      const bool fast = of.fast_ok && so.shading == Shading::phong;
      ctx = make_span_context(f.tgt.format, f.tgt.dither, f.tgt.affine, &f.vp, so.material,
                              &f.scene->lighting, fast ? &of.fast : nullptr);
      ctx_object = a.object;
    }
    shaded += shade_span(ctx, a, y, x0, x1, line);
  }
  // Overlapping spans xorder[b .. e) over [cx0, cx1): per-pixel depth, then the runs.
  // The nearest wins; on equal depth the triangle submitted first. Every pixel some span
  // covers is covered, as where spans do not overlap.
  void cluster(int b, int e, int32_t cx0, int32_t cx1) noexcept {
    int32_t* d = f.depth;
    uint8_t* win = f.winner;
    // d[x] is read only once win[x] names a winner, which also wrote it.
    for (int32_t x = cx0; x < cx1; ++x) win[x] = kNoWinner;
    for (int i = b; i < e; ++i) {
      const uint8_t slot = f.xorder[i];
      const ActiveTriangle& a = f.act[slot];
      const int32_t x0 = f.bounds[slot].lo, x1 = f.bounds[slot].hi;
      if (x0 >= x1) continue;
      int32_t z = depth_at(a, x0);
      const int32_t dz = depth_step(a);
      for (int32_t x = x0; x < x1; ++x) {
        if (win[x] == kNoWinner || z > d[x] || (z == d[x] && a.order < f.act[win[x]].order)) {
          d[x] = z;
          win[x] = slot;
        }
        // Modular step: the value after the span's last pixel may leave int32 for a
        // triangle with an extreme depth slope, but it is never used.
        z = static_cast<int32_t>(static_cast<uint32_t>(z) + static_cast<uint32_t>(dz));
      }
    }
    for (int32_t x = cx0; x < cx1;) {
      const uint8_t id = win[x];
      int32_t r = x + 1;
      while (r < cx1 && win[r] == id) ++r;
      if (id == kNoWinner) {
        background(x, r);
      } else {
        span(id, x, r);
      }
      x = r;
    }
  }
};

// Visibility and shading of one row: spans in x order; a span that overlaps no other is
// shaded directly (no depth test needed), overlapping ones are resolved per pixel first.
__attribute__((noinline)) void render_row(Frame& f, int32_t y, uint8_t* line) noexcept {
  const int32_t w = f.vp.width;
  sort_row(f);
  RowShader rs{f, y, line};
  int32_t cursor = 0;                   // everything left of it is written
  int cb = -1, ce = -1;                  // the open cluster: xorder[cb .. ce)
  int32_t cx0 = 0, cx1 = 0;
  auto flush = [&]() __attribute__((always_inline)) {
    if (cb < 0) return;
    rs.background(cursor, cx0);
    if (ce - cb == 1) {
      rs.span(f.xorder[cb], cx0, cx1);
    } else {
      rs.cluster(cb, ce, cx0, cx1);
    }
    cursor = cx1;
    cb = -1;
  };
  for (int i = 0; i < f.n_act; ++i) {
    const SpanBounds b = f.bounds[f.xorder[i]];
    if (b.lo >= b.hi) continue;
    const int32_t x0 = b.lo, x1 = b.hi;
    if (cb >= 0 && x0 < cx1) {  // overlaps the open cluster
      if (x1 > cx1) cx1 = x1;
      ce = i + 1;
      continue;
    }
    flush();
    cb = i;
    ce = i + 1;
    cx0 = x0;
    cx1 = x1;
  }
  flush();
  rs.background(cursor, w);
  f.st->pixels_covered += rs.covered;
  f.st->pixels_shaded += rs.shaded;
}

}  // namespace
}  // namespace fixel
