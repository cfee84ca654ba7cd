// Unit tests for fixel/lighting.hpp and lighting_fast.hpp: hand-computed cases of the model.
#include "fixel/lighting.hpp"

#include <cmath>

#include "fixel/lighting_fast.hpp"
#include "fixel_catch.hpp"
#include "model/fixed_convert.hpp"

using namespace fixel;

namespace {
Q16_16 q(double v) { return to_fixed_sat<Q16_16>(v); }
RgbQ16 rgb(double r, double g, double b) { return {q(r), q(g), q(b)}; }
Vec3<Q2_30> unit(double x, double y, double z) {
  const double l = std::sqrt(x * x + y * y + z * z);
  Vec3<Q2_30> v{};
  to_fixed(x / l, y / l, z / l, v);
  return v;
}
Vec3<Q16_16> pos(double x, double y, double z) {
  Vec3<Q16_16> v{};
  to_fixed(x, y, z, v);
  return v;
}
double f(uint16_t c) { return c / 32768.0; }
constexpr double kTol = 0.05 / 255;  // far below one 8-bit shade, far above the core's error

struct Fixture {
  SpecTable table{};
  Material m{};
  LightingEnv env{};
  Fixture() {
    build_spec_table(20u << 16, table);
    m.ka = rgb(0.2, 0.3, 0.4);
    m.kd = rgb(0.5, 0.25, 0.125);
    m.ks = rgb(0.25, 0.25, 0.25);
    m.shininess_q16 = 20u << 16;
    m.model = SpecularModel::phong;
    m.spec = &table;
    env.ambient = rgb(0.5, 0.5, 0.5);
    env.viewer = Viewer::infinite;
    env.view_dir = unit(0, 0, 1);
  }
};
}  // namespace

TEST_CASE("ambient and emission only") {
  Fixture fx;
  fx.m.ie = rgb(0.05, 0, 0.1);
  const Rgb15 c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(std::fabs(f(c.r) - (0.05 + 0.5 * 0.2)) < kTol);
  CHECK(std::fabs(f(c.g) - 0.5 * 0.3) < kTol);
  CHECK(std::fabs(f(c.b) - (0.1 + 0.5 * 0.4)) < kTol);
}

TEST_CASE("directional light head-on: Ia Ka + Ip Kd + Ip Ks") {
  Fixture fx;
  fx.env.light_count = 1;
  fx.env.lights[0].type = LightType::directional;
  fx.env.lights[0].intensity = rgb(1, 1, 1);
  fx.env.lights[0].direction = unit(0, 0, 1);
  for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn}) {
    fx.m.model = model;
    const Rgb15 c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
    CHECK(std::fabs(f(c.r) - (0.1 + 0.5 + 0.25)) < kTol);
    CHECK(std::fabs(f(c.g) - (0.15 + 0.25 + 0.25)) < kTol);
    CHECK(std::fabs(f(c.b) - (0.2 + 0.125 + 0.25)) < kTol);
  }
}

TEST_CASE("60 degree light: diffuse cos, Phong specular (R.V)^n") {
  Fixture fx;
  fx.env.light_count = 1;
  fx.env.lights[0].type = LightType::directional;
  fx.env.lights[0].intensity = rgb(1, 1, 1);
  fx.env.lights[0].direction = unit(std::sqrt(3.0) / 2, 0, 0.5);  // N.L = 0.5
  // R = 2 (N.L) N - L = (-sqrt3/2, 0, 0.5); V = z: R.V = 0.5; 0.5^20 ~ 1e-6
  const Rgb15 c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(std::fabs(f(c.r) - (0.1 + 0.25 + 0.25 * std::pow(0.5, 20))) < kTol);
  // Blinn: H = normalize(L + V), N.H = cos(30 deg)
  fx.m.model = SpecularModel::blinn;
  const Rgb15 b = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(std::fabs(f(b.r) - (0.1 + 0.25 + 0.25 * std::pow(std::cos(M_PI / 6), 20))) < kTol);
}

TEST_CASE("back-facing light contributes nothing, not even specular") {
  Fixture fx;
  fx.env.light_count = 1;
  fx.env.lights[0].type = LightType::directional;
  fx.env.lights[0].intensity = rgb(1, 1, 1);
  fx.env.lights[0].direction = unit(0, 0, -1);
  fx.env.view_dir = unit(0, 0, -1);  // R.V would be 1
  const Rgb15 c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(std::fabs(f(c.r) - 0.1) < kTol);
}

TEST_CASE("output is clamped to [0, 1]") {
  Fixture fx;
  fx.env.light_count = 8;
  for (auto& l : fx.env.lights) {
    l.type = LightType::directional;
    l.intensity = rgb(50, 50, 50);
    l.direction = unit(0, 0, 1);
  }
  const Rgb15 c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(c.r == 32768);
  CHECK(c.g == 32768);
  fx.m.ie = rgb(-5, -5, -5);  // negative emission: clamps at 0
  fx.env.light_count = 0;
  const Rgb15 z = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(z.r == 0);
  fx.env.light_count = 200;  // more than kMaxLights: clamped to 8, no overrun
  (void)shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
}

TEST_CASE("point light: Wylie 1/d and 1/d^2 attenuation") {
  Fixture fx;
  fx.m.ks = rgb(0, 0, 0);
  fx.env.ambient = rgb(0, 0, 0);
  fx.env.light_count = 1;
  Light& l = fx.env.lights[0];
  l.type = LightType::point;
  l.intensity = rgb(1, 1, 1);
  l.position = pos(0, 0, 3);
  l.kc = q(0);
  l.kl = q(1);
  l.kq = q(0);
  // point at z = -1: d = 4, N.L = 1, att = 1/4
  Rgb15 c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(std::fabs(f(c.r) - 0.5 / 4) < kTol);
  l.kl = q(0);
  l.kq = q(1);
  c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(std::fabs(f(c.r) - 0.5 / 16) < kTol);
  l.kq = q(0);  // all zero: no attenuation
  c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(std::fabs(f(c.r) - 0.5) < kTol);
  l.position = pos(0, 0, -1);  // the light on the point: no direction, no light
  c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(c.r == 0);
}

TEST_CASE("spot light: inside, outside the cone, exponent") {
  Fixture fx;
  fx.m.ks = rgb(0, 0, 0);
  fx.env.ambient = rgb(0, 0, 0);
  fx.env.light_count = 1;
  Light& l = fx.env.lights[0];
  l.type = LightType::spot;
  l.intensity = rgb(1, 1, 1);
  l.position = pos(0, 0, 3);
  l.kc = q(1);
  l.direction = unit(0, 0, -1);
  l.spot_cos_cutoff = to_fixed_sat<Q2_30>(std::cos(0.3));
  l.spot_exponent = 4;
  // on the axis: spot factor 1
  Rgb15 c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(std::fabs(f(c.r) - 0.5) < kTol);
  // axis tilted by 0.2 rad: -L.D = cos(0.2), factor cos(0.2)^4
  l.direction = unit(std::sin(0.2), 0, -std::cos(0.2));
  c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(std::fabs(f(c.r) - 0.5 * std::pow(std::cos(0.2), 4)) < kTol);
  // tilted by 0.4 rad: outside the 0.3 rad cone
  l.direction = unit(std::sin(0.4), 0, -std::cos(0.4));
  c = shade(fx.m, fx.env, unit(0, 0, 1), pos(0, 0, -1));
  CHECK(c.r == 0);
}

TEST_CASE("local viewer uses V = normalize(-P)") {
  Fixture fx;
  fx.m.kd = rgb(0, 0, 0);
  fx.m.ka = rgb(0, 0, 0);
  fx.m.ks = rgb(1, 1, 1);
  fx.env.light_count = 1;
  fx.env.lights[0].type = LightType::directional;
  fx.env.lights[0].intensity = rgb(1, 1, 1);
  fx.env.lights[0].direction = unit(1, 0, 1);  // R = (-1, 0, 1)/sqrt2 for N = z
  fx.env.viewer = Viewer::local;
  // P on the reflected ray: V = -P/|P| = R, so R.V = 1
  Rgb15 c = shade(fx.m, fx.env, unit(0, 0, 1), pos(2, 0, -2));
  CHECK(std::fabs(f(c.r) - 1.0) < kTol);
  CHECK(view_vector(fx.env, pos(0, 0, 0)).z.raw == (1 << 30));  // defined at the eye
  fx.env.viewer = Viewer::infinite;  // V = z: R.V = 1/sqrt2
  c = shade(fx.m, fx.env, unit(0, 0, 1), pos(2, 0, -2));
  CHECK(std::fabs(f(c.r) - std::pow(std::sqrt(0.5), 20)) < kTol);
}

TEST_CASE("Blinn with L = -V has no half vector: specular 0, no garbage") {
  Fixture fx;
  fx.m.model = SpecularModel::blinn;
  fx.m.ks = rgb(1, 1, 1);
  fx.env.light_count = 1;
  fx.env.lights[0].type = LightType::directional;
  fx.env.lights[0].intensity = rgb(1, 1, 1);
  fx.env.lights[0].direction = unit(0, 0, -1);
  const Rgb15 c = shade(fx.m, fx.env, unit(0, 0.6, -0.8), pos(0, 0, -1));
  CHECK(std::fabs(f(c.r) - (0.1 + 0.5 * 0.8)) < kTol);
}

TEST_CASE("fast path agrees with the general path and refuses what it cannot do") {
  Fixture fx;
  fx.env.light_count = 2;
  fx.env.lights[0] = Light{};
  fx.env.lights[0].type = LightType::directional;
  fx.env.lights[0].intensity = rgb(0.7, 0.6, 0.5);
  fx.env.lights[0].direction = unit(0.3, 0.4, 0.8);
  fx.env.lights[1] = fx.env.lights[0];
  fx.env.lights[1].direction = unit(-0.5, 0.1, 0.6);
  for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn}) {
    fx.m.model = model;
    FastShading fs{};
    REQUIRE(make_fast_shading(fx.m, fx.env, fs));
    for (double a = -1.2; a <= 1.2; a += 0.05) {
      const Vec3<Q2_30> n = unit(std::sin(a), 0.2, std::cos(a));
      const Rgb15 g = shade(fx.m, fx.env, n, pos(0, 0, -1));
      const Rgb15 s = shade_fast(fs, n);
      REQUIRE(std::fabs(f(g.r) - f(s.r)) < 0.1 / 255);
      REQUIRE(std::fabs(f(g.g) - f(s.g)) < 0.1 / 255);
      REQUIRE(std::fabs(f(g.b) - f(s.b)) < 0.1 / 255);
    }
  }
  FastShading fs{};
  LightingEnv local = fx.env;
  local.viewer = Viewer::local;
  CHECK_FALSE(make_fast_shading(fx.m, local, fs));
  LightingEnv point = fx.env;
  point.lights[1].type = LightType::point;
  CHECK_FALSE(make_fast_shading(fx.m, point, fs));
  Material no_table = fx.m;
  no_table.spec = nullptr;
  CHECK_FALSE(make_fast_shading(no_table, fx.env, fs));
  LightingEnv bright = fx.env;
  bright.lights[0].intensity = rgb(20, 20, 20);
  CHECK_FALSE(make_fast_shading(fx.m, bright, fs));
}

TEST_CASE("phong_u_q30: 1 - R.V from the three dots") {
  // N.L = 0.5, N.V = 1, L.V = 0.5: R.V = 2*0.5*1 - 0.5 = 0.5 -> u = 0.5
  CHECK(phong_u_q30(1 << 29, 1 << 30, 1 << 29) == (1 << 29));
  CHECK(phong_u_q30(1 << 30, 1 << 30, 1 << 30) == 0);  // R = V
}

TEST_CASE("fast path from an unnormalised normal (the span loop's composition)") {
  Fixture fx;
  fx.env.light_count = 2;
  fx.env.lights[0] = Light{};
  fx.env.lights[0].type = LightType::directional;
  fx.env.lights[0].intensity = rgb(0.7, 0.6, 0.5);
  fx.env.lights[0].direction = unit(0.3, 0.4, 0.8);
  fx.env.lights[1] = fx.env.lights[0];
  fx.env.lights[1].direction = unit(-0.5, 0.1, 0.6);
  for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn}) {
    fx.m.model = model;
    FastShading fs{};
    REQUIRE(make_fast_shading(fx.m, fx.env, fs));
    for (int i = 0; i < 400; ++i) {
      // An interpolated normal of length 0.6 .. 1.4 in Q2.30 (what a span loop would carry).
      const double a = -1.1 + i * 0.0055, len = 0.6 + (i % 9) * 0.1;
      const Vec3<Q2_30> unit_n = unit(std::sin(a), 0.15, std::cos(a));
      Vec3<Q2_30> raw{};
      to_fixed(std::sin(a) * len, 0.15 * len, std::cos(a) * len, raw);
      const int64_t len2 = dot_wide(raw, raw);  // Q60
      const ScaleFactor r = rsqrt_q(static_cast<uint64_t>(len2), 60);
      FastAccum acc = fast_begin(fs);
      const int32_t nv = shift_round_sat32(dot_wide(raw, fs.v), 30);
      for (int k = 0; k < fs.count; ++k) {
        const FastLight& l = fs.light[k];
        const int32_t nl = mul_scale(shift_round_sat32(dot_wide(raw, l.l), 30), 30, r, 30);
        if (nl <= 0) continue;
        const int32_t u = model == SpecularModel::blinn
                              ? (1 << 30) - mul_scale(shift_round_sat32(dot_wide(raw, l.h), 30), 30, r, 30)
                              : phong_u_q30(nl, mul_scale(nv, 30, r, 30), l.lv_q30);
        fast_add(acc, l, nl, fs.spec->lookup(u));
      }
      const Rgb15 got = fast_finish(acc);
      const Rgb15 want = shade(fx.m, fx.env, unit_n, pos(0, 0, -1));
      REQUIRE(std::fabs(f(got.r) - f(want.r)) < 0.1 / 255);
      REQUIRE(std::fabs(f(got.g) - f(want.g)) < 0.1 / 255);
      REQUIRE(std::fabs(f(got.b) - f(want.b)) < 0.1 / 255);
    }
  }
}
