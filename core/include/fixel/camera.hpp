// The camera of the fixed-point pipeline.
// Owns: Camera (world -> eye transform, pinhole projection in pixels, near and far planes)
// and the conventions every stage shares:
//  - eye space is right-handed, the camera looks down -Z with +Y up (as OpenGL);
//  - w = -z_eye is the eye depth; visible points have near <= w <= far;
//  - screen x = W/2 + focal_px * x_eye / w, screen y = H/2 - focal_px * y_eye / w (y down),
//    pixel (x, y) has its centre at (x + 0.5, y + 0.5); square pixels;
//  - screen positions are snapped (rounded half up) to 1/16 pixel (kSubpixelBits = 4).
#pragma once

#include "fixel/mat.hpp"

namespace fixel {

constexpr int kSubpixelBits = 4;                     // screen positions in Q.4
constexpr int32_t kSubpixelOne = 1 << kSubpixelBits;

struct Camera {
  // World -> eye, affine (rows 0..2; row 3 is ignored and taken as 0 0 0 1), Q16.16.
  Mat4<Q16_16> view = Mat4<Q16_16>::identity();
  // Focal length in pixels: (height / 2) / tan(fov_y / 2). Must be in (0, 4096].
  Q16_16 focal_px = Q16_16::from_int(120);
  // Eye-space distances, 1/1024 <= near < far <= 32767, far / near <= 2^20.
  Q16_16 near_plane = Q16_16::ratio(1, 10);
  Q16_16 far_plane = Q16_16::from_int(100);
};

}  // namespace fixel
