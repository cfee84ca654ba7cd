// The scene's matrices in double, shared by the fixed path (core_scene.cpp
// converts them to Q16.16) and the double reference: the camera's view
// (look_at), its projection, each object's model matrix, and the small vector
// and 4x4 helpers they are built from. Column-major, OpenGL layout:
// m[col * 4 + row]; right-handed world, the camera looks down -z.
#pragma once

#include <array>

#include "model/scene.hpp"

namespace fixel::host {

using Mat4d = std::array<double, 16>;

inline constexpr double kPi = 3.14159265358979323846;

Vec3d minus(const Vec3d& a, const Vec3d& b);
Vec3d cross(const Vec3d& a, const Vec3d& b);
double dot(const Vec3d& a, const Vec3d& b);
// The unit vector along v; +z for the zero vector.
Vec3d normalize(const Vec3d& v);
// The linear part (upper 3x3) of m applied to v.
Vec3d rotate(const Mat4d& m, const Vec3d& v);

Mat4d mul(const Mat4d& a, const Mat4d& b);
Mat4d identity();

Mat4d look_at(const CameraSpec& c);
Mat4d perspective(const CameraSpec& c, double aspect);
// T * Rz * Ry * Rx * S: scale, then rotate about X, Y, Z, then translate.
Mat4d model_matrix(const Transform& t);

}  // namespace fixel::host
