// Internals of the scanline renderer, public so that tests can check sizes and the RAM
// formula. Owns: ActiveTriangle (one entry of the active list), TrianglePiece (a screen
// triangle with its source mapping, as clipping produces it) and make_pieces, the shared
// cull / clip / orient step used by both the renderer and geometry_pass.
#pragma once

#include <stdint.h>

#include "fixel/geometry.hpp"
#include "fixel/scene.hpp"

namespace fixel {

// One screen piece of a source triangle.
struct TrianglePiece {
  ScreenTriangle s;           // oriented: signed_area2 > 0
  int32_t w_q16[3];           // eye depth per vertex
  int32_t bary_q30[3][3];     // piece vertex k = sum_j bary[k][j] * source vertex j
};

enum class PieceResult : uint8_t { ok, culled_back, degenerate, outside };

// Cull, clip and orient triangle (source vertex eye positions `eye`, projections `sv` with
// `sv_ok` flags) into up to kMaxClipVertices - 2 pieces. *count = 0 unless ok. Front faces
// (counter-clockwise in y-up NDC, so signed_area2 < 0 on the y-down screen) get vertices 1
// and 2 swapped so that every piece has signed_area2 > 0; *flipped (back_face) is set for
// a back face drawn because culling is off; *clipped when the clipper ran.
PieceResult make_pieces(const Viewport& vp, const Vec3<Q16_16> eye[3], const ScreenVertex sv[3],
                        const bool sv_ok[3], bool cull, TrianglePiece* out, int* count,
                        bool* flipped, bool* clipped) noexcept;
constexpr int kMaxPieces = kMaxClipVertices - 2;

// An active-list entry: 96 bytes. Edge k is opposite vertex k (raster_triangle.hpp).
struct ActiveTriangle {
  int64_t r[3];         // E_k at the centre of pixel 0 of the current row (Q.8)
  int32_t a16[3];       // E_k step per pixel (16 A_k)
  int32_t b16[3];       // E_k step per row (16 B_k)
  uint32_t z[3];        // near / w per vertex, Q0.28
  int32_t dzdx;         // depth step per pixel, Q0.28 (rounded)
  uint32_t order;       // submission order: global triangle index * 8 + piece
  int16_t y_end;        // first row past the triangle
  uint16_t object;
  uint8_t top_left;     // bit k: edge k is a top-left edge
  uint8_t shading;      // Shading
  union {
    PixelRgb8 flat;       // flat colour
    uint16_t color[3][3]; // Gouraud: per-vertex colour, UQ1.15 per channel
    int16_t normal[3][3]; // Phong: per-vertex eye normal, Q1.15 (unnormalised is fine)
  } v;
};

// Fills the geometric part of an entry (edges on row y, vertex depths, depth step, y_end;
// not order, object or shading) from an oriented screen triangle.
void setup_active(ActiveTriangle& a, const ScreenTriangle& s, int32_t y) noexcept;
// Moves an entry's edge functions to the next row.
inline void advance_active(ActiveTriangle& a) noexcept {
  for (int k = 0; k < 3; ++k) a.r[k] += a.b16[k];
}

}  // namespace fixel
