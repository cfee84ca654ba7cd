// A band set's jump (band_split.hpp): the active list rebuilt at the first row of this
// renderer's after the rows of other renderers it jumped over (resume_row).
// Part of the renderer's one translation unit (render/frame_loop.cpp includes it):
// internal linkage, so that the compiler inlines across the jobs as in one file.
#pragma once

#include "binning.hpp"
#include "crowded_rows.hpp"
#include "triangle_setup.hpp"

namespace fixel {
namespace {

// The first row of this renderer's after a jump over other renderers' rows (band_split.hpp):
// the entries crossing row y are the pending triangles that begin above it, activated at y
// without counting (their first rows count where they are rendered). False when the pending
// list does not reach back to row 0 or they do not fit: render_crowded_row rebuilds the row
// from the triangle list instead.
bool resume_row(Frame& f, int32_t y) noexcept {
  if (f.band_begin != 0 || y == 0 || y > f.band_end) return false;
  clear_slots(f);
  RenderStats* const real = f.st;
  f.st = &f.uncounted;
  f.rescan = true;  // pieces off the row take no slot
  f.no_room = false;
  for (uint32_t i = 0; i < f.row_end[y - 1] && !f.no_room; ++i) {
    const uint32_t g = f.pending[i];
    uint16_t o = 0;
    while (o + 1 < f.scene->object_count && f.obj[o + 1].tbase <= g) ++o;
    const ObjectFrame& of = f.obj[o];
    const ObjectScan os{&f.scene->objects[o], &of, f.cache != nullptr ? f.cache + of.vbase : nullptr,
                        f.cache_y != nullptr ? f.cache_y + of.vbase : nullptr};
    if (may_have_row(os, os.so->mesh->triangles[g - of.tbase], y)) activate(f, g, y);  // most ended above
  }
  f.rescan = false;
  f.st = real;
  return !f.no_room;
}

}  // namespace
}  // namespace fixel
