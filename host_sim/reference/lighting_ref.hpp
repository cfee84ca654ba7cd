// host_sim/reference/lighting_ref: the double-precision reference of the lighting equations.
//
// Owns: RefMaterial, RefLight, RefEnv and shade_ref(). Written from the formulas of the model /
// REFERENCE.md section 1, not from the fixed-point core; the accuracy tests and the reference
// renderer measure the core against it. Per channel:
//   I = Ie + Ia Ka + sum_i att_i spot_i [Ip Kd max(N.L, 0) + Ip Ks max(R.V, 0)^n]
//   R = 2 (N.L) N - L (Phong) or N.H, H = normalize(L + V) (Blinn); specular 0 where N.L <= 0.
//   att = 1 / (kc + kl d + kq d^2) for point/spot lights (1 if all three are 0);
//   spot = max(-L.D, 0)^e inside the cone -L.D >= cos_cutoff, 0 outside.
//   Local viewer: V = normalize(-P) (eye at the origin; (0,0,1) at P = 0). Blinn with
//   L + V = 0 has no H: the specular term is 0. A point light at P itself contributes nothing.
// shade_ref clamps every channel to [0, 1]; shade_ref_unclamped does not.
#pragma once

#include <array>
#include <vector>

namespace fixel::ref {

using V3 = std::array<double, 3>;
using RefRgb = std::array<double, 3>;

enum class RefSpecular { phong, blinn };
enum class RefLightType { directional, point, spot };

struct RefMaterial {
  RefRgb ka{}, kd{}, ks{}, ie{};
  double n = 1;  // specular exponent
  RefSpecular model = RefSpecular::phong;
};

struct RefLight {
  RefLightType type = RefLightType::directional;
  RefRgb ip{1, 1, 1};
  V3 direction{0, 0, 1};  // directional: unit vector toward the light; spot: unit axis
  V3 position{0, 0, 0};   // point/spot, eye space
  double kc = 1, kl = 0, kq = 0;
  double cos_cutoff = -1;  // spot
  double spot_exponent = 0;
};

struct RefEnv {
  RefRgb ambient{};
  std::vector<RefLight> lights;
  bool local_viewer = false;
  V3 view_dir{0, 0, 1};  // infinite viewer
};

V3 view_vector_ref(const RefEnv& env, const V3& p);
RefRgb shade_ref_unclamped(const RefMaterial& m, const RefEnv& env, const V3& n, const V3& p,
                           const V3& v);
RefRgb shade_ref(const RefMaterial& m, const RefEnv& env, const V3& n, const V3& p, const V3& v);
RefRgb shade_ref(const RefMaterial& m, const RefEnv& env, const V3& n, const V3& p);

}  // namespace fixel::ref
