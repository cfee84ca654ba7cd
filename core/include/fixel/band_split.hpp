// Band sets: which bands of a frame one renderer draws, so that two renderers (one per core,
// each with its own arena) share a frame. Owns: BandSet and BandCursor.
//
// A frame is cut into bands of RenderTarget::band_lines rows (the last may be shorter),
// numbered 0, 1, 2, ... from the top. BandSet{index, count} selects the bands k with
// k % count == index: interleaved, so each renderer gets the same mix of busy and empty rows
// (a top/bottom split of a sphere would leave one core the pole and the other the equator).
// The default {0, 1} is every band. A renderer with a band set still runs the whole frame's
// geometry (vertex pass, triangle lists, edge walks on every row); only the visibility and
// shading of the rows it does not own are skipped, and its sink receives only its bands (in
// increasing y; FrameInfo::bands says which). band_merge.hpp puts two renderers' bands back
// together in order.
#pragma once

#include <stdint.h>

namespace fixel {

struct BandSet {
  uint16_t index = 0;  // the first band this renderer draws, < count
  uint16_t count = 1;  // one band in `count` is this renderer's
};

constexpr bool band_set_valid(BandSet s) noexcept { return s.count >= 1 && s.index < s.count; }
constexpr bool band_sets_equal(BandSet a, BandSet b) noexcept { return a.index == b.index && a.count == b.count; }

// Walks the bands of a frame in order: mine() is whether the current band is in the set,
// next() moves to the following band. Counts instead of dividing (no divide on Cortex-M0).
class BandCursor {
 public:
  explicit constexpr BandCursor(BandSet s) noexcept : set_(s), phase_(0) {}
  constexpr bool mine() const noexcept { return phase_ == set_.index; }
  void next() noexcept { phase_ = static_cast<uint16_t>(phase_ + 1u == set_.count ? 0u : phase_ + 1u); }

 private:
  BandSet set_;
  uint16_t phase_;  // the current band's number modulo set_.count
};

}  // namespace fixel
