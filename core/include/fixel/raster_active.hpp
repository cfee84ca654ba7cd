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
  Q2_30 bary[3][3];           // piece vertex k = sum_j bary[k][j] * source vertex j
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

// Exact incremental bound of one edge on successive rows (a Bresenham walk of the fill
// rule, no division per row). For a left edge (A > 0) `x` is the first covered x of the
// row, for a right edge (A < 0) one past the last. d = 16|A| (< 2^21), 0 <= f < d, and
// per row: f += rs; if (f >= d) { f -= d; ++x; } x += qs, where qs d + rs is the row step
// of the bound's numerator (raster_pieces.cpp derives it). The edge function at pixel x of
// the current row is recovered exactly from the walk (edge_value below).
struct EdgeWalk {
  int32_t x;
  int32_t f;
  int32_t qs;
  int32_t rs;
  int32_t d;
};

// One attribute as an affine function of the pixel: its value at the centre of the entry's
// origin pixel (ox, oy) and its steps per pixel in x and y. Evaluated modulo 2^32
// (plane_at), which is exact wherever the value itself is in range, as at covered pixels.
struct Plane {
  int32_t v;
  int32_t dx;
  int32_t dy;
};

// An active-list entry: 136 bytes, 4-byte aligned on every target (no 64-bit members).
// Walk i belongs to edge vertex_of_walk[i] of the screen triangle (setup_active), which is
// opposite that vertex (raster_triangle.hpp); the vertex depths are stored in walk order,
// so weight i = E of walk i pairs with z[i].
// Walks 0 .. n_left-1 bound the span on the left, n_left .. n_walk-1 on the right. A
// triangle with a horizontal edge has n_walk = 2 and keeps that edge's constant-along-the-
// row value in walk[2] instead (E as int64 in x | f << 32 and its row step 16B in qs).
// The shading inputs are planes (set_planes): with zeta_k = z_k / max z to 15 bits (1 when
// affine) and lambda_k = E_k / area2, an attribute a_k becomes sum(lambda_k zeta_k a_k), an
// affine function of the screen position, scaled so that it is < 2^29 at covered pixels:
//  - Gouraud: the channels' numerators sum(lambda zeta c_k) (c_k in UQ1.15) and their
//    common denominator sum(lambda zeta) (1.0 = 2^15 per vertex); colour = N / D;
//  - Phong: the normal's components sum(lambda zeta n_k) (n_k in Q1.15), whose direction
//    is the perspective-correct interpolated normal's (the scale goes with the renormalising),
//    and |du|^2 of their x steps du, the span loop's constant second difference of |u|^2.
struct ActiveTriangle {
  EdgeWalk walk[3];
  UQ4_28 z[3];          // near / w per vertex
  uint32_t order;       // submission order: global triangle index * 8 + piece
  int16_t y_end;        // first row past the triangle
  int16_t ox, oy;       // the planes' origin pixel
  uint8_t object;       // index into Scene::objects (RendererLimits::max_objects <= 255)
  uint8_t shading;      // Shading
  uint8_t layout;       // bits 0-1 n_left, 2-3 n_walk; bit 4 + i: walk i's edge needs E >= 1
                        // (it is not a top-left edge)
  uint8_t d_shift;      // Gouraud: D >> d_shift is in [2^14, 2^16] at covered pixels, or
                        // kNoDShift (set_planes; the span loop then normalises per pixel)
  union {
    PixelRgb8 flat;       // flat colour
    Plane gouraud[4];     // Gouraud: red, green, blue numerators, denominator
    struct {
      Plane normal[3];    // Phong: the normal's x, y, z
      uint32_t dudu_lo, dudu_hi;  // du.du modulo 2^64 (set_planes), as two words: 4-byte aligned
    } phong;
  } v;
};

static_assert(sizeof(ActiveTriangle) == 136, "the RAM formula in renderer.hpp counts 136 B per entry");

constexpr uint8_t kNoDShift = 0xFF;

// Sets a.ox, a.oy and planes out[0 .. count) from per-vertex attributes attr[k][i] (screen
// vertex k of s, Q.15: |attr| <= 2^15) weighted by the vertex depths (or not, `affine`).
// With count == 4 (Gouraud: out[3] is the denominator, attr[k][3] = 2^15) also a.d_shift;
// with count == 3 (Phong: out is a.v.phong.normal) also a.v.phong's du.du.
void set_planes(ActiveTriangle& a, const ScreenTriangle& s, const int32_t attr[3][4], int count,
                bool affine, Plane* out) noexcept;
// The same with the triangle's edges already made (make_edges(s)).
void set_planes(ActiveTriangle& a, const ScreenTriangle& s, const TriangleEdges& e,
                const int32_t attr[3][4], int count, bool affine, Plane* out) noexcept;

// A plane's value at the centre of pixel (x, y), modulo 2^32. (The always_inline helpers
// here run once per entry and row or span; at -Os, the Cortex-M0 build, GCC would call them.)
__attribute__((always_inline)) inline uint32_t plane_at(const Plane& p, const ActiveTriangle& a, int32_t x, int32_t y) noexcept {
  return static_cast<uint32_t>(p.v) + static_cast<uint32_t>(p.dx) * (static_cast<uint32_t>(x) - static_cast<uint32_t>(a.ox)) +
         static_cast<uint32_t>(p.dy) * (static_cast<uint32_t>(y) - static_cast<uint32_t>(a.oy));
}

inline int n_left(const ActiveTriangle& a) noexcept { return a.layout & 3; }
inline int n_walk(const ActiveTriangle& a) noexcept { return (a.layout >> 2) & 3; }
// 1 when walk i's edge is not top-left (covered needs E >= 1), else 0.
inline int32_t edge_need(const ActiveTriangle& a, int i) noexcept { return (a.layout >> (4 + i)) & 1; }

// Fills the geometric part of an entry (edge walks on row y, vertex depths, y_end; not
// order, object or shading) from an oriented screen triangle. vertex_of_walk (if given)
// receives the screen vertex whose data goes to index i of z and v.
void setup_active(ActiveTriangle& a, const ScreenTriangle& s, int32_t y,
                  int vertex_of_walk[3] = nullptr) noexcept;
// The same with the triangle's edges already made (make_edges(s)).
void setup_active(ActiveTriangle& a, const ScreenTriangle& s, const TriangleEdges& e, int32_t y,
                  int vertex_of_walk[3] = nullptr) noexcept;

// Moves an entry's edge walks to the next row.
__attribute__((always_inline)) inline void step_walk(EdgeWalk& w) noexcept {
  w.f += w.rs;
  if (w.f >= w.d) {
    w.f -= w.d;
    ++w.x;
  }
  w.x += w.qs;
}
inline int64_t horizontal_value(const ActiveTriangle& a) noexcept {
  return static_cast<int64_t>((static_cast<uint64_t>(static_cast<uint32_t>(a.walk[2].f)) << 32) |
                              static_cast<uint32_t>(a.walk[2].x));
}
inline void advance_active(ActiveTriangle& a) noexcept {
  step_walk(a.walk[0]);
  step_walk(a.walk[1]);
  if (n_walk(a) == 3) {
    step_walk(a.walk[2]);
  } else {
    const uint64_t v = static_cast<uint64_t>(horizontal_value(a)) +
                       static_cast<uint64_t>(static_cast<int64_t>(a.walk[2].qs));
    a.walk[2].x = static_cast<int32_t>(static_cast<uint32_t>(v));
    a.walk[2].f = static_cast<int32_t>(static_cast<uint32_t>(v >> 32));
  }
}

// Unclipped span bounds of the current row: first covered x and one past the last (empty
// when lo >= hi, also when a horizontal edge excludes the row).
__attribute__((always_inline)) inline void row_bounds(const ActiveTriangle& a, int32_t* lo, int32_t* hi) noexcept {
  const int nl = n_left(a);
  int32_t l = a.walk[0].x;
  int32_t h = a.walk[nl].x;
  if (n_walk(a) == 3) {
    if (nl == 2) {
      if (a.walk[1].x > l) l = a.walk[1].x;
    } else if (a.walk[2].x < h) {
      h = a.walk[2].x;
    }
  } else if (horizontal_value(a) < edge_need(a, 2)) {
    h = l;
  }
  *lo = l;
  *hi = h;
}

// E of walk i at the centre of pixel x of the current row, exactly (Q.8, raster_triangle.hpp).
void edge_values(const ActiveTriangle& a, int32_t x, int64_t e[3]) noexcept;
// dE / dx per pixel (16 A) of walk i.
void edge_steps(const ActiveTriangle& a, int32_t de[3]) noexcept;

}  // namespace fixel
