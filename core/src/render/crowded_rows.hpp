// Rows that more entries cross than the active list holds: rebuilt from scans of the
// triangle list, in groups that fit the list (render_crowded_row); the same frame.
// Part of the renderer's one translation unit (render/frame_loop.cpp includes it):
// internal linkage, so that the compiler inlines across the jobs as in one file.
#pragma once

#include "binning.hpp"
#include "triangle_setup.hpp"
#include "visibility.hpp"

namespace fixel {
namespace {

// ---- rows that more entries cross than the active list holds ----------------------------

// Empties the active list (its slots serve render_crowded_row's groups).
void clear_slots(Frame& f) noexcept {
  for (int i = 0; i < f.max_act; ++i) f.act[i].shading = kFreeSlot;
  f.n_act = 0;
  f.n_sorted = 0;
  f.free_hint = 0;
}

// Can triangle `tri` of the scanned object have row y? From its cached rows when its
// vertices need no clipping (exact: the rows row_range gives); otherwise yes (first_row_of
// and the activation decide, and activation skips its pieces off the row).
__attribute__((always_inline)) inline bool may_have_row(const ObjectScan& os, const MeshTriangle& tri, int32_t y) noexcept {
  int32_t ys[3];
  for (int k = 0; k < 3; ++k) {
    if (os.cache != nullptr) {
      if (os.cache[tri.v[k]].x_q4 == kNeedsClip) return true;
      ys[k] = os.cache[tri.v[k]].y_q4;
    } else {
      if (os.cache_y[tri.v[k]] == kNeedsClip) return true;
      ys[k] = os.cache_y[tri.v[k]];
    }
  }
  const int32_t lo = ys[0] < ys[1] ? (ys[0] < ys[2] ? ys[0] : ys[2]) : (ys[1] < ys[2] ? ys[1] : ys[2]);
  const int32_t hi = ys[0] > ys[1] ? (ys[0] > ys[2] ? ys[0] : ys[2]) : (ys[1] > ys[2] ? ys[1] : ys[2]);
  int32_t y0 = 0, y1 = 0;
  centres_in(lo, hi, &y0, &y1);
  return y0 <= y && y < y1;
}

// scan_triangles for one row: fn(global index, first row) for the triangles that survive
// culling and may have row y, in submission order, counting into f.uncounted. The cached
// rows reject most triangles before first_row_of's culling.
template <class Fn>
void scan_row(Frame& f, int32_t y, Fn fn) {
  for (uint16_t o = 0; o < f.scene->object_count; ++o) {
    const ObjectFrame& of = f.obj[o];
    const ObjectScan os{&f.scene->objects[o], &of, f.cache != nullptr ? f.cache + of.vbase : nullptr,
                        f.cache_y != nullptr ? f.cache_y + of.vbase : nullptr};
    const Mesh& mesh = *os.so->mesh;
    for (uint32_t t = 0; t < mesh.triangle_count; ++t) {
      if (!indices_ok(mesh, mesh.triangles[t]) || !may_have_row(os, mesh.triangles[t], y)) continue;
      int32_t fr = 0;
      if (first_row_of(f, os, t, f.uncounted, &fr) && fr <= y) fn(of.tbase + t, fr);
    }
  }
}

// Activates, at row y, every piece that has row y, in submission order: a scan of the
// triangle list. When the next triangle does not fit, group() is called (it must empty the
// list) and the triangle activated again. Stats are counted once per triangle (count: at its
// first row, from f.count_from on); the others go to f.uncounted.
template <class Group>
void activate_row(Frame& f, int32_t y, bool count, Group group) {
  f.rescan = true;
  RenderStats* const real = f.st;
  scan_row(f, y, [&](uint32_t g, int32_t fr) {
    f.st = count && fr == y && g >= f.count_from ? real : &f.uncounted;
    for (;;) {
      f.no_room = false;
      activate(f, g, y);
      if (!f.no_room) break;
      group();  // max_active >= kMaxPieces: an empty list takes any triangle
    }
  });
  f.st = real;
  f.rescan = false;
}

// The winner line's values while a crowded row is resolved (render_crowded_row).
constexpr uint8_t kCovered = 0;  // some entry covers the pixel; depth[x] is the nearest
constexpr uint8_t kClaimed = 1;  // its winner has been shaded

// Calls pixel(slot, x, z) for each pixel x of each listed entry's span, entry by entry in
// list order, z its depth there (stepped as cluster() steps it), then done(slot, x1).
template <class Pixel, class Done>
void each_span_pixel(Frame& f, Pixel pixel, Done done) noexcept {
  for (int i = 0; i < f.n_act; ++i) {
    const uint8_t slot = f.xorder[i];
    const int32_t x0 = f.bounds[slot].lo, x1 = f.bounds[slot].hi;
    if (x0 >= x1) continue;
    const ActiveTriangle& a = f.act[slot];
    int32_t z = depth_at(a, x0);
    const int32_t dz = depth_step(a);
    for (int32_t x = x0; x < x1; ++x) {
      pixel(slot, x, z);
      z = static_cast<int32_t>(static_cast<uint32_t>(z) + static_cast<uint32_t>(dz));  // as cluster()
    }
    done(slot, x1);
  }
}

// Depth of the listed entries into the depth line: the nearest so far (the first on equal
// depth: entries come in submission order).
void group_depth(Frame& f) noexcept {
  int32_t* d = f.depth;
  uint8_t* win = f.winner;
  each_span_pixel(
      f,
      [&](uint8_t, int32_t x, int32_t z) {
        if (win[x] == kNoWinner || z > d[x]) {
          d[x] = z;
          win[x] = kCovered;
        }
      },
      [](uint8_t, int32_t) {});
}

// Shades the pixels the listed entries won: an entry wins an unclaimed pixel where its depth
// is the line's (the first such in submission order, as cluster()'s tie rule); each run of
// won pixels is one span, the same runs as cluster() makes.
void group_shade(Frame& f, RowShader& rs) noexcept {
  const int32_t* d = f.depth;
  uint8_t* win = f.winner;
  int32_t run = -1;  // start of the open run of won pixels
  each_span_pixel(
      f,
      [&](uint8_t slot, int32_t x, int32_t z) {
        if (win[x] == kCovered && z == d[x]) {
          win[x] = kClaimed;
          if (run < 0) run = x;
        } else if (run >= 0) {
          rs.span(slot, run, x);
          run = -1;
        }
      },
      [&](uint8_t slot, int32_t x1) {
        if (run >= 0) rs.span(slot, run, x1);
        run = -1;
      });
}

// A row with more entries than the active list holds (or the first row after such a
// row): its entries are activated from a scan of the triangle list, in groups that fit the
// list. If they fit in one, that is the active list again: returns false, and the caller
// renders the row as usual (render_row, advance_row; not called here, so that render()
// keeps advance_row inlined). Otherwise the groups' depths are resolved in the depth line, then a second scan shades
// each pixel once, from the group of its winner. Slower (two scans of the triangle list
// per such row), never different: the same winners, runs and spans as render_row.
__attribute__((noinline)) bool render_crowded_row(Frame& f, int32_t y, uint8_t* line) noexcept {
  clear_slots(f);
  uint32_t entries = 0;
  bool grouped = false;
  activate_row(f, y, true, [&]() {
    if (!grouped)
      for (int32_t x = 0; x < f.vp.width; ++x) f.winner[x] = kNoWinner;
    grouped = true;
    entries += static_cast<uint32_t>(f.n_act);
    group_depth(f);
    clear_slots(f);
  });
  entries += static_cast<uint32_t>(f.n_act);
  if (entries > f.st->active_peak) f.st->active_peak = entries;
  f.count_from = 0;
  if (!grouped) {  // they fit: the list holds every entry of the row again
    f.crowded = false;
    return false;
  }
  group_depth(f);
  clear_slots(f);
  RowShader rs{f, y, line};
  activate_row(f, y, false, [&]() {
    group_shade(f, rs);
    clear_slots(f);
  });
  group_shade(f, rs);
  clear_slots(f);
  for (int32_t x = 0; x < f.vp.width;) {
    int32_t r = x + 1;
    const bool covered = f.winner[x] != kNoWinner;
    while (r < f.vp.width && (f.winner[r] != kNoWinner) == covered) ++r;
    if (!covered) rs.background(x, r);
    x = r;
  }
  f.st->pixels_covered += rs.covered;
  f.st->pixels_shaded += rs.shaded;
  return true;
}

}  // namespace
}  // namespace fixel
