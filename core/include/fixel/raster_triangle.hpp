// Screen-space triangles and the fill rule: the part of the rasterizer that decides which
// pixels a triangle covers. Owns: ScreenVertex/ScreenTriangle, edge functions, the top-left
// rule and the exact per-row span. The double reference (host_sim) uses the same snapped
// vertices (from geometry_pass in renderer.hpp) and this same rule, so coverage is identical.
//
// Rule, exactly:
//  - positions are integers in 1/16 pixel (Q.4); pixel (x, y) is sampled at its centre
//    p = (16x + 8, 16y + 8);
//  - a triangle is oriented so that area2 = (x1-x0)(y2-y0) - (x2-x0)(y1-y0) > 0 before it
//    is rasterised (a front face, counter-clockwise in y-up NDC, has area2 < 0 on the y-down
//    screen and gets two vertices swapped);
//  - edge i -> j has E(p) = (p.y - yi)(xj - xi) - (p.x - xi)(yj - yi) = A p.x + B p.y + C
//    with A = yi - yj, B = xj - xi; E > 0 inside;
//  - a pixel is covered when every edge has E > 0, or E == 0 on a top-left edge:
//    left edge A > 0, top edge A == 0 && B > 0 (y down).
// Shared edges therefore give each pixel to exactly one of the two triangles (watertight),
// and everything is exact integer arithmetic (int64 for E, |coordinates| < 2^15).
#pragma once

#include <stdint.h>

#include "fixel/fixed.hpp"  // smul32_wide: the 32x32->64 products without __aeabi_lmul on M0

namespace fixel {

struct ScreenVertex {
  int32_t x_q4 = 0;   // screen x in 1/16 pixel, |x_q4| < 2^15
  int32_t y_q4 = 0;   // screen y in 1/16 pixel (y down), |y_q4| < 2^15
  UQ4_28 z = {0};     // depth near / w: 1.0 (2^28) at the near plane, smaller is farther
};

struct ScreenTriangle {
  ScreenVertex v[3];
};

// Twice the signed area in Q.8 (1/256 pixel^2); < 0 for a front face (see above).
constexpr int64_t signed_area2(const ScreenVertex& a, const ScreenVertex& b,
                               const ScreenVertex& c) noexcept {
  return smul32_wide_small(b.x_q4 - a.x_q4, c.y_q4 - a.y_q4) -
         smul32_wide_small(c.x_q4 - a.x_q4, b.y_q4 - a.y_q4);
}

// One edge function E(p) = A p.x + B p.y + C (p in Q.4).
struct EdgeFn {
  int32_t a = 0;
  int32_t b = 0;
  int64_t c = 0;
  bool top_left = false;
  constexpr int64_t at(int64_t px, int64_t py) const noexcept { return a * px + b * py + c; }
};

// Edge from vertex i to vertex j.
constexpr EdgeFn make_edge(const ScreenVertex& vi, const ScreenVertex& vj) noexcept {
  const int32_t a = vi.y_q4 - vj.y_q4, b = vj.x_q4 - vi.x_q4;
  // Built whole (no default-initialised copy first: a memset call per edge on M0 -Os).
  return EdgeFn{a, b, -(smul32_wide_small(a, vi.x_q4) + smul32_wide_small(b, vi.y_q4)), a > 0 || (a == 0 && b > 0)};
}

// The three edges of an oriented triangle, edge k opposite vertex k:
// edges[0] = v1 -> v2, edges[1] = v2 -> v0, edges[2] = v0 -> v1. At a point inside,
// E_k / area2 is the (screen-space) barycentric weight of vertex k.
struct TriangleEdges {
  EdgeFn e[3];
};
constexpr TriangleEdges make_edges(const ScreenTriangle& t) noexcept {
  return {{make_edge(t.v[1], t.v[2]), make_edge(t.v[2], t.v[0]), make_edge(t.v[0], t.v[1])}};
}

// Sample position of pixel index i (x or y) in Q.4.
constexpr int64_t pixel_centre_q4(int32_t i) noexcept { return int64_t{i} * 16 + 8; }

// floor(n / d) and ceil(n / d) for d > 0.
constexpr int64_t floor_div(int64_t n, int64_t d) noexcept {
  return n >= 0 ? n / d : -((-n + d - 1) / d);
}
constexpr int64_t ceil_div(int64_t n, int64_t d) noexcept { return -floor_div(-n, d); }

// Covered pixels of row y: [*x_begin, *x_end), limited to [x_min, x_max). Returns false
// (and an empty range) when none. Exact; three int64 divisions at most.
bool row_span(const TriangleEdges& t, int32_t y, int32_t x_min, int32_t x_max, int32_t* x_begin,
              int32_t* x_end) noexcept;

// The pixel indices whose centres 16i + 8 lie in [lo, hi] (Q.4): [*first, *end). Shifts for
// the divisions by 16 (|lo|, |hi| < 2^15; GCC and Clang shift signed values arithmetically).
constexpr void centres_in(int32_t lo, int32_t hi, int32_t* first, int32_t* end) noexcept {
  *first = (lo + 7) >> 4;      // ceil((lo - 8) / 16)
  *end = ((hi - 8) >> 4) + 1;  // floor((hi - 8) / 16) + 1
}

// The rows a triangle can cover: [*y_begin, *y_end) (conservative bound from the
// vertices: ceil(ymin - 0.5) .. ceil(ymax - 0.5)); row_span decides each row exactly.
void row_range(const ScreenTriangle& t, int32_t* y_begin, int32_t* y_end) noexcept;

}  // namespace fixel
