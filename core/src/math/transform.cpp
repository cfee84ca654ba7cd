// Model and view matrices, look_at and perspective (transform.hpp: formats and bounds).
#include "fixel/transform.hpp"

namespace fixel {
namespace {

// a b exactly for 0 <= a <= 2^31 (1 - cos in Q2.30 reaches 2.0) and any int32 b: one
// 32x32->64 unsigned product, no __aeabi_lmul on Cortex-M0.
int64_t mul_u32_s32(uint32_t a, int32_t b) noexcept {
  const uint64_t p = umul32_wide(a, static_cast<uint32_t>(magnitude64(b)));
  return b < 0 ? -static_cast<int64_t>(p) : static_cast<int64_t>(p);
}

Mat4<Q16_16> with_row3(Mat4<Q16_16> m) noexcept {
  m.m[3][0] = m.m[3][1] = m.m[3][2] = Q16_16::zero();
  m.m[3][3] = Q16_16::one();
  return m;
}

}  // namespace

Mat3<Q2_30> rotation3_axis(Vec3<Q2_30> k, Turn a) noexcept {
  const SinCos sc = sincos_turn(a);
  const int32_t c = sc.cos.raw, s = sc.sin.raw;
  const uint32_t omc = static_cast<uint32_t>((int64_t{1} << 30) - c);  // 1 - cos, [0, 2^31]
  const int32_t kv[3] = {k.x.raw, k.y.raw, k.z.raw};
  // [k]x: the cross-product matrix, entry (i, j) = sign * k[other].
  const int32_t cross_m[3][3] = {{0, -kv[2], kv[1]}, {kv[2], 0, -kv[0]}, {-kv[1], kv[0], 0}};
  Mat3<Q2_30> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int32_t kk = mul_round_sat32<30>(kv[i], kv[j]);  // k_i k_j, Q2.30
      int64_t v = mul_u32_s32(omc, kk) + smul32_wide(s, cross_m[i][j]);  // Q4.60, |v| < 2^62
      if (i == j) v += int64_t{c} * (int64_t{1} << 30);
      r.m[i][j] = Q2_30::from_raw(round_shift_sat32<30>(v));
    }
  return r;
}

Mat4<Q16_16> affine(const Mat3<Q2_30>& linear, Vec3<Q16_16> t) noexcept {
  Mat4<Q16_16> m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[i][j] = linear.m[i][j].to<Q16_16>();
  m.m[0][3] = t.x;
  m.m[1][3] = t.y;
  m.m[2][3] = t.z;
  return with_row3(m);
}

Mat4<Q16_16> rotation_axis(Vec3<Q2_30> k, Turn a) noexcept { return affine(rotation3_axis(k, a), {}); }

namespace {
constexpr Vec3<Q2_30> kAxisX{Q2_30::one(), Q2_30::zero(), Q2_30::zero()};
constexpr Vec3<Q2_30> kAxisY{Q2_30::zero(), Q2_30::one(), Q2_30::zero()};
constexpr Vec3<Q2_30> kAxisZ{Q2_30::zero(), Q2_30::zero(), Q2_30::one()};
}  // namespace

// About a coordinate axis Rodrigues' formula is exact: k k^T and [k]x hold only 0 and +-1.
Mat4<Q16_16> rotation_x(Turn a) noexcept { return rotation_axis(kAxisX, a); }
Mat4<Q16_16> rotation_y(Turn a) noexcept { return rotation_axis(kAxisY, a); }
Mat4<Q16_16> rotation_z(Turn a) noexcept { return rotation_axis(kAxisZ, a); }

Mat4<Q16_16> rotation_xyz(Turn ax, Turn ay, Turn az) noexcept {
  const Mat3<Q2_30> yx = mul<Q2_30>(rotation3_axis(kAxisY, ay), rotation3_axis(kAxisX, ax));
  return affine(mul<Q2_30>(rotation3_axis(kAxisZ, az), yx), {});
}

Mat4<Q16_16> translation(Vec3<Q16_16> t) noexcept {
  Mat4<Q16_16> m = Mat4<Q16_16>::identity();
  m.m[0][3] = t.x;
  m.m[1][3] = t.y;
  m.m[2][3] = t.z;
  return m;
}

Mat4<Q16_16> scaling(Q16_16 sx, Q16_16 sy, Q16_16 sz) noexcept {
  Mat4<Q16_16> m = Mat4<Q16_16>::identity();
  m.m[0][0] = sx;
  m.m[1][1] = sy;
  m.m[2][2] = sz;
  return m;
}
Mat4<Q16_16> scaling(Q16_16 s) noexcept { return scaling(s, s, s); }

Mat4<Q16_16> compose(const Mat4<Q16_16>& a, const Mat4<Q16_16>& b) noexcept {
  // Linear part: the 3x3 product; translation: a applied to b's translation as a point.
  const Mat3<Q16_16> lin = mul<Q16_16>(a.linear(), b.linear());
  const Vec3<Q16_16> t = transform_point<Q16_16>(a, Vec3<Q16_16>{b.m[0][3], b.m[1][3], b.m[2][3]});
  Mat4<Q16_16> m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[i][j] = lin.m[i][j];
  m.m[0][3] = t.x;
  m.m[1][3] = t.y;
  m.m[2][3] = t.z;
  return with_row3(m);
}

Mat4<Q16_16> look_at(Vec3<Q16_16> eye, Vec3<Q16_16> target, Vec3<Q16_16> up) noexcept {
  const Vec3<Q2_30> f = normalize(target - eye);
  const Vec3<Q2_30> s = normalize(cross<Q2_30>(f, normalize(up)));
  const Vec3<Q2_30> u = cross<Q2_30>(s, f);  // unit: s and f are unit and orthogonal
  const Vec3<Q2_30> rows[3] = {s, u, -f};
  Mat3<Q2_30> r{};
  Vec3<Q16_16> t{};
  Q16_16* tv[3] = {&t.x, &t.y, &t.z};
  for (int i = 0; i < 3; ++i) {
    r.m[i][0] = rows[i].x;
    r.m[i][1] = rows[i].y;
    r.m[i][2] = rows[i].z;
    *tv[i] = dot<Q16_16>(-rows[i], eye);  // -(R eye), from the Q2.30 rows, rounded once
  }
  return affine(r, t);
}

Q16_16 focal_px_for_fov(Turn fov_y, uint16_t height_px) noexcept {
  const SinCos h = sincos_turn(fov_y.half());
  if (h.sin.raw <= 0) return Q16_16::max();
  // (height / 2) cos / sin in Q16.16: height 2^15 cos (Q2.30) / sin (Q2.30); |num| < 2^62.
  const int64_t num = smul32_wide(static_cast<int32_t>(height_px) << 15, h.cos.raw);
  return Q16_16::from_raw_sat(div_round64_den32(num, h.sin.raw));
}

Camera perspective(const Mat4<Q16_16>& view, Turn fov_y, uint16_t height_px, Q16_16 near_plane,
                   Q16_16 far_plane) noexcept {
  Camera c;
  c.view = view;
  c.focal_px = focal_px_for_fov(fov_y, height_px);
  c.near_plane = near_plane;
  c.far_plane = far_plane;
  return c;
}

}  // namespace fixel
