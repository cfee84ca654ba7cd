// The exact per-row span of the fill rule (see raster_triangle.hpp).
#include "fixel/raster_triangle.hpp"

namespace fixel {

bool row_span(const TriangleEdges& t, int32_t y, int32_t x_min, int32_t x_max, int32_t* x_begin,
              int32_t* x_end) noexcept {
  int64_t lo = x_min, hi = x_max;  // [lo, hi)
  const int64_t py = pixel_centre_q4(y);
  for (const EdgeFn& e : t.e) {
    // E(x) = 16 a x + r with r = 8a + b py + c; need E >= need (0 on top-left edges, else 1).
    const int64_t r = int64_t{e.a} * 8 + int64_t{e.b} * py + e.c;
    const int64_t need = e.top_left ? 0 : 1;
    if (e.a > 0) {
      const int64_t first = ceil_div(need - r, int64_t{e.a} * 16);
      if (first > lo) lo = first;
    } else if (e.a < 0) {
      const int64_t last = floor_div(r - need, -int64_t{e.a} * 16);  // last covered x
      if (last + 1 < hi) hi = last + 1;
    } else if (r < need) {
      lo = hi;
    }
    if (lo >= hi) break;
  }
  if (lo >= hi) {
    *x_begin = *x_end = x_min;
    return false;
  }
  *x_begin = static_cast<int32_t>(lo);
  *x_end = static_cast<int32_t>(hi);
  return true;
}

void row_range(const ScreenTriangle& t, int32_t* y_begin, int32_t* y_end) noexcept {
  int32_t lo = t.v[0].y_q4, hi = t.v[0].y_q4;
  for (int i = 1; i < 3; ++i) {
    if (t.v[i].y_q4 < lo) lo = t.v[i].y_q4;
    if (t.v[i].y_q4 > hi) hi = t.v[i].y_q4;
  }
  centres_in(lo, hi, y_begin, y_end);  // rows sampled at 16y + 8
}

}  // namespace fixel
