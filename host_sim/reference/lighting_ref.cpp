// The double reference of the illumination model (equations in lighting_ref.hpp).
#include "reference/lighting_ref.hpp"

#include <algorithm>
#include <cmath>

namespace fixel::ref {
namespace {

double dot3(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 sub3(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 scaled(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }

}  // namespace

V3 view_vector_ref(const RefEnv& env, const V3& p) {
  if (!env.local_viewer) return env.view_dir;
  const double len = std::sqrt(dot3(p, p));
  if (len == 0) return {0, 0, 1};
  return scaled(p, -1.0 / len);
}

RefRgb shade_ref_unclamped(const RefMaterial& m, const RefEnv& env, const V3& n, const V3& p,
                           const V3& v) {
  RefRgb out{};
  for (int c = 0; c < 3; ++c) out[c] = m.ie[c] + env.ambient[c] * m.ka[c];
  for (const RefLight& light : env.lights) {
    V3 l = light.direction;
    double factor = 1;  // attenuation times spot
    if (light.type != RefLightType::directional) {
      const V3 to_light = sub3(light.position, p);
      const double d = std::sqrt(dot3(to_light, to_light));
      if (d == 0) continue;
      l = scaled(to_light, 1.0 / d);
      const double den = light.kc + light.kl * d + light.kq * d * d;
      if (den != 0) factor = 1.0 / den;
      if (light.type == RefLightType::spot) {
        const double cs = -dot3(l, light.direction);
        if (cs < light.cos_cutoff) continue;
        factor *= light.spot_exponent == 0 ? 1.0 : std::pow(std::max(cs, 0.0), light.spot_exponent);
      }
    }
    const double nl = dot3(n, l);
    if (nl <= 0) continue;
    double x = 0;
    if (m.model == RefSpecular::phong) {
      const V3 r = sub3(scaled(n, 2 * nl), l);  // R = 2 (N.L) N - L
      x = dot3(r, v);
    } else {
      const V3 h{l[0] + v[0], l[1] + v[1], l[2] + v[2]};
      const double hl = std::sqrt(dot3(h, h));
      x = hl == 0 ? 0 : dot3(n, h) / hl;
    }
    const double spec = x > 0 ? std::pow(x, m.n) : 0.0;
    for (int c = 0; c < 3; ++c) out[c] += factor * light.ip[c] * (m.kd[c] * nl + m.ks[c] * spec);
  }
  return out;
}

RefRgb shade_ref(const RefMaterial& m, const RefEnv& env, const V3& n, const V3& p, const V3& v) {
  RefRgb out = shade_ref_unclamped(m, env, n, p, v);
  for (double& c : out) c = std::clamp(c, 0.0, 1.0);
  return out;
}

RefRgb shade_ref(const RefMaterial& m, const RefEnv& env, const V3& n, const V3& p) {
  return shade_ref(m, env, n, p, view_vector_ref(env, p));
}

}  // namespace fixel::ref
