// Binds a scene's lights, viewer and ambient term to a per-point lighting
// function in eye space on top of lighting_ref (the project's double reference
// of the lighting equations): lights are moved into eye space here, the
// equations themselves are lighting_ref's.
#include <cmath>

#include "reference/lighting_ref.hpp"
#include "reference/scene_ref.hpp"

namespace fixel::ref {
namespace {
constexpr double kPi = 3.14159265358979323846;
Vec3d normalize(const Vec3d& v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return l > 0 ? Vec3d{v[0] / l, v[1] / l, v[2] / l} : Vec3d{0, 0, 1};
}
// The linear part of a column-major view matrix applied to v.
Vec3d rotate(const std::array<double, 16>& m, const Vec3d& v) {
  return {m[0] * v[0] + m[4] * v[1] + m[8] * v[2], m[1] * v[0] + m[5] * v[1] + m[9] * v[2],
          m[2] * v[0] + m[6] * v[1] + m[10] * v[2]};
}
}  // namespace

RefMaterial ref_material(const host::Material& m) {
  RefMaterial r;
  r.ka = m.ka, r.kd = m.kd, r.ks = m.ks, r.ie = m.ie;
  r.n = m.n;
  r.model = m.model == host::SpecularModel::blinn ? RefSpecular::blinn : RefSpecular::phong;
  return r;
}

RefEnv ref_environment(const host::Scene& sc, const std::array<double, 16>& view) {
  RefEnv env;
  env.ambient = sc.ambient;
  env.local_viewer = sc.viewer == host::Viewer::local;
  env.view_dir = {0, 0, 1};
  for (const auto& l : sc.lights) {
    RefLight r;
    r.type = l.type == host::LightType::directional ? RefLightType::directional
             : l.type == host::LightType::point     ? RefLightType::point
                                                    : RefLightType::spot;
    r.ip = l.intensity;
    r.direction = normalize(rotate(view, l.direction));
    r.position = rotate(view, l.position);
    for (size_t k = 0; k < 3; ++k) r.position[k] += view[12 + k];
    r.kc = l.kc, r.kl = l.kl, r.kq = l.kq;
    r.cos_cutoff = l.type == host::LightType::spot ? std::cos(l.spot_cutoff_deg * kPi / 180) : -1;
    r.spot_exponent = l.spot_exponent;
    env.lights.push_back(r);
  }
  return env;
}

LightingFn scene_lighting(const host::Scene& sc, const std::array<double, 16>& view) {
  const RefEnv env = ref_environment(sc, view);
  return [env](const host::Material& m, const Vec3d& n, const Vec3d& p) {
    return shade_ref(ref_material(m), env, n, p);
  };
}

}  // namespace fixel::ref
