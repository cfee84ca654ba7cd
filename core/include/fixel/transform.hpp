// fixel/transform.hpp: model and view matrices and the perspective camera, without float.
//
// Owns: rotations (about X, Y, Z, an arbitrary unit axis, Euler angles), translation, scaling,
// compose (the affine product), look_at and perspective. Angles are Turn (turn.hpp, Q0.32 of a
// full turn). Matrices are the core's Mat4<Q16_16> (mat.hpp: row-major, column vectors,
// v' = M v; rows 0..2 affine, row 3 = 0 0 0 1), what SceneObject::model and Camera::view take.
// Rotations are right-handed: rotation_z(1/4 turn) takes +X to +Y, rotation_x takes +Y to +Z,
// rotation_y takes +Z to +X.
//
// Bounds, per matrix entry, against the same formula in double on the same fixed-point inputs
// (tests/unit/transform.cpp asserts each one over every table angle and 10^4 random inputs):
//   rotation_x/y/z          <= 2^-16 (sin/cos 4.71e-6 + the Q16.16 rounding 2^-17)
//   rotation_axis           <= 2^-15 (both sin and cos enter each entry)
//   rotation_xyz            <= 2^-15 (three rotations multiplied in Q2.30, rounded once)
//   translation, scaling    exact
//   compose                 <= 2^-17 (exact sums of exact products, rounded once)
//   look_at                 rotation rows <= 2^-16; translation <= 2^-16 + 2^-21 |eye|
//   perspective focal_px    relative <= 2^-16 plus 2^-17 absolute, for fov_y in
//                           [1, 179] degrees
// Every result saturates instead of wrapping (entries of Q16.16 are within +-32768).
// Cost: setup code, per object and frame (a rotation is two table lookups and ~20 exact
// products; look_at three rsqrt; perspective one 64-bit division).
#pragma once

#include "fixel/camera.hpp"
#include "fixel/rsqrt.hpp"
#include "fixel/turn.hpp"

namespace fixel {

// The rotation by angle a about the unit axis k (Q2.30; |k| = 1 to the format's precision),
// right-handed (counter-clockwise looking from +k toward the origin): Rodrigues' formula
// R = cos(a) I + sin(a) [k]x + (1 - cos(a)) k k^T.
Mat4<Q16_16> rotation_axis(Vec3<Q2_30> k, Turn a) noexcept;
Mat4<Q16_16> rotation_x(Turn a) noexcept;
Mat4<Q16_16> rotation_y(Turn a) noexcept;
Mat4<Q16_16> rotation_z(Turn a) noexcept;
// Euler angles applied X first, then Y, then Z: R = Rz(az) Ry(ay) Rx(ax) (extrinsic x-y-z,
// i.e. intrinsic z-y'-x''), the product taken in Q2.30 and rounded once.
Mat4<Q16_16> rotation_xyz(Turn ax, Turn ay, Turn az) noexcept;

// The same rotations as 3x3 Q2.30 matrices (the precise form, before the Q16.16 rounding),
// and the affine matrix with a given linear part and translation.
Mat3<Q2_30> rotation3_axis(Vec3<Q2_30> k, Turn a) noexcept;
Mat4<Q16_16> affine(const Mat3<Q2_30>& linear, Vec3<Q16_16> t) noexcept;

Mat4<Q16_16> translation(Vec3<Q16_16> t) noexcept;
Mat4<Q16_16> scaling(Q16_16 sx, Q16_16 sy, Q16_16 sz) noexcept;
Mat4<Q16_16> scaling(Q16_16 s) noexcept;

// a b as affine transforms (b first, then a): rows 0..2 of the product, row 3 = 0 0 0 1 (row 3
// of a and b is taken as 0 0 0 1, as Camera::view's is). model_k = compose(spin_k, model_0);
// the renderer forms view * model itself (geometry.hpp's make_object_xform).
Mat4<Q16_16> compose(const Mat4<Q16_16>& a, const Mat4<Q16_16>& b) noexcept;

// The world -> eye matrix of a camera at `eye` looking at `target`, `up` giving the screen's up
// direction (camera.hpp: the eye looks down -Z, +Y up): rows s = normalize(f x up),
// u = s x f, -f with f = normalize(target - eye), translation -(R eye). up must not be parallel
// to target - eye, and target != eye (a degenerate view has zero rows).
Mat4<Q16_16> look_at(Vec3<Q16_16> eye, Vec3<Q16_16> target, Vec3<Q16_16> up) noexcept;

// Camera::focal_px for a vertical field of view fov_y (0 < fov_y < 1/2 turn) over a target
// height_px pixels tall: (height_px / 2) / tan(fov_y / 2), rounded, saturated. The core's
// projection is in pixels with square pixels, so the horizontal field of view follows from the
// target's width (the aspect ratio is width / height, no separate parameter).
Q16_16 focal_px_for_fov(Turn fov_y, uint16_t height_px) noexcept;
// A Camera from its view matrix (look_at), vertical field of view, target height and planes
// (camera.hpp's ranges: the renderer refuses a camera outside them).
Camera perspective(const Mat4<Q16_16>& view, Turn fov_y, uint16_t height_px, Q16_16 near_plane,
                   Q16_16 far_plane) noexcept;

}  // namespace fixel
