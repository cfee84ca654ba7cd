// Band binning: the scans of the triangle list (culling on the cached vertices, the
// clipper for the rest) that collect a band of rows' triangles into the pending list by
// first row.
// Part of the renderer's one translation unit (render/frame_loop.cpp includes it):
// internal linkage, so that the compiler inlines across the jobs as in one file.
#pragma once

#include "frame.hpp"
#include "pieces.hpp"

namespace fixel {
namespace {

// ---- binning: the scans that collect triangles by first row into the pending list ------

// A triangle with a vertex outside near/far/guard band: clipped to find its first row (or
// that it is culled). Not inlined, so its clip buffers stay off the common path's stack.
__attribute__((noinline)) bool collect_clipped(Frame& f, const SceneObject& so, const ObjectFrame& of,
                                              const MeshTriangle& tri, RenderStats& st,
                                              int32_t* first_row) {
  Vec3<Q16_16> eye[3];
  TrianglePiece pieces[kMaxPieces];
  int n = 0;
  bool flipped = false, clipped = false;
  const PieceResult r =
      source_pieces(f.vp, of.xf, *so.mesh, tri, so.cull_backfaces, eye, pieces, &n, &flipped, &clipped);
  if (r == PieceResult::degenerate) ++st.degenerate;
  if (r != PieceResult::ok || !pieces_on_screen(f.vp, pieces, n, first_row)) {
    ++st.triangles_culled;
    return false;
  }
  ++st.triangles_clipped;
  return true;
}

struct ObjectScan {
  const SceneObject* so;
  const ObjectFrame* of;
  const CachedVertex* cache;  // null in compact mode
  const int16_t* cache_y;     // null unless compact
};

// first_row_of for the compact cache and for triangles that need the clipper.
__attribute__((noinline)) bool first_row_slow(Frame& f, const ObjectScan& os, const MeshTriangle& tri,
                                              RenderStats& st, int32_t* first_row) {
  if (os.cache_y != nullptr) {
    const int16_t* cache_y = os.cache_y;
    if (cache_y[tri.v[0]] != kNeedsClip && cache_y[tri.v[1]] != kNeedsClip && cache_y[tri.v[2]] != kNeedsClip) {
      // Rows only; culling (facing, zero area, x off screen) happens at activation.
      ScreenTriangle rows{};
      for (int k = 0; k < 3; ++k) rows.v[k].y_q4 = cache_y[tri.v[k]];
      int32_t y0 = 0, y1 = 0;
      row_range(rows, &y0, &y1);
      if (y1 <= 0 || y0 >= f.vp.height || y0 >= y1) {
        ++st.triangles_culled;
        return false;
      }
      *first_row = y0 < 0 ? 0 : y0;
      return true;
    }
  }
  return collect_clipped(f, *os.so, *os.of, tri, st, first_row);
}

// First row of triangle t, or false when it is culled (or has a bad index). Every scan of
// the triangle list gives the same answer; only the first counts into the real stats (the
// caller counts triangles_in).
__attribute__((always_inline)) inline bool first_row_of(Frame& f, const ObjectScan& os, uint32_t t, RenderStats& st, int32_t* first_row) {
  const Mesh& mesh = *os.so->mesh;
  const MeshTriangle& tri = mesh.triangles[t];
  if (!indices_ok(mesh, tri)) {
    ++st.bad_index;
    return false;
  }
  *first_row = 0;
  if (os.cache == nullptr) return first_row_slow(f, os, tri, st, first_row);
  const CachedVertex& c0 = os.cache[tri.v[0]];
  const CachedVertex& c1 = os.cache[tri.v[1]];
  const CachedVertex& c2 = os.cache[tri.v[2]];
  if (c0.x_q4 == kNeedsClip || c1.x_q4 == kNeedsClip || c2.x_q4 == kNeedsClip)
    return first_row_slow(f, os, tri, st, first_row);
  // Same integers make_pieces would see: the cache holds the snapped projections.
  // signed_area2 of the cached vertices.
  const int64_t area = smul32_wide_small(c1.x_q4 - c0.x_q4, c2.y_q4 - c0.y_q4) -
                       smul32_wide_small(c2.x_q4 - c0.x_q4, c1.y_q4 - c0.y_q4);
  if (area == 0) {
    ++st.degenerate;
    ++st.triangles_culled;
    return false;
  }
  if (area > 0 && os.so->cull_backfaces) {  // front faces have area2 < 0 (y down)
    ++st.triangles_culled;
    return false;
  }
  // pieces_on_screen for one unclipped triangle, without building a piece.
  if (!box_on_screen(f.vp, c0, c1, c2, first_row)) {
    ++st.triangles_culled;
    return false;
  }
  if (*first_row < 0) *first_row = 0;
  return true;
}

// Calls fn(global index, first row) for every triangle that survives culling, in
// submission order.
template <class Fn>
void scan_triangles(Frame& f, bool count, Fn fn) {
  RenderStats& st = count ? *f.st : f.uncounted;
  for (uint16_t o = 0; o < f.scene->object_count; ++o) {
    const ObjectFrame& of = f.obj[o];
    const ObjectScan os{&f.scene->objects[o], &of, config::kXyCache && f.cache != nullptr ? f.cache + of.vbase : nullptr,
                        f.cache_y != nullptr ? f.cache_y + of.vbase : nullptr};
    const uint32_t n = os.so->mesh->triangle_count;
    st.triangles_in += n;  // every one, culled or not (first_row_of no longer counts them)
    for (uint32_t t = 0; t < n; ++t) {
      int32_t fr = 0;
      if (first_row_of(f, os, t, st, &fr)) fn(of.tbase + t, fr);
    }
  }
}

// Collects the triangles that start in the next band of rows [y0, band_end) into the
// pending list, sorted by first row (then submission order): a counting scan picks the
// longest band whose triangles fit max_pending, a second scan places them. The first `skip`
// triangles of row y0 are already done; when the rest of row y0 alone does not fit, the band
// is that row and f.row_more says how many of its triangles are done after this part.
void collect_band(Frame& f, int32_t y0, uint32_t skip) {
  const int32_t h = f.vp.height;
  uint16_t* row = f.row_end;  // per row: count, then (after placing) one past its last entry
  for (int32_t y = y0; y < h; ++y) row[y] = 0;
  const uint32_t cap = f.max_pending;
  // The first collection keeps what its counting scan finds (in order, with first rows), so
  // that when everything fits no second scan is needed: the indices in the pending list, the
  // first rows and the sorted copy in the active list's memory (still empty) when it holds
  // them, else in the pending list's upper two thirds (then up to a third of the list is kept;
  // a 36,480-triangle sphere keeps its 9,700 survivors and skips a scan of 36,480).
  const bool first = y0 == 0 && skip == 0;
  const bool in_act = size_t{4} * cap <= sizeof(ActiveTriangle) * static_cast<size_t>(f.max_act);
  const uint32_t keep_cap = !first ? 0 : (in_act ? cap : cap / 3);
  uint16_t* scratch = keep_cap == 0 ? nullptr
                                    : (in_act ? reinterpret_cast<uint16_t*>(f.act) : f.pending + keep_cap);
  uint32_t kept = 0;
  scan_triangles(f, first, [&](uint32_t g, int32_t fr) {
    if (fr < y0) return;
    ++row[fr];
    if (scratch != nullptr && kept < keep_cap) {
      f.pending[kept] = static_cast<uint16_t>(g);
      scratch[kept++] = static_cast<uint16_t>(fr);
    }
  });
  row[y0] = static_cast<uint16_t>(row[y0] - skip);
  f.row_more = 0;
  uint32_t total = 0;
  int32_t y1 = y0;
  while (y1 < h && total + row[y1] <= cap) total += row[y1++];
  if (y1 == y0) {  // the rest of row y0 does not fit: the next cap of them, in order
    row[y0] = static_cast<uint16_t>(cap);
    f.row_more = skip + cap;
    y1 = y0 + 1;
  }
  uint32_t at = 0;  // row[y] = where row y's entries start
  for (int32_t y = y0; y < y1; ++y) {
    const uint32_t c = row[y];
    row[y] = static_cast<uint16_t>(at);
    at += c;
  }
  const uint32_t limit = at;
  f.band_begin = y0;
  f.band_end = y1;
  const bool all_kept = scratch != nullptr && y1 == h && f.row_more == 0 && kept == limit;
  if (all_kept) {  // a stable counting sort of what the counting scan kept
    uint16_t* sorted = scratch + keep_cap;
    for (uint32_t i = 0; i < kept; ++i) sorted[row[scratch[i]]++] = f.pending[i];
    for (uint32_t i = 0; i < kept; ++i) f.pending[i] = sorted[i];
  }
  if (scratch != nullptr && in_act)
    for (int i = 0; i < f.max_act; ++i) f.act[i].shading = kFreeSlot;  // the slots again
  if (all_kept) return;
  uint32_t seen = 0;  // triangles of row y0 met so far
  scan_triangles(f, false, [&](uint32_t g, int32_t fr) {
    if (fr < y0 || fr >= y1) return;
    if (fr == y0 && seen++ < skip) return;
    // The counts are exact, so only a part of row y0 (then the only row) reaches the limit.
    if (row[fr] < limit) f.pending[row[fr]++] = static_cast<uint16_t>(g);
  });
}

}  // namespace
}  // namespace fixel
