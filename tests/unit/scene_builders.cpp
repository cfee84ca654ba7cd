// Unit tests for the named builders of lighting.hpp: Material::phong / blinn / phong_exact /
// with_emission, Light::directional / point / spot / with_attenuation, LightingEnv::with_ambient
// and add. Each value is given once; the exponent comes from the table.
#include <cmath>

#include "fixel/lighting.hpp"
#include "fixel/turn.hpp"
#include "fixel_catch.hpp"

using namespace fixel;

namespace {
constexpr Q16_16 q16(int32_t per_mille) { return Q16_16::ratio(per_mille, 1000); }
constexpr RgbQ16 grey(int32_t per_mille) { return {q16(per_mille), q16(per_mille), q16(per_mille)}; }
double len(Vec3<Q2_30> v) {
  const double x = std::ldexp(v.x.raw, -30), y = std::ldexp(v.y.raw, -30), z = std::ldexp(v.z.raw, -30);
  return std::sqrt(x * x + y * y + z * z);
}
constexpr SpecTable kTable = make_spec_table(40u << 16);
// Built at compile time: the builders are constexpr, so a material can sit in flash.
constexpr Material kPhong = Material::phong(grey(100), grey(700), grey(300), kTable);
}  // namespace

TEST_CASE("Material builders: the exponent and the table agree, each value given once") {
  STATIC_REQUIRE(kPhong.shininess_q16 == (40u << 16));
  CHECK(kPhong.spec == &kTable);
  CHECK(kPhong.model == SpecularModel::phong);
  CHECK((kPhong.ka.r == q16(100) && kPhong.kd.g == q16(700) && kPhong.ks.b == q16(300)));
  CHECK((kPhong.ie.r.raw == 0 && kPhong.ie.g.raw == 0 && kPhong.ie.b.raw == 0));
  const Material b = Material::blinn(grey(0), grey(500), grey(500), kTable).with_emission(grey(250));
  CHECK((b.model == SpecularModel::blinn && b.shininess_q16 == kTable.n_q16 && b.ie.g == q16(250)));
  const Material x = Material::phong_exact(grey(0), grey(500), grey(500), 3u << 15);
  CHECK((x.spec == nullptr && x.shininess_q16 == (3u << 15)));
  // The aggregate form still compiles and means the same.
  const Material agg{grey(100), grey(700), grey(300), {}, 40u << 16, SpecularModel::phong, &kTable};
  CHECK((agg.shininess_q16 == kPhong.shininess_q16 && agg.spec == kPhong.spec && agg.kd.r == kPhong.kd.r));
}

TEST_CASE("Light builders: directions normalised, eye space by default, attenuation added once") {
  const Light d = Light::directional(grey(1000), {q16(-1000), q16(1000), q16(2000)});
  CHECK(d.type == LightType::directional);
  CHECK(d.space == LightSpace::eye);
  CHECK(std::fabs(len(d.direction) - 1) < 1e-8);
  CHECK(std::fabs(std::ldexp(d.direction.z.raw, -30) - 2 / std::sqrt(6.0)) < 1e-8);
  const Light p = Light::point(grey(500), {q16(1000), q16(0), q16(-3000)}, LightSpace::world)
                      .with_attenuation(q16(1000), q16(200), q16(50));
  CHECK((p.type == LightType::point && p.space == LightSpace::world && p.position.z == q16(-3000)));
  CHECK((p.kc == q16(1000) && p.kl == q16(200) && p.kq == q16(50)));
  const Q2_30 cut = cos_turn(Turn::degrees(20));
  const Light s = Light::spot(grey(1000), {q16(0), q16(2000), q16(0)}, {q16(0), q16(-3000), q16(0)}, cut, 8);
  CHECK((s.type == LightType::spot && s.spot_cos_cutoff == cut && s.spot_exponent == 8));
  CHECK(s.direction.y == Q2_30::from_raw(-(1 << 30)));
  CHECK((s.kc.raw == 0 && s.kl.raw == 0 && s.kq.raw == 0));
}

TEST_CASE("LightingEnv: with_ambient is the infinite viewer toward +Z; add stops at kMaxLights") {
  LightingEnv env = LightingEnv::with_ambient(grey(200));
  CHECK((env.ambient.r == q16(200) && env.light_count == 0 && env.viewer == Viewer::infinite));
  CHECK(env.view_dir == Vec3<Q2_30>{Q2_30::zero(), Q2_30::zero(), Q2_30::one()});
  for (int i = 0; i < kMaxLights; ++i) REQUIRE(env.add(Light::point(grey(100), {q16(i), q16(0), q16(0)})));
  CHECK_FALSE(env.add(Light::point(grey(100), {})));
  CHECK(env.light_count == kMaxLights);
  CHECK(env.lights[kMaxLights - 1].position.x == q16(kMaxLights - 1));
}
