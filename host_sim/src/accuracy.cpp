// Accuracy measurements of the fixed-point lighting against the double reference.
#include "src/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <ostream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fixel/color.hpp"
#include "fixel/spec_table.hpp"
#include "model/fixed_convert.hpp"

namespace fixel::host {

// ---- conversions ----------------------------------------------------------------------------

ref::V3 to_ref(Vec3<Q2_30> v) { return {to_double(v.x), to_double(v.y), to_double(v.z)}; }
ref::V3 to_ref(Vec3<Q16_16> v) { return {to_double(v.x), to_double(v.y), to_double(v.z)}; }
static ref::RefRgb rgb_ref(const RgbQ16& c) { return {to_double(c.r), to_double(c.g), to_double(c.b)}; }

ref::RefMaterial to_ref(const Material& m) {
  ref::RefMaterial r;
  r.ka = rgb_ref(m.ka);
  r.kd = rgb_ref(m.kd);
  r.ks = rgb_ref(m.ks);
  r.ie = rgb_ref(m.ie);
  uint32_t n = m.shininess_q16;
  n = std::clamp(n, SpecTable::kMinExponentQ16, SpecTable::kMaxExponentQ16);
  r.n = n / 65536.0;
  r.model = m.model == SpecularModel::phong ? ref::RefSpecular::phong : ref::RefSpecular::blinn;
  return r;
}

ref::RefEnv to_ref(const LightingEnv& env) {
  ref::RefEnv r;
  r.ambient = rgb_ref(env.ambient);
  r.local_viewer = env.viewer == Viewer::local;
  r.view_dir = to_ref(env.view_dir);
  const int count = std::min<int>(env.light_count, kMaxLights);
  for (int i = 0; i < count; ++i) {
    const Light& l = env.lights[i];
    ref::RefLight o;
    o.type = l.type == LightType::directional ? ref::RefLightType::directional
             : l.type == LightType::point     ? ref::RefLightType::point
                                              : ref::RefLightType::spot;
    o.ip = rgb_ref(l.intensity);
    o.direction = to_ref(l.direction);
    o.position = to_ref(l.position);
    o.kc = std::max(0.0, to_double(l.kc));
    o.kl = std::max(0.0, to_double(l.kl));
    o.kq = std::max(0.0, to_double(l.kq));
    o.cos_cutoff = to_double(l.spot_cos_cutoff);
    o.spot_exponent = std::min<int>(l.spot_exponent, 128);
    r.lights.push_back(o);
  }
  return r;
}

namespace {

// ---- deterministic random numbers (independent of the standard library's distributions) --
struct Rng {
  std::mt19937_64 g;
  explicit Rng(uint64_t seed) : g(seed) {}
  double uniform() { return static_cast<double>(g() >> 11) * 0x1.0p-53; }  // [0, 1)
  double range(double a, double b) { return a + (b - a) * uniform(); }
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(g() % n); }
  ref::V3 unit() {
    for (;;) {
      const double x = range(-1, 1), y = range(-1, 1), z = range(-1, 1);
      const double l2 = x * x + y * y + z * z;
      if (l2 > 1e-6 && l2 <= 1) {
        const double l = std::sqrt(l2);
        return {x / l, y / l, z / l};
      }
    }
  }
};

Vec3<Q2_30> q30(const ref::V3& v) {
  Vec3<Q2_30> o{};
  to_fixed(v[0], v[1], v[2], o);
  return o;
}
Vec3<Q16_16> q16(const ref::V3& v) {
  Vec3<Q16_16> o{};
  to_fixed(v[0], v[1], v[2], o);
  return o;
}
Q16_16 s16(double v) { return to_fixed_sat<Q16_16>(v); }
RgbQ16 rgb16(double r, double g, double b) { return {s16(r), s16(g), s16(b)}; }
uint32_t n_to_q16(double n) { return static_cast<uint32_t>(std::llround(n * 65536.0)); }

// Tables are shared by exponent (building one costs ~0.1 ms).
class TableCache {
 public:
  const SpecTable* get(uint32_t n_q16) {
    auto it = tables_.find(n_q16);
    if (it != tables_.end()) return it->second.get();
    auto t = std::make_unique<SpecTable>();
    build_spec_table(n_q16, *t);
    return tables_.emplace(n_q16, std::move(t)).first->second.get();
  }

 private:
  std::map<uint32_t, std::unique_ptr<SpecTable>> tables_;
};

double channel_err(const Rgb15& got, const ref::RefRgb& want, int& worst_channel) {
  const double g[3] = {got.r / 32768.0, got.g / 32768.0, got.b / 32768.0};
  double e = 0;
  for (int c = 0; c < 3; ++c) {
    const double d = std::fabs(g[c] - want[c]) * 255.0;
    if (d > e) {
      e = d;
      worst_channel = c;
    }
  }
  return e;
}

std::string describe(const Material& m, const LightingEnv& env, Vec3<Q2_30> n, Vec3<Q16_16> p,
                     const Rgb15& got, const ref::RefRgb& want) {
  std::ostringstream os;
  os << std::setprecision(9) << "n=" << m.shininess_q16 / 65536.0
     << (m.model == SpecularModel::phong ? " phong" : " blinn") << " lights=" << int(env.light_count)
     << (env.viewer == Viewer::local ? " local" : " infinite") << " N=(" << to_double(n.x) << ","
     << to_double(n.y) << "," << to_double(n.z) << ") P=(" << to_double(p.x) << "," << to_double(p.y)
     << "," << to_double(p.z) << ") got=(" << got.r / 32768.0 << "," << got.g / 32768.0 << ","
     << got.b / 32768.0 << ") want=(" << want[0] << "," << want[1] << "," << want[2] << ")";
  for (int i = 0; i < env.light_count; ++i) {
    const Light& l = env.lights[i];
    os << " [L" << i << " type=" << int(l.type) << " dir=(" << to_double(l.direction.x) << ","
       << to_double(l.direction.y) << "," << to_double(l.direction.z) << ") pos=(" << to_double(l.position.x)
       << "," << to_double(l.position.y) << "," << to_double(l.position.z) << ") k=" << to_double(l.kc) << ","
       << to_double(l.kl) << "," << to_double(l.kq) << " cut=" << to_double(l.spot_cos_cutoff)
       << " e=" << int(l.spot_exponent) << "]";
  }
  return os.str();
}

struct Accumulator {
  LightingErr r;
  double sum = 0;
  void add(double e, const Material& m, const LightingEnv& env, Vec3<Q2_30> n, Vec3<Q16_16> p,
           const Rgb15& got, const ref::RefRgb& want) {
    ++r.samples;
    sum += e;
    if (e > r.max_err_lsb || r.samples == 1) {
      r.max_err_lsb = e;
      r.worst = describe(m, env, n, p, got, want);
    }
  }
  LightingErr done() {
    r.mean_err_lsb = r.samples ? sum / static_cast<double>(r.samples) : 0;
    return r;
  }
};

// One fixed-vs-reference evaluation.
double compare_one(const Material& m, const LightingEnv& env, Vec3<Q2_30> n, Vec3<Q16_16> p,
                   Accumulator& acc) {
  const Rgb15 got = shade(m, env, n, p);
  const ref::RefMaterial rm = to_ref(m);
  const ref::RefEnv re = to_ref(env);
  // The reference gets exactly the same inputs; its V is its own (double) view vector.
  const ref::RefRgb want = ref::shade_ref(rm, re, to_ref(n), to_ref(p));
  int ch = 0;
  const double e = channel_err(got, want, ch);
  acc.add(e, m, env, n, p, got, want);
  return e;
}

double random_exponent(Rng& rng) {
  // log-uniform in [1, 2000], with integers and the extremes over-represented
  const uint32_t pick = rng.below(10);
  if (pick == 0) return 2000;
  if (pick == 1) return 1;
  const double n = std::exp(rng.range(0, std::log(2000.0)));
  return pick < 5 ? std::round(n) : n;
}

}  // namespace

// ---- specular tables ------------------------------------------------------------------------

double measure_pow_table(uint32_t n_q16, int dense) {
  SpecTable t{};
  build_spec_table(n_q16, t);
  const double n = t.n_q16 / 65536.0;
  double worst = 0;
  auto check = [&](int32_t u_q30) {
    const double x = 1.0 - u_q30 / 1073741824.0;
    const double want = x > 0 ? std::pow(x, n) : 0.0;
    const double got = t.lookup(u_q30) / 65536.0;
    const double e = std::fabs(got - want) * 255.0;
    worst = std::max(worst, e);
    return got;
  };
  // Every Q16 x from 1 down; once the lookup is 0 it stays 0 (monotonic in u, and u >= the
  // cut-off), and pow(x, n) decreases with x, so the first zero bounds all smaller x.
  for (int32_t xq = 65536; xq >= 0; --xq) {
    if (check((65536 - xq) << 14) == 0.0) break;
  }
  // Dense x in Q30 across the table's range, and the knots and knot midpoints.
  const double ucut = static_cast<double>(t.up_limit) * std::ldexp(1.0, t.sh) / 1073741824.0;
  for (int j = 0; j <= dense; ++j) {
    check(static_cast<int32_t>(std::llround(ucut * j / dense * 1073741824.0)));
  }
  for (int i = 0; i < 2 * SpecTable::kEntries; ++i) {
    const double u = (i / 2.0) * std::ldexp(1.0, t.sh - 6) / t.m;  // knot i/2 in real u
    if (u >= 2.0) break;
    check(static_cast<int32_t>(std::llround(std::min(u, 1.999) * 1073741824.0)));
  }
  return worst;
}

const std::vector<double>& default_fractional_exponents() {
  static const std::vector<double> v = {1.001, 1.01, 1.063, 1.1, 1.2, 1.25, 1.5, 1.75, 1.99, 2.5,
                                        3.3, 4.75, 7.77, 12.5, 33.3, 64.5, 99.9, 127.5, 250.25,
                                        511.75, 999.5, 1500.3, 1999.99};
  return v;
}

PowSweep measure_pow_sweep(int n_max, const std::vector<double>& fractional, int dense) {
  PowSweep s;
  auto one = [&](double n) {
    const uint32_t q = n_to_q16(n);
    const double e = measure_pow_table(q, dense);
    s.by_n.push_back({q / 65536.0, e});
    if (e > s.max_err_lsb) {
      s.max_err_lsb = e;
      s.worst_n = q / 65536.0;
    }
  };
  for (int n = 1; n <= n_max; ++n) one(n);
  for (double n : fractional) one(n);
  return s;
}

// ---- the whole equation ---------------------------------------------------------------------

LightingErr measure_lighting_random(uint64_t samples, uint64_t seed) {
  Rng rng(seed);
  TableCache tables;
  // A pool of exponents (each with its table), re-drawn every 4096 samples.
  std::vector<uint32_t> pool;
  Accumulator acc;
  for (uint64_t s = 0; s < samples; ++s) {
    if (s % 4096 == 0) {
      pool.clear();
      for (int i = 0; i < 8; ++i) pool.push_back(n_to_q16(random_exponent(rng)));
    }
    Material m{};
    m.ka = rgb16(rng.uniform(), rng.uniform(), rng.uniform());
    m.kd = rgb16(rng.uniform(), rng.uniform(), rng.uniform());
    m.ks = rgb16(rng.uniform(), rng.uniform(), rng.uniform());
    m.ie = rng.below(4) == 0 ? rgb16(rng.range(0, 0.2), rng.range(0, 0.2), rng.range(0, 0.2)) : RgbQ16{};
    m.shininess_q16 = pool[rng.below(static_cast<uint32_t>(pool.size()))];
    m.model = rng.below(2) ? SpecularModel::phong : SpecularModel::blinn;
    m.spec = tables.get(m.shininess_q16);

    LightingEnv env{};
    const double dim = rng.range(0.05, 0.3);
    env.ambient = rgb16(rng.range(0, dim), rng.range(0, dim), rng.range(0, dim));
    env.viewer = rng.below(2) ? Viewer::infinite : Viewer::local;
    env.view_dir = rng.below(4) == 0 ? q30(rng.unit()) : q30({0, 0, 1});
    const uint32_t pick = rng.below(16);
    env.light_count = static_cast<uint8_t>(pick < 8 ? 1 : pick < 12 ? 2 : pick < 15 ? 4 : 8);
    const ref::V3 pref{rng.range(-5, 5), rng.range(-5, 5), rng.range(-12, -1)};
    const Vec3<Q16_16> p = q16(pref);
    for (int i = 0; i < env.light_count; ++i) {
      Light& l = env.lights[i];
      const double scale = rng.range(0.2, 1.6) / env.light_count;
      l.intensity = rgb16(rng.uniform() * scale, rng.uniform() * scale, rng.uniform() * scale);
      const uint32_t t = rng.below(10);
      l.type = t < 5 ? LightType::directional : t < 8 ? LightType::point : LightType::spot;
      if (l.type == LightType::directional) {
        l.direction = q30(rng.unit());
      } else {
        const ref::V3 lp{rng.range(-10, 10), rng.range(-10, 10), rng.range(-10, 10)};
        l.position = q16(lp);
        l.kc = s16(rng.range(0.2, 1.5));
        l.kl = s16(rng.below(2) ? rng.range(0, 0.3) : 0.0);
        l.kq = s16(rng.below(2) ? rng.range(0, 0.05) : 0.0);
        if (l.type == LightType::spot) {
          // aim roughly at the point, with some scatter
          ref::V3 d{pref[0] - lp[0], pref[1] - lp[1], pref[2] - lp[2]};
          const ref::V3 j = rng.unit();
          const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
          for (int k = 0; k < 3; ++k) d[k] = d[k] / dl + 0.4 * j[k];
          const double l2 = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
          l.direction = q30({d[0] / l2, d[1] / l2, d[2] / l2});
          l.spot_cos_cutoff = to_fixed_sat<Q2_30>(rng.range(0.0, 0.98));
          l.spot_exponent = static_cast<uint8_t>(rng.below(129));
        }
      }
    }
    // Normals facing the viewer half of the time, anywhere otherwise.
    ref::V3 nd = rng.unit();
    if (rng.below(2) && nd[2] < 0) nd[2] = -nd[2];
    compare_one(m, env, q30(nd), p, acc);
  }
  return acc.done();
}

LightingErr measure_lighting_edges() {
  TableCache tables;
  Accumulator acc;
  const double exps[] = {1, 1.5, 10, 33.3, 128, 500, 1999.99, 2000};
  for (double ne : exps) {
    for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn}) {
      Material m{};
      m.ka = rgb16(0.1, 0.2, 0.3);
      m.kd = rgb16(0.6, 0.5, 0.4);
      m.ks = rgb16(1, 0.8, 0.5);
      m.shininess_q16 = n_to_q16(ne);
      m.model = model;
      m.spec = tables.get(m.shininess_q16);
      LightingEnv env{};
      env.ambient = rgb16(0.1, 0.1, 0.1);
      env.view_dir = q30({0, 0, 1});
      env.light_count = 1;
      Light& l = env.lights[0];
      l.intensity = rgb16(0.9, 0.9, 0.9);
      const Vec3<Q2_30> nz = q30({0, 0, 1});
      const Vec3<Q16_16> origin = q16({0, 0, -5});
      // Directional: grazing, N.L = 0 exactly, back-facing, and R.V / N.H approaching 1.
      for (double nl : {1.0, 0.5, 1e-2, 1e-4, 1e-6, 1e-8, 0.0, -1e-8, -1e-3, -0.5, -1.0}) {
        const double s = std::sqrt(std::max(0.0, 1 - nl * nl));
        l.type = LightType::directional;
        l.direction = q30({s, 0, nl});
        compare_one(m, env, nz, origin, acc);
        l.direction = q30({0, -s, nl});
        compare_one(m, env, q30({0, 0, 1}), origin, acc);
      }
      // x = R.V (Phong) or N.H (Blinn) = 1 - eps for the specular peak.
      for (double eps : {0.0, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1}) {
        const double x = 1 - eps;
        if (model == SpecularModel::phong) {
          // N = V = z, L at angle phi: R.V = cos(phi)
          l.direction = q30({std::sqrt(std::max(0.0, 1 - x * x)), 0, x});
          compare_one(m, env, nz, origin, acc);
        } else {
          // L = V = z, N at angle theta: N.H = cos(theta)
          l.direction = nz;
          compare_one(m, env, q30({std::sqrt(std::max(0.0, 1 - x * x)), 0, x}), origin, acc);
        }
      }
      // Blinn/Phong with L = -V (no half vector): must not blow up.
      l.direction = q30({0, 0, -1});
      compare_one(m, env, q30({0, 0.6, -0.8}), origin, acc);
      // Point lights: attenuation extremes.
      l.type = LightType::point;
      struct Att {
        double kc, kl, kq, dist;
      };
      const Att atts[] = {{1, 0, 0, 3},       {0, 1, 0, 0.25},   {0, 1, 0, 40},     {0, 0, 1, 0.01},
                          {0, 0, 1, 100},     {0.001, 0, 0, 5},  {1e-5, 0, 0, 2},   {100, 0, 0, 2},
                          {0, 0, 0, 7},       {2, 0.5, 0.25, 9}, {0, 0, 0.0001, 5000}, {1, 1, 1, 1e-4}};
      for (const Att& a : atts) {
        l.kc = s16(a.kc);
        l.kl = s16(a.kl);
        l.kq = s16(a.kq);
        for (double ang : {0.0, 0.7, 1.4, 1.5707}) {
          l.position = q16({a.dist * std::sin(ang), 0, -5 + a.dist * std::cos(ang)});
          compare_one(m, env, nz, origin, acc);
        }
      }
      // The light on the point itself.
      l.kc = s16(1);
      l.kl = s16(0);
      l.kq = s16(0);
      l.position = origin;
      compare_one(m, env, nz, origin, acc);
      // Spot: inside, near both sides of the cone edge (1e-4 away), outside, exponent range.
      l.type = LightType::spot;
      l.position = q16({0, 0, 0});
      for (int e : {0, 1, 8, 128}) {
        l.spot_exponent = static_cast<uint8_t>(e);
        l.spot_cos_cutoff = to_fixed_sat<Q2_30>(0.9);
        for (double cs : {1.0, 0.95, 0.9001, 0.8999, 0.5, 0.0}) {
          const double sn = std::sqrt(1 - cs * cs);
          l.direction = q30({sn, 0, -cs});  // axis at acos(cs) from the direction to the point
          compare_one(m, env, nz, origin, acc);
        }
      }
      // Local viewer, including the point at the eye.
      env.viewer = Viewer::local;
      l.type = LightType::directional;
      l.direction = q30({0.6, 0, 0.8});
      compare_one(m, env, nz, origin, acc);
      compare_one(m, env, nz, q16({0, 0, 0}), acc);
      compare_one(m, env, q30({0.6, 0, 0.8}), q16({-3, 0, -4}), acc);
      env.viewer = Viewer::infinite;
      // Eight bright lights: saturation.
      env.light_count = 8;
      for (int i = 0; i < 8; ++i) {
        env.lights[i] = l;
        env.lights[i].type = LightType::directional;
        env.lights[i].intensity = rgb16(3, 3, 3);
      }
      compare_one(m, env, nz, origin, acc);
    }
  }
  return acc.done();
}

LightingErr measure_fast_random(uint64_t samples, uint64_t seed) {
  Rng rng(seed);
  TableCache tables;
  Accumulator acc;
  Material m{};
  LightingEnv env{};
  FastShading fs{};
  for (uint64_t s = 0; s < samples; ++s) {
    if (s % 256 == 0) {  // new material and lights every 256 normals
      m.ka = rgb16(rng.uniform(), rng.uniform(), rng.uniform());
      m.kd = rgb16(rng.uniform(), rng.uniform(), rng.uniform());
      m.ks = rgb16(rng.uniform(), rng.uniform(), rng.uniform());
      m.ie = RgbQ16{};
      m.shininess_q16 = n_to_q16(random_exponent(rng));
      m.model = rng.below(2) ? SpecularModel::phong : SpecularModel::blinn;
      m.spec = tables.get(m.shininess_q16);
      env = LightingEnv{};
      env.ambient = rgb16(rng.range(0, 0.2), rng.range(0, 0.2), rng.range(0, 0.2));
      env.viewer = Viewer::infinite;
      env.view_dir = q30({0, 0, 1});
      env.light_count = static_cast<uint8_t>(1 + rng.below(4));
      for (int i = 0; i < env.light_count; ++i) {
        Light& l = env.lights[i];
        l.type = LightType::directional;
        const double sc = rng.range(0.3, 1.2) / env.light_count;
        l.intensity = rgb16(rng.uniform() * sc, rng.uniform() * sc, rng.uniform() * sc);
        ref::V3 d = rng.unit();
        d[2] = std::fabs(d[2]);
        l.direction = q30(d);
      }
      if (!make_fast_shading(m, env, fs)) continue;
    }
    ref::V3 nd = rng.unit();
    nd[2] = std::fabs(nd[2]);
    const Vec3<Q2_30> n = q30(nd);
    const Rgb15 got = shade_fast(fs, n);
    const ref::RefRgb want = ref::shade_ref(to_ref(m), to_ref(env), to_ref(n), {0, 0, -5});
    int ch = 0;
    acc.add(channel_err(got, want, ch), m, env, n, q16({0, 0, -5}), got, want);
  }
  return acc.done();
}

// ---- rsqrt ------------------------------------------------------------------------------------

RsqrtErr measure_rsqrt(uint64_t samples, uint64_t seed) {
  Rng rng(seed);
  RsqrtErr r;
  auto value = [](ScaleFactor s) { return std::ldexp(static_cast<double>(s.mant), -(30 + s.exp)); };
  auto one = [&](uint64_t raw, int frac) {
    const double x = std::ldexp(static_cast<double>(raw), -frac);
    r.rsqrt_max_rel_err = std::max(r.rsqrt_max_rel_err, std::fabs(value(rsqrt_q(raw, frac)) * std::sqrt(x) - 1));
    r.recip_max_rel_err = std::max(r.recip_max_rel_err, std::fabs(value(recip_q(raw, frac)) * x - 1));
    ++r.samples;
  };
  // Every seed interval's ends and middle (the worst case sits at an interval end), then
  // random inputs of every magnitude.
  for (uint64_t i = 32; i < 128; ++i)
    for (uint64_t off : {0ull, 1ull, 1ull << 24, (1ull << 25) - 1})
      for (int frac : {0, 1, 30}) one((i << 25) + off, frac);
  for (uint64_t s = 0; s < samples; ++s) {
    const uint64_t raw = (rng.g() >> rng.below(63)) | 1;
    one(raw, static_cast<int>(rng.below(63)));
  }
  // normalise: relative error of the unit vector, vectors long enough that their own
  // quantisation (1 ulp of Q16.16) is below 1e-7 relative
  for (uint64_t s = 0; s < samples / 4; ++s) {
    const ref::V3 d = rng.unit();
    const double len = std::exp(rng.range(std::log(20.0), std::log(20000.0)));
    const Vec3<Q16_16> v = q16({d[0] * len, d[1] * len, d[2] * len});
    const ref::V3 vd = to_ref(v);
    const double l = std::sqrt(vd[0] * vd[0] + vd[1] * vd[1] + vd[2] * vd[2]);
    const ref::V3 u = to_ref(normalize(v));
    double e = 0;
    for (int k = 0; k < 3; ++k) e = std::max(e, std::fabs(u[k] - vd[k] / l));
    r.normalize_max_rel_err = std::max(r.normalize_max_rel_err, e);
  }
  return r;
}

// ---- ramp -----------------------------------------------------------------------------------

RampResult measure_ramp(double ne, SpecularModel model) {
  RampResult rr;
  rr.n = ne;
  rr.model = model;
  SpecTable table{};
  build_spec_table(n_to_q16(ne), table);
  const double n = table.n_q16 / 65536.0;
  Material m{};
  m.ks = rgb16(1, 0, 0);  // only red has a specular term: green and blue must stay exactly 0
  m.shininess_q16 = table.n_q16;
  m.model = model;
  m.spec = &table;
  LightingEnv env{};
  env.view_dir = q30({0, 0, 1});
  env.light_count = 1;
  env.lights[0].type = LightType::directional;
  env.lights[0].intensity = rgb16(1, 1, 1);
  const Vec3<Q16_16> p = q16({0, 0, -3});
  const ref::RefMaterial rm = to_ref(m);
  rr.steps = 4 * 255 + 1;
  rr.monotonic = rr.within_one_shade = rr.zero_channels_exact = true;
  int prev = -1;
  int last = 0;
  for (int k = 0; k < rr.steps; ++k) {
    const double target = k / (4.0 * 255.0);  // ideal specular value, quarter-LSB steps
    const double x = k == 0 ? 0.0 : std::pow(target, 1.0 / n);
    const double sn = std::sqrt(std::max(0.0, 1 - x * x));
    Vec3<Q2_30> nrm;
    if (model == SpecularModel::phong) {
      // N = V = z and L at angle phi from N: R.V = cos(phi) = x (and N.L = x > 0)
      nrm = q30({0, 0, 1});
      env.lights[0].direction = q30({sn, 0, x});
    } else {
      // L = V = z and N at angle theta: N.H = N.L = cos(theta) = x
      nrm = q30({sn, 0, x});
      env.lights[0].direction = q30({0, 0, 1});
    }
    if (k == 0) {  // ideal 0: the light exactly at grazing
      nrm = model == SpecularModel::phong ? q30({0, 0, 1}) : q30({1, 0, 0});
      env.lights[0].direction = model == SpecularModel::phong ? q30({1, 0, 0}) : q30({0, 0, 1});
    }
    const Rgb15 out = shade(m, env, nrm, p);
    const ref::RefRgb ideal = ref::shade_ref(rm, to_ref(env), to_ref(nrm), to_ref(p));
    const int q = static_cast<int>(quantize(out.r, 8));
    const double err = std::fabs(q - ideal[0] * 255.0);
    rr.max_err_lsb = std::max(rr.max_err_lsb, err);
    if (err > 1.0 + 0x1.0p-13) rr.within_one_shade = false;
    if (q < prev) rr.monotonic = false;
    if (out.g != 0 || out.b != 0) rr.zero_channels_exact = false;
    if (k == 0 && q != 0) rr.zero_channels_exact = false;  // the ideal is exactly 0 here
    prev = q;
    last = q;
  }
  rr.saturates = last == 255;
  return rr;
}

// ---- everything -------------------------------------------------------------------------------

AccuracyReport measure_accuracy(const AccuracyOptions& opt) {
  AccuracyReport r;
  const PowSweep ps = measure_pow_sweep(opt.n_max, default_fractional_exponents(), opt.dense);
  r.pow_max_err_lsb = ps.max_err_lsb;
  r.pow_worst_n = ps.worst_n;
  r.pow_by_n = ps.by_n;
  r.lighting = measure_lighting_random(opt.lighting_samples, opt.seed);
  r.lighting_edges = measure_lighting_edges();
  r.fast = measure_fast_random(opt.fast_samples, opt.seed + 1);
  r.rsqrt = measure_rsqrt(opt.rsqrt_samples, opt.seed + 2);
  r.ramp_monotonic = r.ramp_pass = true;
  for (double n : {1.0, 10.0, 128.0, 500.0, 2000.0})
    for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn}) {
      r.ramps.push_back(measure_ramp(n, model));
      r.ramp_monotonic = r.ramp_monotonic && r.ramps.back().monotonic;
      r.ramp_pass = r.ramp_pass && r.ramps.back().pass();
    }
  return r;
}

std::string accuracy_json(const AccuracyReport& r) {
  nlohmann::json j;
  j["pow_max_err_lsb"] = r.pow_max_err_lsb;
  j["pow_worst_n"] = r.pow_worst_n;
  nlohmann::json by = nlohmann::json::array();
  for (const PowByN& p : r.pow_by_n) by.push_back({{"n", p.n}, {"max_err_lsb", p.max_err_lsb}});
  j["pow_by_n"] = by;
  j["lighting_max_err_lsb"] = std::max(r.lighting.max_err_lsb, r.lighting_edges.max_err_lsb);
  j["lighting_random_max_err_lsb"] = r.lighting.max_err_lsb;
  j["lighting_mean_err_lsb"] = r.lighting.mean_err_lsb;
  j["lighting_samples"] = r.lighting.samples;
  j["lighting_edge_max_err_lsb"] = r.lighting_edges.max_err_lsb;
  j["lighting_edge_cases"] = r.lighting_edges.samples;
  j["fast_max_err_lsb"] = r.fast.max_err_lsb;
  j["fast_samples"] = r.fast.samples;
  j["rsqrt_max_rel_err"] = r.rsqrt.rsqrt_max_rel_err;
  j["recip_max_rel_err"] = r.rsqrt.recip_max_rel_err;
  j["normalize_max_rel_err"] = r.rsqrt.normalize_max_rel_err;
  j["rsqrt_samples"] = r.rsqrt.samples;
  j["ramp_monotonic"] = r.ramp_monotonic;
  j["ramp_pass"] = r.ramp_pass;
  nlohmann::json ramps = nlohmann::json::array();
  for (const RampResult& rr : r.ramps)
    ramps.push_back({{"n", rr.n},
                     {"model", rr.model == SpecularModel::phong ? "phong" : "blinn"},
                     {"steps", rr.steps},
                     {"monotonic", rr.monotonic},
                     {"max_err_lsb", rr.max_err_lsb},
                     {"within_one_shade", rr.within_one_shade},
                     {"zero_channels_exact", rr.zero_channels_exact},
                     {"saturates", rr.saturates}});
  j["ramps"] = ramps;
  j["bounds"] = {{"pow_lsb", kPowBoundLsb}, {"lighting_lsb", kLightingBoundLsb}, {"rsqrt_rel", kRsqrtBound}};
  return j.dump();
}

void print_accuracy(std::ostream& os, const AccuracyReport& r) {
  auto line = [&](const char* what, double v, double bound) {
    os << "  " << std::left << std::setw(44) << what << std::right << std::setw(12) << std::setprecision(4)
       << v << "   (bound " << bound << ")" << (v <= bound ? "" : "  FAIL") << "\n";
  };
  os << "fixel lighting accuracy (errors in 1/255 of an 8-bit channel)\n";
  line("specular tables, worst over all n", r.pow_max_err_lsb, kPowBoundLsb);
  os << "    worst n = " << r.pow_worst_n << ", exponents measured: " << r.pow_by_n.size() << "\n";
  for (double n : {1.0, 10.0, 100.0, 1000.0, 2000.0})
    for (const PowByN& p : r.pow_by_n)
      if (p.n == n) os << "    n = " << std::setw(5) << n << ": " << std::setprecision(4) << p.max_err_lsb << "\n";
  line("whole equation, random samples", r.lighting.max_err_lsb, kLightingBoundLsb);
  os << "    samples: " << r.lighting.samples << ", mean " << std::setprecision(3) << r.lighting.mean_err_lsb << "\n";
  line("whole equation, edge cases", r.lighting_edges.max_err_lsb, kLightingBoundLsb);
  os << "    cases: " << r.lighting_edges.samples << "\n";
  line("fast path (directional, infinite viewer)", r.fast.max_err_lsb, kLightingBoundLsb);
  line("rsqrt relative error", r.rsqrt.rsqrt_max_rel_err, kRsqrtBound);
  line("recip relative error", r.rsqrt.recip_max_rel_err, kRsqrtBound);
  line("normalize relative error", r.rsqrt.normalize_max_rel_err, kRsqrtBound);
  os << "  specular exponent ramp (quarter-LSB steps):\n";
  for (const RampResult& rr : r.ramps)
    os << "    n = " << std::setw(5) << rr.n << (rr.model == SpecularModel::phong ? " phong" : " blinn")
       << ": monotonic " << (rr.monotonic ? "yes" : "NO") << ", max err " << std::setprecision(3) << rr.max_err_lsb
       << ", zeros exact " << (rr.zero_channels_exact ? "yes" : "NO") << ", saturates "
       << (rr.saturates ? "yes" : "NO") << (rr.pass() ? "" : "  FAIL") << "\n";
}

}  // namespace fixel::host
