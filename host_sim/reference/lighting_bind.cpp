// Binds a scene's lights, viewer and ambient term to a per-point lighting
// function in eye space on top of lighting_ref (the project's double reference
// of the lighting equations): the eye-space lights are the scene model's
// (model/eye_lights.hpp), the equations themselves are lighting_ref's.
#include "model/eye_lights.hpp"
#include "reference/lighting_ref.hpp"
#include "reference/scene_ref.hpp"

namespace fixel::ref {

RefMaterial ref_material(const host::MaterialSpec& m) {
  RefMaterial r;
  r.ka = m.ka, r.kd = m.kd, r.ks = m.ks, r.ie = m.ie;
  r.n = m.n;
  r.model = m.model == host::SpecularModel::blinn ? RefSpecular::blinn : RefSpecular::phong;
  return r;
}

RefEnv ref_environment(const host::SceneSpec& sc, const Mat4d& view) {
  RefEnv env;
  env.ambient = sc.ambient;
  env.local_viewer = sc.viewer == host::Viewer::local;
  env.view_dir = {0, 0, 1};
  for (const host::EyeLight& l : host::eye_lights(sc, view)) {
    RefLight r;
    r.type = l.type == host::LightType::directional ? RefLightType::directional
             : l.type == host::LightType::point     ? RefLightType::point
                                                    : RefLightType::spot;
    r.ip = l.intensity;
    r.direction = l.direction;
    r.position = l.position;
    r.kc = l.kc, r.kl = l.kl, r.kq = l.kq;
    r.cos_cutoff = l.cos_cutoff;
    r.spot_exponent = l.spot_exponent;
    env.lights.push_back(r);
  }
  return env;
}

LightingFn scene_lighting(const host::SceneSpec& sc, const Mat4d& view) {
  const RefEnv env = ref_environment(sc, view);
  return [env](const host::MaterialSpec& m, const Vec3d& n, const Vec3d& p) {
    return shade_ref(ref_material(m), env, n, p);
  };
}

}  // namespace fixel::ref
