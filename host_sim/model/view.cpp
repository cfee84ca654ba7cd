#include "model/view.hpp"

#include <cmath>

namespace fixel::host {

Vec3d minus(const Vec3d& a, const Vec3d& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3d& a, const Vec3d& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3d normalize(const Vec3d& v) {
  const double l = std::sqrt(dot(v, v));
  return l > 0 ? Vec3d{v[0] / l, v[1] / l, v[2] / l} : Vec3d{0, 0, 1};
}
Vec3d rotate(const Mat4d& m, const Vec3d& v) {
  return {m[0] * v[0] + m[4] * v[1] + m[8] * v[2], m[1] * v[0] + m[5] * v[1] + m[9] * v[2],
          m[2] * v[0] + m[6] * v[1] + m[10] * v[2]};
}

Mat4d mul(const Mat4d& a, const Mat4d& b) {
  Mat4d r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k)
        s += a[static_cast<size_t>(k * 4 + row)] * b[static_cast<size_t>(c * 4 + k)];
      r[static_cast<size_t>(c * 4 + row)] = s;
    }
  return r;
}
Mat4d identity() {
  Mat4d m{};
  m[0] = m[5] = m[10] = m[15] = 1;
  return m;
}

Mat4d look_at(const CameraSpec& c) {
  const Vec3d f = normalize(minus(c.target, c.eye));
  const Vec3d s = normalize(cross(f, c.up));
  const Vec3d u = cross(s, f);
  Mat4d m = identity();
  for (int k = 0; k < 3; ++k) {
    m[static_cast<size_t>(k * 4 + 0)] = s[static_cast<size_t>(k)];
    m[static_cast<size_t>(k * 4 + 1)] = u[static_cast<size_t>(k)];
    m[static_cast<size_t>(k * 4 + 2)] = -f[static_cast<size_t>(k)];
  }
  m[12] = -dot(s, c.eye);
  m[13] = -dot(u, c.eye);
  m[14] = dot(f, c.eye);
  return m;
}

Mat4d perspective(const CameraSpec& c, double aspect) {
  const double t = 1.0 / std::tan(c.fov_y_deg * kPi / 360.0);
  const double n = c.near_plane, f = c.far_plane;
  Mat4d m{};
  m[0] = t / aspect;
  m[5] = t;
  m[10] = (f + n) / (n - f);
  m[11] = -1;
  m[14] = 2 * f * n / (n - f);
  return m;
}

Mat4d model_matrix(const Transform& t) {
  auto rot = [](int axis, double deg) {
    const double a = deg * kPi / 180, c = std::cos(a), s = std::sin(a);
    Mat4d m = identity();
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // rotate i towards j
    m[static_cast<size_t>(i * 4 + i)] = c;
    m[static_cast<size_t>(j * 4 + j)] = c;
    m[static_cast<size_t>(i * 4 + j)] = s;
    m[static_cast<size_t>(j * 4 + i)] = -s;
    return m;
  };
  Mat4d s = identity();
  s[0] = t.scale[0], s[5] = t.scale[1], s[10] = t.scale[2];
  Mat4d tr = identity();
  tr[12] = t.translate[0], tr[13] = t.translate[1], tr[14] = t.translate[2];
  // T * Rz * Ry * Rx * S: scale, then rotate about X, Y, Z, then translate.
  return mul(tr, mul(rot(2, t.rotate_deg[2]),
                     mul(rot(1, t.rotate_deg[1]), mul(rot(0, t.rotate_deg[0]), s))));
}

}  // namespace fixel::host
