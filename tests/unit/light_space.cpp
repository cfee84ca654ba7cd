// Unit tests for fixel/light_space.hpp: world-space lights moved into eye space (against double,
// within the header's bounds), and the renderer's hook: a scene with world lights renders the
// same frame as the scene with those lights moved by hand, and close to a double conversion.
#include "fixel/light_space.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "fixel/transform.hpp"
#include "fixel_catch.hpp"
#include "torus_scene.hpp"

using namespace fixel;

namespace {
double v16(Q16_16 v) { return std::ldexp(static_cast<double>(v.raw), -16); }
double v30(Q2_30 v) { return std::ldexp(static_cast<double>(v.raw), -30); }
Q16_16 q16(double v) { return Q16_16::from_raw(static_cast<int32_t>(std::lround(std::ldexp(v, 16)))); }
Q2_30 q30(double v) { return Q2_30::from_raw(static_cast<int32_t>(std::lround(std::ldexp(v, 30)))); }
Vec3<Q16_16> p16(double x, double y, double z) { return {q16(x), q16(y), q16(z)}; }
RgbQ16 grey(double v) { return {q16(v), q16(v), q16(v)}; }

// The view's linear part times d (double), normalised; and the view applied to a point.
std::array<double, 3> dir_ref(const Mat4<Q16_16>& m, Vec3<Q2_30> d) {
  std::array<double, 3> r{};
  const double dv[3] = {v30(d.x), v30(d.y), v30(d.z)};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i] += v16(m.m[i][j]) * dv[j];
  const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  for (double& x : r) x /= l;
  return r;
}
std::array<double, 3> pos_ref(const Mat4<Q16_16>& m, Vec3<Q16_16> p) {
  std::array<double, 3> r{};
  const double pv[3] = {v16(p.x), v16(p.y), v16(p.z)};
  for (int i = 0; i < 3; ++i) {
    r[i] = v16(m.m[i][3]);
    for (int j = 0; j < 3; ++j) r[i] += v16(m.m[i][j]) * pv[j];
  }
  return r;
}
}  // namespace

TEST_CASE("light_to_eye: direction within 2^-24, position within 2^-17 of double; eye lights untouched") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-20, 20), d(-1, 1);
  double worst_d = 0, worst_p = 0;
  for (int n = 0; n < 10000; ++n) {
    const Mat4<Q16_16> view = look_at(p16(u(rng), u(rng), u(rng) + 50), p16(u(rng), u(rng), u(rng)), p16(0, 1, 0));
    const Light spot = Light::spot(grey(1), p16(u(rng), u(rng), u(rng)), p16(d(rng), d(rng), d(rng) + 2),
                                   q30(0.9), 4, LightSpace::world);
    const Light e = light_to_eye(spot, view);
    REQUIRE(e.space == LightSpace::eye);
    const auto wd = dir_ref(view, spot.direction);
    const auto wp = pos_ref(view, spot.position);
    const double gd[3] = {v30(e.direction.x), v30(e.direction.y), v30(e.direction.z)};
    const double gp[3] = {v16(e.position.x), v16(e.position.y), v16(e.position.z)};
    for (int i = 0; i < 3; ++i) {
      worst_d = std::fmax(worst_d, std::fabs(gd[i] - wd[i]));
      worst_p = std::fmax(worst_p, std::fabs(gp[i] - wp[i]));
    }
    // What a light keeps: the rest of its fields; a directional light's position, a point
    // light's direction; an eye-space light entirely.
    REQUIRE((e.intensity.r == spot.intensity.r && e.spot_cos_cutoff == spot.spot_cos_cutoff && e.spot_exponent == 4));
    Light pt = Light::point(grey(1), spot.position, LightSpace::world);
    pt.direction = spot.direction;
    REQUIRE(light_to_eye(pt, view).direction == spot.direction);
    Light dl = Light::directional(grey(1), p16(1, 2, 3), LightSpace::world);
    dl.position = spot.position;
    REQUIRE(light_to_eye(dl, view).position == spot.position);
    Light eye_spot = spot;
    eye_spot.space = LightSpace::eye;
    const Light same = light_to_eye(eye_spot, view);
    REQUIRE((same.direction == spot.direction && same.position == spot.position));
  }
  std::printf("light_to_eye: direction max |err| %.3g = 2^%.2f, position %.3g = 2^%.2f\n", worst_d,
              std::log2(worst_d), worst_p, std::log2(worst_p));
  CHECK(worst_d <= std::ldexp(1.0, -24));
  CHECK(worst_p <= std::ldexp(1.0, -17));
}

TEST_CASE("lights_to_eye, has_world_lights: only the first light_count lights count") {
  LightingEnv env = LightingEnv::with_ambient(grey(0.1));
  CHECK_FALSE(has_world_lights(env));
  env.lights[3] = Light::directional(grey(1), p16(0, 0, 1), LightSpace::world);  // beyond light_count
  CHECK_FALSE(has_world_lights(env));
  REQUIRE(env.add(Light::directional(grey(1), p16(0, 0, 1))));
  CHECK_FALSE(has_world_lights(env));
  CHECK(first_world_light(env) == -1);
  REQUIRE(env.add(Light::point(grey(1), p16(1, 2, 3), LightSpace::world)));
  CHECK(has_world_lights(env));
  CHECK(first_world_light(env) == 1);
  const LightingEnv e = lights_to_eye(env, translation(p16(0, 0, -5)));
  CHECK_FALSE(has_world_lights(e));
  CHECK(e.lights[1].position == p16(1, 2, -2));
  CHECK(e.lights[0].direction == env.lights[0].direction);
  CHECK((e.ambient.r == env.ambient.r && e.light_count == 2 && e.view_dir == env.view_dir));
}

namespace {
// A torus seen from above and aside, lit by a world-space sun and point light and an eye-space
// headlight, Phong shaded; `lights` picks how the first two are given.
struct WorldLitScene : rtest::TorusScene {
  Light sun = Light::directional(grey(0.8), p16(-1, 2, 1), LightSpace::world);
  Light lamp = Light::point(grey(0.9), p16(2, 1.5, 2), LightSpace::world).with_attenuation(q16(1), q16(0.1), q16(0));
  Light head = Light::directional(grey(0.2), p16(0, 0, 1));
  explicit WorldLitScene(Shading shading) : TorusScene(32, 0.4, shading, {q16(0.7), q16(0.4), q16(0.2)}, 24u << 16) {
    obj.model = compose(rotation_x(Turn::degrees(20)), scaling(q16(mesh->scale)));
    scene.camera = perspective(look_at(p16(1.5, 2.5, 3), p16(0, 0, 0), p16(0, 1, 0)), Turn::degrees(50), 48,
                               q16(0.1), q16(50));
    scene.lighting = LightingEnv::with_ambient(grey(0.3));
    scene.lighting.add(sun);
    scene.lighting.add(lamp);
    scene.lighting.add(head);
  }
};
}  // namespace

TEST_CASE("renderer: world lights give the frame of the same lights moved by hand, close to double") {
  const RenderTarget t{64, 48, PixelFormat::rgb888};
  for (Shading sh : {Shading::flat, Shading::gouraud, Shading::phong}) {
    WorldLitScene w(sh);
    const rtest::Frame world = rtest::render(w.scene, t);
    REQUIRE(world.ok);
    REQUIRE(world.stats.pixels_covered > 500);

    Scene by_hand = w.scene;
    by_hand.lighting = lights_to_eye(w.scene.lighting, w.scene.camera.view);
    const rtest::Frame hand = rtest::render(by_hand, t);
    CHECK(hand.pixels == world.pixels);
    CHECK(hand.stats.pixels_shaded == world.stats.pixels_shaded);

    // The same light values taken as eye-space light a different picture: the hook moved them.
    Scene as_eye = w.scene;
    for (int i = 0; i < 2; ++i) as_eye.lighting.lights[i].space = LightSpace::eye;
    CHECK(rtest::render(as_eye, t).pixels != world.pixels);

    // The lights moved in double and rounded once: at most 1 level off anywhere.
    Scene dbl = w.scene;
    for (int i = 0; i < 2; ++i) {
      Light& l = dbl.lighting.lights[i];
      const auto d = dir_ref(w.scene.camera.view, l.direction);
      const auto p = pos_ref(w.scene.camera.view, l.position);
      if (l.type == LightType::directional) l.direction = {q30(d[0]), q30(d[1]), q30(d[2])};
      else l.position = p16(p[0], p[1], p[2]);
      l.space = LightSpace::eye;
    }
    const rtest::Frame ref = rtest::render(dbl, t);
    int worst = 0;
    for (size_t i = 0; i < ref.pixels.size(); ++i) worst = std::max(worst, std::abs(ref.pixels[i] - world.pixels[i]));
    INFO("shading " << static_cast<int>(sh));
    CHECK(worst <= 1);
  }
}
