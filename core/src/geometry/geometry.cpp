// Vertex stage: transforms, projection and clipping (see geometry.hpp for the ranges).
#include "fixel/geometry.hpp"

#include "fixel/rsqrt.hpp"

namespace fixel {
namespace {

constexpr int64_t abs64(int64_t v) noexcept { return v < 0 ? -v : v; }

int32_t clamp_q4(int64_t v) noexcept {
  constexpr int64_t lim = 32767;
  return static_cast<int32_t>(v < -lim ? -lim : (v > lim ? lim : v));
}

// Signed distance of an eye point to clip plane k (>= 0 inside). Planes 0/1 (near/far) are
// in Q16 eye units, planes 2..5 (guard band) in Q32; each plane is only compared with itself.
int64_t plane_distance(const Viewport& vp, int k, const Vec3<Q16_16>& p) noexcept {
  const int64_t w = -int64_t{p.z.raw};
  const int64_t fx = int64_t{vp.focal_px.raw} * p.x.raw;
  const int64_t fy = int64_t{vp.focal_px.raw} * p.y.raw;
  const int64_t half_w = int64_t{vp.width + 2 * vp.guard_px} * w * 32768;   // (W/2 + G) w
  const int64_t half_h = int64_t{vp.height + 2 * vp.guard_px} * w * 32768;  // (H/2 + G) w
  switch (k) {
    case 0: return w - vp.near_plane.raw;
    case 1: return vp.far_plane.raw - w;
    case 2: return fx + half_w;  // x >= -G
    case 3: return half_w - fx;  // x <= W + G
    case 4: return half_h - fy;  // y >= -G (screen y grows downwards)
    default: return fy + half_h; // y <= H + G
  }
}

// The point in + t (out - in), t = d_in / (d_in - d_out) in Q2.30, on both position and
// barycentric weights. Depends only on (in, out), so shared edges are cut identically.
ClipVertex intersect(const ClipVertex& in, const ClipVertex& out, int64_t d_in,
                     int64_t d_out) noexcept {
  int64_t num = d_in, den = d_in - d_out;  // 0 <= num < den
  while (den >= (int64_t{1} << 32)) {
    num >>= 1;
    den >>= 1;
  }
  const int64_t t = den > 0 ? (num << 30) / den : 0;  // Q2.30 in [0, 2^30]
  auto lerp = [t](int32_t a, int32_t b) {
    const int64_t d = int64_t{b} - a;
    return saturate<int32_t>(a + shift_right_round64(d * t, 30));
  };
  ClipVertex r;
  r.eye.x = Q16_16::from_raw(lerp(in.eye.x.raw, out.eye.x.raw));
  r.eye.y = Q16_16::from_raw(lerp(in.eye.y.raw, out.eye.y.raw));
  r.eye.z = Q16_16::from_raw(lerp(in.eye.z.raw, out.eye.z.raw));
  for (int i = 0; i < 3; ++i) r.bary[i] = Q2_30::from_raw(lerp(in.bary[i].raw, out.bary[i].raw));
  return r;
}

}  // namespace

bool make_viewport(const Camera& cam, int32_t width, int32_t height, Viewport* out) noexcept {
  *out = Viewport{};
  if (width < 1 || height < 1 || width > kMaxTargetSide || height > kMaxTargetSide) return false;
  const int32_t near_raw = cam.near_plane.raw, far_raw = cam.far_plane.raw;
  if (cam.focal_px.raw <= 0 || cam.focal_px.raw > (4096 << 16)) return false;
  if (near_raw < 64 || far_raw <= near_raw || far_raw > (32767 << 16)) return false;
  if (int64_t{far_raw} > (int64_t{near_raw} << 20)) return false;
  const int32_t side = width > height ? width : height;
  out->width = width;
  out->height = height;
  out->guard_px = 2040 - side < 1024 ? 2040 - side : 1024;
  out->focal_px = cam.focal_px;
  out->near_plane = cam.near_plane;
  out->far_plane = cam.far_plane;
  return true;
}

// Fills normal_m as the rotation of a rotation-times-uniform-scale linear part (see
// ObjectXform). Entries are taken as Q16.8 so that the squared norms fit int64.
static bool make_rigid_normal_matrix(ObjectXform& x) noexcept {
  int64_t l[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l[i][j] = x.modelview.m[i][j].raw / 256;
  int64_t gram[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) gram[i][j] = l[i][0] * l[j][0] + l[i][1] * l[j][1] + l[i][2] * l[j][2];
  const int64_t n = gram[0][0];
  if (n < (int64_t{1} << 12)) return false;  // scale below 1/4: let the general path decide
  const int64_t tol = n >> 12;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int64_t want = i == j ? n : 0;
      if (abs64(gram[i][j] - want) > tol) return false;
    }
  const ScaleFactor inv = rsqrt_q(static_cast<uint64_t>(n), 16);  // 1 / scale
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) x.normal_m[i][j] = mul_scale(x.modelview.m[i][j].raw, 16, inv, 30);
  x.rigid = true;
  return true;
}

ObjectXform make_object_xform(const Mat4<Q16_16>& view, const Mat4<Q16_16>& model) noexcept {
  Mat4<Q16_16> v = view, m = model;
  for (int j = 0; j < 4; ++j) {
    v.m[3][j] = j == 3 ? Q16_16::one() : Q16_16::zero();
    m.m[3][j] = j == 3 ? Q16_16::one() : Q16_16::zero();
  }
  ObjectXform x{};
  x.modelview = mul<Q16_16>(v, m);
  if (make_rigid_normal_matrix(x)) return x;
  int64_t cof[3][3];
  int64_t big = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const auto& l = x.modelview.m;
      cof[i][j] = int64_t{l[i1][j1].raw} * l[i2][j2].raw - int64_t{l[i1][j2].raw} * l[i2][j1].raw;
      if (abs64(cof[i][j]) > big) big = abs64(cof[i][j]);
    }
  }
  int shift = 0;  // bring the largest entry into [2^28, 2^29]
  while ((big >> shift) > (int64_t{1} << 29)) ++shift;
  int up = 0;
  while (big != 0 && (big << up) <= (int64_t{1} << 28)) ++up;  // no overflow for big > 2^28
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      x.normal_m[i][j] = static_cast<int32_t>(shift > 0 ? shift_right_round64(cof[i][j], shift)
                                                        : cof[i][j] * (int64_t{1} << up));
  return x;
}

// Eye coordinate i of p (Q16.16).
static Q16_16 eye_coordinate(const ObjectXform& x, int i, MeshPosition p) noexcept {
  const auto& m = x.modelview.m[i];
  const int64_t s = int64_t{m[3].raw} * 4096 +  // translation, Q16 -> Q28
                    dot3_32x16_wide(m[0].raw, m[1].raw, m[2].raw, p.x.raw, p.y.raw, p.z.raw);
  return Q16_16::from_raw(round_shift_sat32<12>(s));
}

Vec3<Q16_16> eye_position(const ObjectXform& x, MeshPosition p) noexcept {
  return {eye_coordinate(x, 0, p), eye_coordinate(x, 1, p), eye_coordinate(x, 2, p)};
}

Q16_16 eye_depth(const ObjectXform& x, MeshPosition p) noexcept { return eye_coordinate(x, 2, p); }

Vec3<Q2_30> eye_normal(const ObjectXform& x, MeshNormal n) noexcept {
  const int16_t c[3] = {n.x.raw, n.y.raw, n.z.raw};
  if (x.rigid) {  // a rotation (Q2.30) of a unit Q1.15 normal: Q3.45 -> Q2.30
    Q2_30 r[3];
    for (int i = 0; i < 3; ++i) {
      const int64_t s = dot3_32x16_wide(x.normal_m[i][0], x.normal_m[i][1], x.normal_m[i][2], c[0], c[1], c[2]);
      r[i] = Q2_30::from_raw(round_shift_sat32<15>(s));
    }
    return {r[0], r[1], r[2]};
  }
  int64_t v[3];
  int64_t big = 0;
  for (int i = 0; i < 3; ++i) {
    v[i] = 0;
    for (int j = 0; j < 3; ++j) v[i] += int64_t{x.normal_m[i][j]} * c[j];
    if (abs64(v[i]) > big) big = abs64(v[i]);
  }
  if (big == 0) return {Q2_30::zero(), Q2_30::zero(), Q2_30::zero()};
  return normalize_wide(v, big);
}

// The raw quotient, typed once by depth_q28 (returning the typed value from each branch here
// cost Cortex-M0 -Os two bytes).
static uint32_t depth_raw(const Viewport& vp, Q16_16 w) noexcept {
  if (w.raw <= vp.near_plane.raw) return 1u << 28;
  // near < w, so the quotient is < 2^28: the 32-bit-operand division applies when near > 0.
  const int64_t z = vp.near_plane.raw > 0
                        ? udiv64_32(static_cast<uint64_t>(vp.near_plane.raw) << 28, static_cast<uint32_t>(w.raw))
                        : sdiv64_by32(int64_t{vp.near_plane.raw} << 28, w.raw);
  return z < 1 ? 1u : static_cast<uint32_t>(z);
}

UQ4_28 depth_q28(const Viewport& vp, Q16_16 w) noexcept { return UQ4_28::from_raw(depth_raw(vp, w)); }

bool project(const Viewport& vp, Vec3<Q16_16> eye, ScreenVertex* out, bool with_depth) noexcept {
  const int32_t w = eye.z.raw == INT32_MIN ? INT32_MAX : -eye.z.raw;  // no overflow
  if (eye.z.raw == INT32_MIN || w < vp.near_plane.raw || w > vp.far_plane.raw) return false;
  const int64_t den = int64_t{w} << 12;  // f x / w in Q.4 = f.raw x.raw / (w.raw 2^12)
  const int64_t ox = div_round64_den32(smul32_wide(vp.focal_px.raw, eye.x.raw), den);
  const int64_t oy = div_round64_den32(smul32_wide(vp.focal_px.raw, eye.y.raw), den);
  const int64_t sx = int64_t{vp.width} * 8 + ox;
  const int64_t sy = int64_t{vp.height} * 8 - oy;
  const int64_t g = int64_t{vp.guard_px} * 16;
  if (sx < -g || sx > int64_t{vp.width} * 16 + g || sy < -g || sy > int64_t{vp.height} * 16 + g)
    return false;
  out->x_q4 = static_cast<int32_t>(sx);
  out->y_q4 = static_cast<int32_t>(sy);
  out->z.raw = with_depth ? depth_q28(vp, Q16_16::from_raw(w)).raw : 0u;
  return true;
}

ScreenVertex project_clipped(const Viewport& vp, Vec3<Q16_16> eye) noexcept {
  int64_t w = -int64_t{eye.z.raw};
  if (w < 1) w = 1;
  const int64_t den = w << 12;
  const int64_t g = int64_t{vp.guard_px} * 16;
  auto clamp_to = [](int64_t v, int64_t lo, int64_t hi) { return v < lo ? lo : (v > hi ? hi : v); };
  const int64_t sx = int64_t{vp.width} * 8 + div_round64(int64_t{vp.focal_px.raw} * eye.x.raw, den);
  const int64_t sy = int64_t{vp.height} * 8 - div_round64(int64_t{vp.focal_px.raw} * eye.y.raw, den);
  ScreenVertex s;
  s.x_q4 = clamp_q4(clamp_to(sx, -g, int64_t{vp.width} * 16 + g));
  s.y_q4 = clamp_q4(clamp_to(sy, -g, int64_t{vp.height} * 16 + g));
  s.z = depth_q28(vp, Q16_16::from_raw(static_cast<int32_t>(w > INT32_MAX ? INT32_MAX : w)));
  return s;
}

int clip_triangle(const Viewport& vp, const Vec3<Q16_16> tri[3],
                  ClipVertex out[kMaxClipVertices]) noexcept {
  ClipVertex buf[2][kMaxClipVertices + 1];
  int n = 3;
  for (int i = 0; i < 3; ++i) {
    buf[0][i].eye = tri[i];
    for (int j = 0; j < 3; ++j) buf[0][i].bary[j] = Q2_30::from_raw(i == j ? (1 << 30) : 0);
  }
  int cur = 0;
  for (int k = 0; k < 6 && n > 0; ++k) {
    const ClipVertex* src = buf[cur];
    ClipVertex* dst = buf[cur ^ 1];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const ClipVertex& p = src[i];
      const ClipVertex& q = src[(i + 1) % n];
      const int64_t dp = plane_distance(vp, k, p.eye), dq = plane_distance(vp, k, q.eye);
      const bool pin = dp >= 0, qin = dq >= 0;
      if (pin && m < kMaxClipVertices) dst[m++] = p;
      if (pin != qin && m < kMaxClipVertices) {
        dst[m++] = pin ? intersect(p, q, dp, dq) : intersect(q, p, dq, dp);
      }
    }
    n = m < 3 ? 0 : m;
    cur ^= 1;
  }
  for (int i = 0; i < n; ++i) out[i] = buf[cur][i];
  return n;
}

}  // namespace fixel
