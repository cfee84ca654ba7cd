// Microbenchmarks of one lighting evaluation: the fixed-point core (general shade(), the fast
// path, the specular lookup, rsqrt) against the double reference, in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "fixel/lighting.hpp"
#include "fixel/lighting_fast.hpp"
#include "model/fixed_convert.hpp"
#include "reference/lighting_ref.hpp"
#include "src/accuracy.hpp"

namespace {

using namespace fixel;

struct Scene {
  SpecTable table{};
  Material m{};
  LightingEnv env{};
  std::vector<Vec3<Q2_30>> normals;
  std::vector<ref::V3> normals_ref;
  ref::RefMaterial rm;
  ref::RefEnv renv;

  Scene(SpecularModel model, LightType type, int lights) {
    build_spec_table(32u << 16, table);
    auto q = [](double v) { return to_fixed_sat<Q16_16>(v); };
    m.ka = {q(0.1), q(0.1), q(0.1)};
    m.kd = {q(0.7), q(0.5), q(0.3)};
    m.ks = {q(0.5), q(0.5), q(0.5)};
    m.shininess_q16 = 32u << 16;
    m.model = model;
    m.spec = &table;
    env.ambient = {q(0.2), q(0.2), q(0.2)};
    env.viewer = Viewer::infinite;
    to_fixed(0, 0, 1, env.view_dir);
    env.light_count = static_cast<uint8_t>(lights);
    for (int i = 0; i < lights; ++i) {
      Light& l = env.lights[i];
      l.type = type;
      l.intensity = {q(0.8 / lights), q(0.8 / lights), q(0.8 / lights)};
      const double a = 0.3 + i;
      to_fixed(0.5 * std::cos(a), 0.5 * std::sin(a), 0.7071, l.direction);
      to_fixed(3 * std::cos(a), 3 * std::sin(a), 2, l.position);
      l.kc = q(1);
      l.kl = q(0.05);
      l.kq = q(0.01);
    }
    // A hemisphere of normals, as a sphere's visible pixels would give.
    for (int i = 0; i < 1024; ++i) {
      const double t = 1.3 * (i % 32) / 32.0 - 0.65, p = 1.3 * (i / 32) / 32.0 - 0.65;
      const double x = std::sin(t), y = std::sin(p), z = std::sqrt(std::max(0.0, 1 - x * x - y * y));
      Vec3<Q2_30> n{};
      to_fixed(x, y, z, n);
      normals.push_back(n);
      normals_ref.push_back(host::to_ref(n));
    }
    rm = host::to_ref(m);
    renv = host::to_ref(env);
  }
};

void BM_shade_fixed(benchmark::State& st, SpecularModel model, LightType type, int lights) {
  Scene s(model, type, lights);
  Vec3<Q16_16> p{};
  to_fixed(0, 0, -5, p);
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(shade(s.m, s.env, s.normals[i++ & 1023], p));
  }
}

void BM_shade_reference(benchmark::State& st, SpecularModel model, LightType type, int lights) {
  Scene s(model, type, lights);
  const ref::V3 p{0, 0, -5};
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(ref::shade_ref(s.rm, s.renv, s.normals_ref[i++ & 1023], p));
  }
}

void BM_shade_fast(benchmark::State& st, SpecularModel model, int lights) {
  Scene s(model, LightType::directional, lights);
  FastShading fs{};
  if (!make_fast_shading(s.m, s.env, fs)) {
    st.SkipWithError("fast path refused the scene");
    return;
  }
  size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(shade_fast(fs, s.normals[i++ & 1023]));
}

void BM_spec_lookup(benchmark::State& st) {
  SpecTable t{};
  build_spec_table(500u << 16, t);
  int32_t u = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(t.lookup(u));
    u = (u + 7919) & ((1 << 22) - 1);
  }
}

void BM_spec_pow_reference(benchmark::State& st) {
  double x = 0.999;
  for (auto _ : st) {
    benchmark::DoNotOptimize(std::pow(x, 500.0));
    x = x > 0.99 ? x - 1e-6 : 0.999;
  }
}

void BM_rsqrt(benchmark::State& st) {
  uint32_t x = 0x40000000u;
  for (auto _ : st) {
    benchmark::DoNotOptimize(rsqrt_q(x, 30));
    x += 0x9E3779B9u;
    x |= 1;
  }
}

void BM_build_spec_table(benchmark::State& st) {
  SpecTable t{};
  uint32_t n = 1u << 16;
  for (auto _ : st) {
    build_spec_table(n, t);
    benchmark::DoNotOptimize(t);
    n = n >= (2000u << 16) ? (1u << 16) : n + (37u << 16);
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_shade_fixed, phong_dir1, SpecularModel::phong, LightType::directional, 1);
BENCHMARK_CAPTURE(BM_shade_reference, phong_dir1, SpecularModel::phong, LightType::directional, 1);
BENCHMARK_CAPTURE(BM_shade_fast, phong_dir1, SpecularModel::phong, 1);
BENCHMARK_CAPTURE(BM_shade_fixed, blinn_dir1, SpecularModel::blinn, LightType::directional, 1);
BENCHMARK_CAPTURE(BM_shade_reference, blinn_dir1, SpecularModel::blinn, LightType::directional, 1);
BENCHMARK_CAPTURE(BM_shade_fast, blinn_dir1, SpecularModel::blinn, 1);
BENCHMARK_CAPTURE(BM_shade_fixed, phong_point1, SpecularModel::phong, LightType::point, 1);
BENCHMARK_CAPTURE(BM_shade_reference, phong_point1, SpecularModel::phong, LightType::point, 1);
BENCHMARK_CAPTURE(BM_shade_fixed, blinn_point4, SpecularModel::blinn, LightType::point, 4);
BENCHMARK_CAPTURE(BM_shade_reference, blinn_point4, SpecularModel::blinn, LightType::point, 4);
BENCHMARK_CAPTURE(BM_shade_fixed, phong_dir8, SpecularModel::phong, LightType::directional, 8);
BENCHMARK_CAPTURE(BM_shade_reference, phong_dir8, SpecularModel::phong, LightType::directional, 8);
BENCHMARK_CAPTURE(BM_shade_fast, phong_dir8, SpecularModel::phong, 8);
BENCHMARK(BM_spec_lookup);
BENCHMARK(BM_spec_pow_reference);
BENCHMARK(BM_rsqrt);
BENCHMARK(BM_build_spec_table);
