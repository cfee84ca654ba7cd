// One source triangle to its screen pieces (transform, project, clip, orient) and the
// culling tests on them: the same decisions in the renderer and in geometry_pass.
// Included by the renderer's one translation unit (render/frame_loop.cpp) and by
// geometry_pass.cpp: internal linkage, so that the renderer's calls stay inlinable.
#pragma once

#include "fixel/geometry.hpp"
#include "fixel/raster_active.hpp"
#include "fixel/raster_triangle.hpp"
#include "fixel/scene.hpp"

namespace fixel {
namespace {

bool indices_ok(const Mesh& m, const MeshTriangle& t) noexcept {
  return t.v[0] < m.vertex_count && t.v[1] < m.vertex_count && t.v[2] < m.vertex_count;
}

// Does a triangle's bounding box (Q.4) contain a pixel centre on screen, in some column and
// row? *y0 is its first row (not clamped).
// V: ScreenVertex or CachedVertex (the scan reads the cache in place, building nothing).
template <class V>
bool box_on_screen(const Viewport& vp, const V& v0, const V& v1, const V& v2, int32_t* y0) noexcept {
  const V* v[3] = {&v0, &v1, &v2};
  int32_t xlo = v0.x_q4, xhi = xlo, ylo = v0.y_q4, yhi = ylo;
  for (int k = 1; k < 3; ++k) {
    xlo = v[k]->x_q4 < xlo ? v[k]->x_q4 : xlo;
    xhi = v[k]->x_q4 > xhi ? v[k]->x_q4 : xhi;
    ylo = v[k]->y_q4 < ylo ? v[k]->y_q4 : ylo;
    yhi = v[k]->y_q4 > yhi ? v[k]->y_q4 : yhi;
  }
  int32_t c0 = 0, c1 = 0, y1 = 0;
  centres_in(xlo, xhi, &c0, &c1);
  centres_in(ylo, yhi, y0, &y1);
  return c0 < c1 && c1 > 0 && c0 < vp.width && *y0 < y1 && y1 > 0 && *y0 < vp.height;
}

// An eye coordinate at the int32 limit: beyond the safe range (|eye| < 2^15, geometry.hpp).
bool saturated(const Vec3<Q16_16>& e) noexcept {
  // raw + 2^31 + 1 (mod 2^32) is 0 for INT32_MAX, 1 for INT32_MIN and above 1 otherwise.
  // Combined with | on integers (no branch per coordinate; clang rejects | on bools).
  auto at_limit = [](int32_t raw) -> uint32_t { return static_cast<uint32_t>(raw) + 0x80000001u <= 1u ? 1u : 0u; };
  return (at_limit(e.x.raw) | at_limit(e.y.raw) | at_limit(e.z.raw)) != 0u;
}

// Transforms and projects the three vertices of a source triangle, then makes its pieces.
PieceResult source_pieces(const Viewport& vp, const ObjectXform& xf, const Mesh& mesh,
                          const MeshTriangle& t, bool cull, Vec3<Q16_16> eye[3],
                          TrianglePiece* pieces, int* count, bool* flipped, bool* clipped) noexcept {
  ScreenVertex sv[3];
  bool ok[3];
  for (int k = 0; k < 3; ++k) {
    eye[k] = eye_position(xf, mesh.positions[t.v[k]]);
    // A saturated eye coordinate is beyond the safe range (|eye| < 2^15, geometry.hpp):
    // the clamped vertex would draw a different triangle, so the triangle is refused.
    if (saturated(eye[k])) {
      *count = 0;
      return PieceResult::outside;
    }
    ok[k] = project(vp, eye[k], &sv[k]);
  }
  return make_pieces(vp, eye, sv, ok, cull, pieces, count, flipped, clipped);
}

// Bounds of the pieces: do they reach a pixel centre on screen? First row (clamped to 0).
bool pieces_on_screen(const Viewport& vp, const TrianglePiece* p, int n, int32_t* first_row) noexcept {
  bool any = false;
  int32_t best = INT32_MAX;
  for (int i = 0; i < n; ++i) {
    int32_t y0 = 0;
    if (!box_on_screen(vp, p[i].s.v[0], p[i].s.v[1], p[i].s.v[2], &y0)) continue;
    any = true;
    if (y0 < best) best = y0;
  }
  *first_row = best < 0 ? 0 : best;
  return any;
}

}  // namespace
}  // namespace fixel
