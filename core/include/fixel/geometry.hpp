// The vertex stage of the pipeline: model -> eye transform, projection to snapped screen
// positions, and homogeneous clipping. Owns: ObjectXform (per-object, per-frame matrices),
// Viewport (screen size, guard band), project(), and the Sutherland-Hodgman clipper.
//
// Safe ranges (everything outside is clipped or refused, never wraps):
//  - model positions Q4.12 (mesh.hpp); model-view entries |m| < 2^15 (Q16.16);
//  - eye coordinates |x|, |y|, |z| < 2^15 (Q16.16);
//  - target width and height in [1, kMaxTargetSide]; screen positions are kept within
//    [-guard, side + guard] pixels, guard = min(1024, 2040 - max(width, height)), so every
//    snapped coordinate fits int16 in Q.4 and every edge function fits int64 easily;
//  - a vertex with w < near, w > far or outside the guard band sends its triangle to the
//    clipper, which clips against near, far and the four guard-band planes in eye space.
#pragma once

#include "fixel/camera.hpp"
#include "fixel/mesh.hpp"
#include "fixel/raster_triangle.hpp"

namespace fixel {

constexpr int32_t kMaxTargetSide = 1920;

struct Viewport {
  int32_t width = 0, height = 0;
  int32_t guard_px = 0;  // guard band beyond each screen edge
  Q16_16 focal_px{}, near_plane{}, far_plane{};
};
// False (and an unusable viewport) when the size or the camera is outside the safe ranges.
bool make_viewport(const Camera& cam, int32_t width, int32_t height, Viewport* out) noexcept;

// Per-object transforms for one frame.
struct ObjectXform {
  Mat4<Q16_16> modelview;  // model -> eye
  // Normal matrix. General case: the cofactor matrix of modelview's linear part (det *
  // inverse-transpose), rescaled so that its largest entry is about 2^29, raw integers; its
  // scale is irrelevant because normals are renormalised after it. rigid (the linear part is
  // a rotation times a uniform scale, rows orthogonal and equal in length to 2^-12): the
  // linear part divided by that scale, Q2.30, a rotation, so unit normals stay unit (to the
  // mesh's Q1.15 rounding, < 2^-14) and eye_normal needs no square root.
  int32_t normal_m[3][3];
  bool rigid;
};
ObjectXform make_object_xform(const Mat4<Q16_16>& view, const Mat4<Q16_16>& model) noexcept;

// Model position -> eye position (Q16.16, rounded half up, saturated).
Vec3<Q16_16> eye_position(const ObjectXform& x, MeshPosition p) noexcept;
// The z row of eye_position alone (bit-identical to eye_position(x, p).z).
Q16_16 eye_depth(const ObjectXform& x, MeshPosition p) noexcept;
// Model normal -> unit eye normal (Q2.30); the zero vector stays zero.
Vec3<Q2_30> eye_normal(const ObjectXform& x, MeshNormal n) noexcept;

// Eye depth w = -z_eye as near / w in Q0.28, for near <= w; clamped to [1, 2^28].
UQ4_28 depth_q28(const Viewport& vp, Q16_16 w) noexcept;

// Projects an eye position. Returns false when the point is not strictly usable (w outside
// [near, far] or the screen position outside the guard band); `out` is then unspecified.
// with_depth = false leaves out->z at 0 (the renderer's xy cache: one division less).
bool project(const Viewport& vp, Vec3<Q16_16> eye, ScreenVertex* out, bool with_depth = true) noexcept;

// A polygon vertex during clipping: eye position plus its weights over the source
// triangle's three vertices (Q2.30, summing to ~1), from which attributes are interpolated.
struct ClipVertex {
  Vec3<Q16_16> eye;
  Q2_30 bary[3];
};
constexpr int kMaxClipVertices = 9;  // a triangle clipped by 6 planes has at most 9 corners

// Clips the triangle (a, b, c) against near, far and the guard band; writes the convex
// polygon (0 or 3..9 vertices) to out and returns its vertex count. Deterministic per edge:
// an edge shared by two triangles is cut at bit-identical points (watertight after clip).
int clip_triangle(const Viewport& vp, const Vec3<Q16_16> tri[3], ClipVertex out[kMaxClipVertices]) noexcept;

// Projects a clipped polygon vertex (always succeeds: clamped into the guard band and
// depth range, which clipping already guarantees up to rounding).
ScreenVertex project_clipped(const Viewport& vp, Vec3<Q16_16> eye) noexcept;

}  // namespace fixel
