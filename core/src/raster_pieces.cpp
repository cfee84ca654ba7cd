// make_pieces: cull, clip and orient one source triangle (see raster_active.hpp).
#include "fixel/raster_active.hpp"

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
    const int32_t b = p.bary_q30[1][j];
    p.bary_q30[1][j] = p.bary_q30[2][j];
    p.bary_q30[2][j] = b;
  }
}

}  // namespace

void setup_active(ActiveTriangle& a, const ScreenTriangle& s, int32_t y) noexcept {
  const TriangleEdges e = make_edges(s);
  a.top_left = 0;
  const int64_t py = pixel_centre_q4(y);
  for (int k = 0; k < 3; ++k) {
    a.a16[k] = e.e[k].a * 16;
    a.b16[k] = e.e[k].b * 16;
    a.r[k] = int64_t{e.e[k].a} * 8 + int64_t{e.e[k].b} * py + e.e[k].c;
    if (e.e[k].top_left) a.top_left = static_cast<uint8_t>(a.top_left | (1u << k));
  }
  for (int k = 0; k < 3; ++k) a.z[k] = s.v[k].z_q28;
  const int64_t area = signed_area2(s.v[0], s.v[1], s.v[2]);
  int64_t dz = 0;
  for (int k = 0; k < 3; ++k) dz += int64_t{a.a16[k]} * s.v[k].z_q28;
  a.dzdx = saturate<int32_t>(div_round64(dz, area));
  int32_t y0 = 0, y1 = 0;
  row_range(s, &y0, &y1);
  a.y_end = static_cast<int16_t>(y1 > 32767 ? 32767 : y1);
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
      for (int j = 0; j < 3; ++j) p.bary_q30[k][j] = k == j ? (1 << 30) : 0;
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
      for (int j = 0; j < 3; ++j) p.bary_q30[k][j] = poly[idx[k]].bary_q30[j];
    }
    if (flip) swap_vertices_1_2(p);
  }
  *flipped = !flip;
  *count = m;
  return m > 0 ? PieceResult::ok : PieceResult::degenerate;
}

}  // namespace fixel
