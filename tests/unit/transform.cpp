// Unit tests for fixel/transform.hpp: every matrix builder against the same formula in double
// on the same fixed-point inputs, within the bounds the header states, over every table angle
// (1024 knots) and 10^4 random inputs.
#include "fixel/transform.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "fixel_catch.hpp"

using namespace fixel;

namespace {
constexpr double kTwoPi = 6.283185307179586476925;

using D3 = std::array<double, 3>;
using D33 = std::array<D3, 3>;

double rad(Turn a) { return kTwoPi * std::ldexp(static_cast<double>(a.raw), -32); }
double v16(Q16_16 v) { return std::ldexp(static_cast<double>(v.raw), -16); }
double v30(Q2_30 v) { return std::ldexp(static_cast<double>(v.raw), -30); }
Q16_16 q16(double v) { return Q16_16::from_raw(static_cast<int32_t>(std::lround(std::ldexp(v, 16)))); }
Q2_30 q30(double v) { return Q2_30::from_raw(static_cast<int32_t>(std::lround(std::ldexp(v, 30)))); }

D33 rodrigues(D3 k, double a) {
  const double c = std::cos(a), s = std::sin(a);
  const D33 kx = {{{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}}};
  D33 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = (i == j ? c : 0) + s * kx[i][j] + (1 - c) * k[i] * k[j];
  return r;
}
D33 mul(const D33& a, const D33& b) {
  D33 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

// The largest |entry - expected| of the linear part, and that row 3 is 0 0 0 1.
double linear_err(const Mat4<Q16_16>& m, const D33& want) {
  double e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e = std::fmax(e, std::fabs(v16(m.m[i][j]) - want[i][j]));
  return e;
}
bool row3_ok(const Mat4<Q16_16>& m) {
  return m.m[3][0].raw == 0 && m.m[3][1].raw == 0 && m.m[3][2].raw == 0 && m.m[3][3].raw == 65536;
}

// Every table knot, then random angles.
template <class F>
void sweep_angles(uint32_t seed, F&& f) {
  for (uint32_t k = 0; k < 1024; ++k) f(Turn{k << 22});
  std::mt19937 rng(seed);
  for (int i = 0; i < 10000; ++i) f(Turn{static_cast<uint32_t>(rng())});
}

D3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  D3 v{n(rng), n(rng), n(rng)};
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / l, v[1] / l, v[2] / l};
}
void report(const char* what, double err, double bound) {
  std::printf("%s: max |err| %.3g = 2^%.2f (bound 2^%.0f)\n", what, err, std::log2(err), std::log2(bound));
}
}  // namespace

TEST_CASE("rotation_x/y/z: entries within 2^-16 of double, right-handed, row 3 = 0 0 0 1") {
  double worst = 0;
  sweep_angles(1, [&](Turn a) {
    const double t = rad(a);
    const D33 rx = rodrigues({1, 0, 0}, t), ry = rodrigues({0, 1, 0}, t), rz = rodrigues({0, 0, 1}, t);
    const Mat4<Q16_16> mx = rotation_x(a), my = rotation_y(a), mz = rotation_z(a);
    REQUIRE((row3_ok(mx) && row3_ok(my) && row3_ok(mz)));
    worst = std::fmax(worst, std::fmax(linear_err(mx, rx), std::fmax(linear_err(my, ry), linear_err(mz, rz))));
  });
  report("rotation_x/y/z", worst, std::ldexp(1, -16));
  CHECK(worst <= std::ldexp(1.0, -16));
  // A quarter turn: z takes +X to +Y, x takes +Y to +Z, y takes +Z to +X (exactly).
  const Turn q = Turn::degrees(90);
  CHECK((rotation_z(q).m[1][0].raw == 65536 && rotation_x(q).m[2][1].raw == 65536 && rotation_y(q).m[0][2].raw == 65536));
  CHECK(rotation_x(Turn{0}).m[1][1].raw == 65536);
}

TEST_CASE("rotation_axis: entries within 2^-15 of Rodrigues in double, random unit axes") {
  std::mt19937 rng(2);
  double worst = 0;
  sweep_angles(3, [&](Turn a) {
    const D3 k = random_unit(rng);
    const Vec3<Q2_30> kq{q30(k[0]), q30(k[1]), q30(k[2])};
    const D3 kd{v30(kq.x), v30(kq.y), v30(kq.z)};  // the fixed-point axis the core sees
    const Mat4<Q16_16> m = rotation_axis(kq, a);
    REQUIRE(row3_ok(m));
    REQUIRE((m.m[0][3].raw == 0 && m.m[1][3].raw == 0 && m.m[2][3].raw == 0));
    worst = std::fmax(worst, linear_err(m, rodrigues(kd, rad(a))));
  });
  report("rotation_axis", worst, std::ldexp(1, -15));
  CHECK(worst <= std::ldexp(1.0, -15));
}

TEST_CASE("rotation_xyz: Rz Ry Rx (X first) within 2^-15 of double") {
  std::mt19937 rng(4);
  double worst = 0;
  sweep_angles(5, [&](Turn ax) {
    const Turn ay{static_cast<uint32_t>(rng())}, az{static_cast<uint32_t>(rng())};
    const D33 want = mul(rodrigues({0, 0, 1}, rad(az)), mul(rodrigues({0, 1, 0}, rad(ay)), rodrigues({1, 0, 0}, rad(ax))));
    const Mat4<Q16_16> m = rotation_xyz(ax, ay, az);
    REQUIRE(row3_ok(m));
    worst = std::fmax(worst, linear_err(m, want));
  });
  report("rotation_xyz", worst, std::ldexp(1, -15));
  CHECK(worst <= std::ldexp(1.0, -15));
  // Order: X first. A quarter turn about X then about Z takes +Y to +Z (X leaves Z alone after).
  const Mat4<Q16_16> m = rotation_xyz(Turn::degrees(90), Turn{0}, Turn::degrees(90));
  CHECK(m.m[2][1].raw == 65536);  // column 1 (the image of +Y) is +Z
}

TEST_CASE("translation, scaling: exact; compose: within 2^-17 (one rounding) of double") {
  const Vec3<Q16_16> t{q16(1.5), q16(-2.25), q16(300.0)};
  const Mat4<Q16_16> tm = translation(t);
  CHECK((tm.m[0][3] == t.x && tm.m[1][3] == t.y && tm.m[2][3] == t.z && tm.m[0][0].raw == 65536 && row3_ok(tm)));
  const Mat4<Q16_16> sm = scaling(q16(2), q16(0.5), q16(-3));
  CHECK((sm.m[0][0] == q16(2) && sm.m[1][1] == q16(0.5) && sm.m[2][2] == q16(-3) && sm.m[0][1].raw == 0 && row3_ok(sm)));
  CHECK(scaling(q16(0.25)).m[2][2] == q16(0.25));

  std::mt19937 rng(6);
  std::uniform_real_distribution<double> lin(-4, 4), tr(-100, 100);
  double worst = 0;
  for (int n = 0; n < 10000; ++n) {
    Mat4<Q16_16> a = Mat4<Q16_16>::identity(), b = Mat4<Q16_16>::identity();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        a.m[i][j] = q16(lin(rng));
        b.m[i][j] = q16(lin(rng));
      }
      a.m[i][3] = q16(tr(rng));
      b.m[i][3] = q16(tr(rng));
    }
    const Mat4<Q16_16> c = compose(a, b);
    REQUIRE(row3_ok(c));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) {
        double want = j == 3 ? v16(a.m[i][3]) : 0;
        for (int k = 0; k < 3; ++k) want += v16(a.m[i][k]) * v16(b.m[k][j]);
        worst = std::fmax(worst, std::fabs(v16(c.m[i][j]) - want));
      }
  }
  report("compose", worst, std::ldexp(1, -17));
  CHECK(worst <= std::ldexp(1.0, -17));
  // Order: compose(a, b) applies b first.
  const Mat4<Q16_16> tr_rot = compose(translation(t), rotation_z(Turn::degrees(90)));
  CHECK((tr_rot.m[0][3] == t.x && tr_rot.m[1][0].raw == 65536));
}

TEST_CASE("look_at: rows within 2^-16, translation within 2^-16 + 2^-21 |eye| of double") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> pos(-60, 60);
  double worst_rows = 0, worst_t = 0;
  int cases = 0;
  while (cases < 10000) {
    const Vec3<Q16_16> eye{q16(pos(rng)), q16(pos(rng)), q16(pos(rng))};
    const Vec3<Q16_16> target{q16(pos(rng)), q16(pos(rng)), q16(pos(rng))};
    const D3 u = random_unit(rng);
    const Vec3<Q16_16> up{q16(u[0] * 3), q16(u[1] * 3), q16(u[2] * 3)};
    const D3 e{v16(eye.x), v16(eye.y), v16(eye.z)};
    D3 f{v16(target.x) - e[0], v16(target.y) - e[1], v16(target.z) - e[2]};
    const D3 ud{v16(up.x), v16(up.y), v16(up.z)};
    const double fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (double& x : f) x /= fl;
    D3 s{f[1] * ud[2] - f[2] * ud[1], f[2] * ud[0] - f[0] * ud[2], f[0] * ud[1] - f[1] * ud[0]};
    const double sl = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    if (fl < 0.5 || sl < 0.3) continue;  // up nearly along the view: a badly conditioned basis
    ++cases;
    for (double& x : s) x /= sl;
    const D3 uu{s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
    const D33 rows = {s, uu, D3{-f[0], -f[1], -f[2]}};
    const Mat4<Q16_16> m = look_at(eye, target, up);
    REQUIRE(row3_ok(m));
    worst_rows = std::fmax(worst_rows, linear_err(m, rows));
    const double elen = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    for (int i = 0; i < 3; ++i) {
      const double want = -(rows[i][0] * e[0] + rows[i][1] * e[1] + rows[i][2] * e[2]);
      const double err = std::fabs(v16(m.m[i][3]) - want);
      REQUIRE(err <= std::ldexp(1.0, -16) + std::ldexp(elen, -21));
      worst_t = std::fmax(worst_t, err);
    }
  }
  report("look_at rows", worst_rows, std::ldexp(1, -16));
  std::printf("look_at translation: max |err| %.3g (|eye| < 104)\n", worst_t);
  CHECK(worst_rows <= std::ldexp(1.0, -16));
  // The eye maps to the origin and the target onto -Z.
  const Mat4<Q16_16> m = look_at({q16(0), q16(0), q16(3)}, {q16(0), q16(0), q16(0)}, {q16(0), q16(1), q16(0)});
  CHECK((m.m[2][3] == q16(-3) && m.m[0][0].raw == 65536 && m.m[1][1].raw == 65536 && m.m[2][2].raw == 65536));
}

TEST_CASE("perspective: focal_px within 2^-16 relative + 2^-17 of (H/2)/tan(fov/2), fov 1..179 degrees") {
  std::mt19937 rng(10);
  const Turn lo = Turn::degrees(1), hi = Turn::degrees(179);
  std::uniform_int_distribution<uint32_t> fov_raw(lo.raw, hi.raw);
  double worst_rel = 0;
  auto check = [&](Turn fov, uint16_t h) {
    const double want = (h / 2.0) / std::tan(rad(fov) / 2);
    const double got = v16(focal_px_for_fov(fov, h));
    INFO("fov raw " << fov.raw << " height " << h);
    if (want >= 32768) {  // saturated
      REQUIRE(focal_px_for_fov(fov, h) == Q16_16::max());
      return;
    }
    const double err = std::fabs(got - want);
    REQUIRE(err <= want * std::ldexp(1.0, -16) + std::ldexp(1.0, -17));
    if (want >= 16) worst_rel = std::fmax(worst_rel, err / want);  // where the 2^-17 term is small
  };
  for (int deg = 1; deg <= 179; ++deg)
    for (uint16_t h : {16, 240, 1080}) check(Turn::degrees(deg), h);
  for (int i = 0; i < 10000; ++i) check(Turn{fov_raw(rng)}, static_cast<uint16_t>(16 + rng() % 1905));
  std::printf("focal_px_for_fov: max relative error %.3g = 2^%.2f (focal >= 16 px)\n", worst_rel, std::log2(worst_rel));
  const Camera c = perspective(Mat4<Q16_16>::identity(), Turn::degrees(90), 240, q16(0.5), q16(50));
  CHECK((c.focal_px == q16(120) && c.near_plane == q16(0.5) && c.far_plane == q16(50)));
}
