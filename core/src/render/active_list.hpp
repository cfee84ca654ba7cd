// The active list per row: the x order by span start (the row sort, the merge of new
// entries) and advance_row (walks stepped, finished entries freed, the order kept).
// Part of the renderer's one translation unit (render/frame_loop.cpp includes it):
// internal linkage, so that the compiler inlines across the jobs as in one file.
#pragma once

#include "frame.hpp"

namespace fixel {
namespace {

// ---- the active list: x order by span start, the walks stepped to the next row --------

// Inserts the slot at xorder[m] into the sorted xorder[0 .. m) by span start
// (SpanBounds::lo), after the entries with the same start: its place by binary search (a new
// entry may belong far from the end: every activation is appended), then the entries after
// it move up by one.
__attribute__((always_inline)) inline void insert_by_start(Frame& f, int m, uint8_t slot, int32_t lo) noexcept {
  int a = 0, b = m;  // the first entry with a later start is in [a, b]
  while (a < b) {
    const int mid = (a + b) >> 1;
    if (f.bounds[f.xorder[mid]].lo > lo) {
      b = mid;
    } else {
      a = mid + 1;
    }
  }
  for (int j = m; j > a; --j) f.xorder[j] = f.xorder[j - 1];
  f.xorder[a] = slot;
}

// The x order by span start for this row: advance_row kept xorder[0 .. n_sorted) sorted as it
// moved the walks, so only the entries activated since (appended) are inserted. (Sorting
// the whole list each row, S1 Gouraud spent 8 instructions a covered pixel here.) The order
// among equal starts does not matter: such spans overlap, and a cluster's winners depend
// on depth and submission order only.
// Many new entries at once (a fine mesh activates dozens a row into a list of a hundred or
// more): they are sorted among themselves in the depth line's memory (unused until the row's
// clusters), then merged into the sorted part from the back, old entries first on equal starts:
// the same order as inserting them one by one, without moving the list once per entry (on the
// 36,480-triangle sphere those moves were 2.7 M instructions a frame).
// The counting sort below only where the build optimises for speed: at -Os (Cortex-M0, whose
// minimal build has little code to spare) the insertion sort alone (same order).
#if defined(__OPTIMIZE_SIZE__)
constexpr bool kCountingSort = false;
#else
constexpr bool kCountingSort = true;
#endif

void sort_row(Frame& f) noexcept {
  const int m = f.n_sorted, n = f.n_act, k = n - m;
  constexpr int kFewNew = 4;
  if (k < kFewNew || static_cast<size_t>(k) > sizeof(int32_t) * static_cast<size_t>(f.vp.width)) {
    for (int i = m; i < n; ++i) {
      const uint8_t s = f.xorder[i];
      insert_by_start(f, i, s, f.bounds[s].lo);
    }
  } else {
    uint8_t* t = reinterpret_cast<uint8_t*>(f.depth);
    int32_t mn = f.vp.width, mx = 0;  // the new entries' starts
    for (int i = 0; kCountingSort && i < k; ++i) {
      const int32_t lo = f.bounds[f.xorder[m + i]].lo;
      mn = lo < mn ? lo : mn;
      mx = lo > mx ? lo : mx;
    }
    const int32_t range = mx - mn + 1;
    if (kCountingSort && k <= f.vp.width && range <= f.vp.width && k * k > 4 * range) {
      // Many entries over few columns: a counting sort by start (stable: the same order as
      // the insertion sort below), counts in the depth line, the result in the winner line.
      // On the 36,480-triangle sphere the insertion sort was 1.4 M instructions a frame.
      t = f.winner;
      int32_t* at = f.depth;
      for (int32_t x = 0; x < range; ++x) at[x] = 0;
      for (int i = 0; i < k; ++i) ++at[f.bounds[f.xorder[m + i]].lo - mn];
      int32_t sum = 0;
      for (int32_t x = 0; x < range; ++x) {
        const int32_t c = at[x];
        at[x] = sum;
        sum += c;
      }
      for (int i = 0; i < k; ++i) {
        const uint8_t s = f.xorder[m + i];
        t[at[f.bounds[s].lo - mn]++] = s;
      }
    } else {
      for (int i = 0; i < k; ++i) {  // stable insertion sort of the new entries by start
        const uint8_t s = f.xorder[m + i];
        const uint16_t lo = f.bounds[s].lo;
        int j = i;
        for (; j > 0 && f.bounds[t[j - 1]].lo > lo; --j) t[j] = t[j - 1];
        t[j] = s;
      }
    }
    int a = m - 1, b = k - 1, out = n - 1;
    while (b >= 0) {
      if (a >= 0 && f.bounds[f.xorder[a]].lo > f.bounds[t[b]].lo) {
        f.xorder[out--] = f.xorder[a--];
      } else {
        f.xorder[out--] = t[b--];
      }
    }
  }
  f.n_sorted = n;
}

// Moves the entries' walks to row next_y, frees the finished ones, and keeps the x order
// sorted by the new span starts (they change little from row to row: nearly always one
// compare against the previous entry's start, which is in a register).
void advance_row(Frame& f, int32_t next_y) noexcept {
  int m = 0;
  int32_t last_lo = 0;  // the largest start in xorder[0 .. m): xorder[m - 1]'s
  for (int i = 0; i < f.n_act; ++i) {
    const uint8_t slot = f.xorder[i];
    ActiveTriangle& a = f.act[slot];
    if (a.y_end <= next_y) {
      a.shading = kFreeSlot;
      continue;
    }
    advance_active(a);
    set_bounds(f, slot);
    const int32_t lo = f.bounds[slot].lo;
    if (m == 0 || lo >= last_lo) {  // already in place (positions m .. i are read)
      f.xorder[m++] = slot;
      last_lo = lo;
    } else {
      insert_by_start(f, m++, slot, lo);
    }
  }
  f.n_act = m;
  f.n_sorted = m;
}

}  // namespace
}  // namespace fixel
