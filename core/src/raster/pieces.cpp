// make_pieces: cull, clip and orient one source triangle (see raster_active.hpp).
#include "fixel/raster_active.hpp"

#include "fixel/config.hpp"

namespace fixel {
namespace {

void swap_vertices_1_2(TrianglePiece& p) noexcept {
  const ScreenVertex s = p.s.v[1];
  p.s.v[1] = p.s.v[2];
  p.s.v[2] = s;
  const int32_t w = p.w_q16[1];
  p.w_q16[1] = p.w_q16[2];
  p.w_q16[2] = w;
  for (int j = 0; j < 3; ++j) {
    const Q2_30 b = p.bary[1][j];
    p.bary[1][j] = p.bary[2][j];
    p.bary[2][j] = b;
  }
}

// floor(n / d) for d > 0; on 32-bit targets the 32-bit division when n fits (it nearly always
// does on screen; the qemu tests compare those frames with the host's bit for bit:
// a 64-bit division is a library call on Cortex-M), the exact 64-bit one otherwise.
int64_t floor_div_fast(int64_t n, int64_t d) noexcept {
  if (FIXEL_NATIVE_DIV64 == 0 && n >= INT32_MIN && n <= INT32_MAX && d <= INT32_MAX) {
    const int32_t n32 = static_cast<int32_t>(n), d32 = static_cast<int32_t>(d);
    const int32_t q = n32 / d32;  // truncates toward zero
    return (n32 % d32 != 0 && n32 < 0) ? q - 1 : q;
  }
  return floor_div_by32(n, static_cast<uint32_t>(d));  // 0 < d = 16 |A| < 2^21 (make_walk)
}

// Walk of edge e from row y: see EdgeWalk. r = E at the centre of pixel 0 of row y. (d = 16|A|
// is the small operand of the products: below 2^15 for any triangle under 128 pixels tall.)
EdgeWalk make_walk(const EdgeFn& e, int64_t r, int32_t need) noexcept {
  EdgeWalk w{};
  if (e.a > 0) {  // left: x = ceil((need - r) / d); per row the numerator drops by 16B
    // 16 A and 16 B fit int32 (|A|, |B| < 2^16): int32 products, which -Os otherwise makes
    // __aeabi_lmul calls on Cortex-M0.
    const int64_t d = int32_t{e.a * 16}, n = need - r;
    const int64_t x = -floor_div_fast(-n, d);
    w.x = static_cast<int32_t>(x);
    w.f = static_cast<int32_t>(d - 1 - (smul32_wide_small(static_cast<int32_t>(x), static_cast<int32_t>(d)) - n));
    const int64_t t = int32_t{-e.b * 16}, q = floor_div_fast(t, d);
    w.qs = static_cast<int32_t>(q);
    w.rs = static_cast<int32_t>(t - smul32_wide_small(w.qs, static_cast<int32_t>(d)));
    w.d = static_cast<int32_t>(d);
  } else {  // right: x = floor((r - need) / d) + 1; per row the numerator grows by 16B
    const int64_t d = int32_t{-e.a * 16}, m = r - need;
    const int64_t x = floor_div_fast(m, d);
    w.x = static_cast<int32_t>(x + 1);
    w.f = static_cast<int32_t>(m - smul32_wide_small(static_cast<int32_t>(x), static_cast<int32_t>(d)));
    const int64_t t = int32_t{e.b * 16}, q = floor_div_fast(t, d);
    w.qs = static_cast<int32_t>(q);
    w.rs = static_cast<int32_t>(t - smul32_wide_small(w.qs, static_cast<int32_t>(d)));
    w.d = static_cast<int32_t>(d);
  }
  return w;
}

}  // namespace

// Ranges: |A|, |B| < 2^16 and |r| < 2^34 (coordinates < 2^15 in Q.4), so d < 2^21, |qs|
// <= 2^16 and x stays within +-2^30 over the <= 2^11 rows of a target: all int32.
void setup_active(ActiveTriangle& a, const ScreenTriangle& s, int32_t y, int vertex_of_walk[3]) noexcept {
  setup_active(a, s, make_edges(s), y, vertex_of_walk);
}

void setup_active(ActiveTriangle& a, const ScreenTriangle& s, const TriangleEdges& e, int32_t y,
                  int vertex_of_walk[3]) noexcept {
  const int32_t py = static_cast<int32_t>(pixel_centre_q4(y));  // |y| < 2^11
  int lefts[2] = {0, 0}, rights[2] = {0, 0}, nl = 0, nr = 0, horizontal = -1;
  for (int k = 0; k < 3; ++k) {
    if (e.e[k].a > 0) {
      lefts[nl++ & 1] = k;
    } else if (e.e[k].a < 0) {
      rights[nr++ & 1] = k;
    } else {
      horizontal = k;
    }
  }
  int order[3] = {lefts[0], nl == 2 ? lefts[1] : rights[0], nl == 2 ? rights[0] : (nr == 2 ? rights[1] : 0)};
  const int walks = horizontal >= 0 ? 2 : 3;
  if (horizontal >= 0) order[2] = horizontal;
  for (int i = 0; i < 3; ++i) {
    const EdgeFn& f = e.e[order[i]];
    const int64_t r = int64_t{f.a} * 8 + smul32_wide_small(py, f.b) + f.c;
    if (i < walks) {
      a.walk[i] = make_walk(f, r, f.top_left ? 0 : 1);
    } else {
      a.walk[2] = EdgeWalk{};
      a.walk[2].x = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(r)));
      a.walk[2].f = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(r) >> 32));
      a.walk[2].qs = f.b * 16;
    }
  }
  a.layout = static_cast<uint8_t>(nl | (walks << 2));
  for (int i = 0; i < 3; ++i) {
    if (!e.e[order[i]].top_left) a.layout = static_cast<uint8_t>(a.layout | (1u << (4 + i)));
    if (vertex_of_walk != nullptr) vertex_of_walk[i] = order[i];
  }
  // Weight i belongs to walk i, i.e. to vertex order[i] (edge k is opposite vertex k).
  for (int i = 0; i < 3; ++i) a.z[i] = s.v[order[i]].z;
  // row_range's end, from the lowest vertex alone (the call was 22 instructions a triangle).
  int32_t ymax = s.v[0].y_q4;
  for (int k = 1; k < 3; ++k) ymax = s.v[k].y_q4 > ymax ? s.v[k].y_q4 : ymax;
  int32_t y0 = 0, y1 = 0;
  centres_in(ymax, ymax, &y0, &y1);
  a.y_end = static_cast<int16_t>(y1 > 32767 ? 32767 : y1);
}

void edge_values(const ActiveTriangle& a, int32_t x, int64_t e[3]) noexcept {
  const int nl = n_left(a);
  const EdgeWalk& w0 = a.walk[0];
  const EdgeWalk& w1 = a.walk[1];
  const EdgeWalk& w2 = a.walk[2];
  e[0] = edge_need(a, 0) + smul32_wide(w0.d, x - w0.x) + (w0.d - 1 - w0.f);  // walk 0 is a left edge
  e[1] = nl == 2 ? edge_need(a, 1) + smul32_wide(w1.d, x - w1.x) + (w1.d - 1 - w1.f)
                 : edge_need(a, 1) + smul32_wide(w1.d, w1.x - 1 - x) + w1.f;
  e[2] = n_walk(a) == 2 ? horizontal_value(a) : edge_need(a, 2) + smul32_wide(w2.d, w2.x - 1 - x) + w2.f;
}

void edge_steps(const ActiveTriangle& a, int32_t de[3]) noexcept {
  de[0] = a.walk[0].d;
  de[1] = n_left(a) == 2 ? a.walk[1].d : -a.walk[1].d;
  de[2] = n_walk(a) == 2 ? 0 : -a.walk[2].d;
}

PieceResult make_pieces(const Viewport& vp, const Vec3<Q16_16> eye[3], const ScreenVertex sv[3],
                        const bool sv_ok[3], bool cull, TrianglePiece* out, int* count,
                        bool* flipped, bool* clipped) noexcept {
  *count = 0;
  *flipped = false;
  *clipped = false;
  if (sv_ok[0] && sv_ok[1] && sv_ok[2]) {
    const int64_t area = signed_area2(sv[0], sv[1], sv[2]);
    if (area == 0) return PieceResult::degenerate;
    // Front faces (counter-clockwise in y-up NDC) have area2 < 0 on the y-down screen.
    if (area > 0 && cull) return PieceResult::culled_back;
    TrianglePiece& p = out[0];
    for (int k = 0; k < 3; ++k) {
      p.s.v[k] = sv[k];
      p.w_q16[k] = -eye[k].z.raw;
      for (int j = 0; j < 3; ++j) p.bary[k][j] = Q2_30::from_raw(k == j ? (1 << 30) : 0);
    }
    if (area < 0) {
      swap_vertices_1_2(p);  // orient for the rasterizer (area2 > 0)
    } else {
      *flipped = true;  // a back face, drawn because culling is off
    }
    *count = 1;
    return PieceResult::ok;
  }
  *clipped = true;
  // Without FIXEL_CONFIG_CLIPPING render refuses a scene with a vertex to clip.
  if constexpr (!config::kClipping) return PieceResult::outside;
  ClipVertex poly[kMaxClipVertices];
  const int n = clip_triangle(vp, eye, poly);
  if (n < 3) return PieceResult::outside;
  ScreenVertex ps[kMaxClipVertices];
  for (int i = 0; i < n; ++i) ps[i] = project_clipped(vp, poly[i].eye);
  // Facing of the whole clipped polygon (the sum of its fan areas).
  int64_t total = 0;
  for (int i = 1; i + 1 < n; ++i) total += signed_area2(ps[0], ps[i], ps[i + 1]);
  if (total == 0) return PieceResult::degenerate;
  if (total > 0 && cull) return PieceResult::culled_back;
  const bool flip = total < 0;  // front face: swap to area2 > 0
  int m = 0;
  for (int i = 1; i + 1 < n; ++i) {
    const int64_t a = signed_area2(ps[0], ps[i], ps[i + 1]);
    if (a == 0 || (a < 0) != flip) continue;  // a rounding sliver: covers no sample
    TrianglePiece& p = out[m++];
    const int idx[3] = {0, i, i + 1};
    for (int k = 0; k < 3; ++k) {
      p.s.v[k] = ps[idx[k]];
      p.w_q16[k] = -poly[idx[k]].eye.z.raw;
      for (int j = 0; j < 3; ++j) p.bary[k][j] = poly[idx[k]].bary[j];
    }
    if (flip) swap_vertices_1_2(p);
  }
  *flipped = !flip;
  *count = m;
  return m > 0 ? PieceResult::ok : PieceResult::degenerate;
}

}  // namespace fixel
