// Unit tests for fixel/mat.hpp: matrix x vector, affine points, matrix x matrix, transpose.
#include "fixel/mat.hpp"

#include "fixel_catch.hpp"

using namespace fixel;

namespace {
Vec3<Q16_16> v16(double x, double y, double z) {
  auto c = [](double d) { return Q16_16::from_raw(static_cast<int32_t>(d * 65536)); };
  return {c(x), c(y), c(z)};
}
double d16(Q16_16 q) { return q.raw / 65536.0; }
}  // namespace

TEST_CASE("matrix times vector and matrix times matrix") {
  Mat4<Q16_16> m = Mat4<Q16_16>::identity();
  m.m[0][3] = Q16_16::from_int(10);  // translate x by 10
  m.m[1][1] = Q16_16::from_int(2);   // scale y by 2
  const auto p = transform_point<Q16_16>(m, v16(1, 2, 3));
  CHECK(d16(p.x) == 11);
  CHECK(d16(p.y) == 4);
  CHECK(d16(p.z) == 3);
  const auto mm = mul<Q16_16>(m, m);
  CHECK(d16(mm.m[0][3]) == 20);
  CHECK(d16(mm.m[1][1]) == 4);
  const Vec4<Q16_16> h = mul<Q16_16>(m, Vec4<Q16_16>{v16(1, 2, 3).x, v16(1, 2, 3).y, v16(1, 2, 3).z, Q16_16::from_int(1)});
  CHECK(d16(h.x) == 11);
  CHECK(d16(h.w) == 1);
  // 90 degree rotation about z in Q2.30, applied twice = 180 degrees
  Mat3<Q2_30> r{};
  r.m[0][1] = Q2_30::from_int(-1);
  r.m[1][0] = Q2_30::from_int(1);
  r.m[2][2] = Q2_30::from_int(1);
  const auto r2 = mul<Q2_30>(r, r);
  CHECK(r2.m[0][0].raw == -(1 << 30));
  CHECK(r2.m[1][1].raw == -(1 << 30));
  const auto t = transpose(r);
  CHECK(t.m[1][0].raw == -(1 << 30));
  const auto rv = mul<Q2_30>(r, Vec3<Q2_30>{Q2_30::from_int(1), Q2_30::zero(), Q2_30::zero()});
  CHECK(rv.y.raw == (1 << 30));
  CHECK(rv.x.raw == 0);
}

TEST_CASE("matrix products saturate instead of wrapping, and round once") {
  Mat3<Q16_16> big{};
  for (auto& row : big.m)
    for (auto& e : row) e = Q16_16::from_int(30000);
  const auto r = mul<Q16_16>(big, v16(30000, 30000, 30000));
  CHECK(r.x.raw == INT32_MAX);
  const auto n = mul<Q16_16>(big, v16(-30000, -30000, -30000));
  CHECK(n.x.raw == INT32_MIN);
  // 1/3 * 1.5 three times: the exact sum 1.5 is rounded once, not three times.
  Mat3<Q16_16> third{};
  for (auto& e : third.m[0]) e = Q16_16::from_raw(21845);  // 0.33333
  const auto s = mul<Q16_16>(third, v16(1.5, 1.5, 1.5));
  CHECK(s.x.raw == static_cast<int32_t>((3LL * 21845 * 98304 + 32768) >> 16));
}
