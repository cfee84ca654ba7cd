// fixel/lighting.hpp: the Phong / Blinn illumination model, general evaluation.
//
// Owns: Material, Light, LightingEnv (with their named builders: Material::phong / blinn,
// Light::directional / point / spot, LightingEnv::with_ambient / add), LightSpace, shade() and
// shade_q24(). shade() takes every light in eye space; a light marked LightSpace::world is
// moved there by the renderer once per frame (light_space.hpp). Per RGB channel:
//   I = Ie + Ia Ka + sum_i att_i spot_i [ Ip_i Kd max(N.L_i, 0) + Ip_i Ks max(R_i.V, 0)^n ]
//   R = 2 (N.L) N - L (Phong) or N.H with H = normalize(L + V) (Blinn), per material;
//   the specular term is 0 where N.L <= 0.
//   att = 1 / (kc + kl d + kq d^2) for point and spot lights (1 for directional lights, and 1
//   when kc = kl = kq = 0); spot = (-L.D)^e where -L.D >= cos_cutoff, else 0 (1 for others).
// Viewer: infinite (V = env.view_dir for every point) or local (V = normalize(-P), the eye at
// the origin of eye space; V = (0, 0, 1) at P = 0). Blinn with L = -V (H undefined) gives 0.
// Output: each channel clamped to [0, 1] as UQ1.15 (32768 = 1.0), rounded half up.
// Quantisation to the panel's bit depth and ordered dithering: color.hpp / dither.hpp.
//
// Formats: colours and coefficients Q16_16 (Ka, Kd, Ks typically in [0, 1]; Ia, Ip, Ie >= 0,
// < 128), unit vectors Q2_30, eye-space positions Q16_16 (keep |light - point| components
// below 16384 so that d^2 fits), exponent n as Q16.16 in [1, 2000] (clamped), accumulators
// Q8_24 (saturating).
// Precision: every product is exact 32x32->64 and rounded once to Q8_24 (2^-25, 1.5e-5/255);
// cosines come from exact dot products; the only approximations are rsqrt/recip (<= 5e-8
// relative), the specular table (<= 0.072/255 absolute, spec_table.hpp) and the final rounding
// to Q1.15 (0.004/255). The table's absolute error would be magnified by a gain att*Ip*Ks > 1
// (an attenuation denominator below 1, or Ip*Ks > 1), so for such a light, and for a material
// without a table, the power is computed exactly instead (integer log/exp, spec_table.hpp:
// slow, 64-bit divisions, __aeabi_ldivmod on Cortex-M; use gains <= 1 for speed).
// tests/accuracy measures <= 1/255 against host_sim/reference/lighting_ref.
// Cost (gain <= 1): no division, no __aeabi_lmul on Cortex-M0 (products via umul32_wide); a
// directional light is ~15 exact products, a point light adds 2 rsqrt and the attenuation.
// For the per-pixel fast path (infinite viewer, directional lights) see lighting_fast.hpp.
#pragma once

#include "fixel/config.hpp"
#include "fixel/rsqrt.hpp"
#include "fixel/spec_table.hpp"

namespace fixel {

struct RgbQ16 {
  Q16_16 r, g, b;
};

// Shaded linear intensities, UQ1.15 per channel: 0..32768 stands for [0, 1].
struct Rgb15 {
  uint16_t r, g, b;
};

// Unclamped intensities, Q8.24 per channel (saturating at +-128).
struct RgbQ24 {
  int32_t c[3];
};

enum class SpecularModel : uint8_t { phong, blinn };

struct Material {
  RgbQ16 ka, kd, ks;       // ambient, diffuse, specular reflectances
  RgbQ16 ie;               // emission
  uint32_t shininess_q16;  // n, Q16.16, any real value in [1, 2000] (clamped)
  SpecularModel model;
  const SpecTable* spec;   // table built for shininess_q16; nullptr: exact slow pow

  // Named builders: each value once, the exponent taken from the table it was built for
  // (make_spec_table(n_q16): constexpr, so `static constexpr SpecTable t = ...` is in flash),
  // so shininess_q16 and the table cannot disagree. No emission; with_emission adds it.
  static constexpr Material phong(RgbQ16 ka, RgbQ16 kd, RgbQ16 ks, const SpecTable& table) noexcept {
    return Material{ka, kd, ks, RgbQ16{}, table.n_q16, SpecularModel::phong, &table};
  }
  static constexpr Material blinn(RgbQ16 ka, RgbQ16 kd, RgbQ16 ks, const SpecTable& table) noexcept {
    return Material{ka, kd, ks, RgbQ16{}, table.n_q16, SpecularModel::blinn, &table};
  }
  // Without a table: the exact integer pow per evaluation (slow; lighting.hpp).
  static constexpr Material phong_exact(RgbQ16 ka, RgbQ16 kd, RgbQ16 ks, uint32_t n_q16) noexcept {
    return Material{ka, kd, ks, RgbQ16{}, n_q16, SpecularModel::phong, nullptr};
  }
  constexpr Material with_emission(RgbQ16 emission) const noexcept {
    Material m = *this;
    m.ie = emission;
    return m;
  }
};

enum class LightType : uint8_t { directional, point, spot };

// Where a light's direction and position are given. eye: as shade() takes them (the default,
// and what every light was before world space existed); world: the renderer moves the light
// into eye space once per frame with the camera's view (light_space.hpp: the direction by the
// view's linear part, renormalised; the position by the full view transform).
enum class LightSpace : uint8_t { eye, world };

struct Light {
  LightType type;
  RgbQ16 intensity;        // Ip per channel
  Vec3<Q2_30> direction;   // directional: unit vector toward the light;
                           // spot: unit axis, pointing from the light into the scene
  Vec3<Q16_16> position;   // point and spot: in `space`
  Q16_16 kc, kl, kq;       // attenuation coefficients (point and spot), >= 0
  Q2_30 spot_cos_cutoff;   // spot: lit where -L.D >= cos(cutoff)
  uint8_t spot_exponent;   // spot: integer exponent 0..128 (clamped)
  LightSpace space = LightSpace::eye;  // the space of direction and position

  // Named builders (each value once). Directions are normalised here, so any nonzero vector
  // will do, e.g. {-1, 1, 2} toward the light. No attenuation (kc = kl = kq = 0 means 1);
  // with_attenuation adds it.
  static constexpr Light directional(RgbQ16 ip, Vec3<Q16_16> toward_light, LightSpace sp = LightSpace::eye) noexcept {
    return Light{LightType::directional, ip, normalize(toward_light), {}, {}, {}, {}, {}, 0, sp};
  }
  static constexpr Light point(RgbQ16 ip, Vec3<Q16_16> at, LightSpace sp = LightSpace::eye) noexcept {
    return Light{LightType::point, ip, {}, at, {}, {}, {}, {}, 0, sp};
  }
  // A spot at `at` pointing along `axis` (into the scene), lit where the angle to the axis is
  // within cutoff (cos_cutoff = cos_turn(cutoff), turn.hpp), falloff (-L.D)^exponent.
  static constexpr Light spot(RgbQ16 ip, Vec3<Q16_16> at, Vec3<Q16_16> axis, Q2_30 cos_cutoff, uint8_t exponent,
                              LightSpace sp = LightSpace::eye) noexcept {
    return Light{LightType::spot, ip, normalize(axis), at, {}, {}, {}, cos_cutoff, exponent, sp};
  }
  constexpr Light with_attenuation(Q16_16 c, Q16_16 l, Q16_16 q) const noexcept {
    Light r = *this;
    r.kc = c;
    r.kl = l;
    r.kq = q;
    return r;
  }
};

// 8 in the full build; FIXEL_CONFIG_MAX_LIGHTS (fixel/config.hpp) lowers it.
constexpr int kMaxLights = config::kMaxLights;

enum class Viewer : uint8_t { infinite, local };

struct LightingEnv {
  RgbQ16 ambient;           // Ia
  Light lights[kMaxLights];
  uint8_t light_count;      // 0..kMaxLights (clamped)
  Viewer viewer;
  Vec3<Q2_30> view_dir;     // infinite viewer: unit vector toward the viewer, e.g. (0, 0, 1)

  // Ambient Ia, no lights yet, the usual infinite viewer: view_dir (0, 0, 1) in eye space.
  static constexpr LightingEnv with_ambient(RgbQ16 ia) noexcept {
    LightingEnv e{};
    e.ambient = ia;
    e.viewer = Viewer::infinite;
    e.view_dir = {Q2_30::zero(), Q2_30::zero(), Q2_30::one()};
    return e;
  }
  // Appends a light; false (nothing changed) when all kMaxLights are taken.
  constexpr bool add(const Light& l) noexcept {
    if (light_count >= kMaxLights) return false;
    lights[light_count++] = l;
    return true;
  }
};

// Unit vector toward the viewer at eye-space point p.
Vec3<Q2_30> view_vector(const LightingEnv& env, Vec3<Q16_16> p) noexcept;

// The model at one point: unit normal n, eye-space position p (used by point/spot lights and
// the local viewer), viewer direction from env. Clamped to [0, 1], UQ1.15.
Rgb15 shade(const Material& m, const LightingEnv& env, Vec3<Q2_30> n, Vec3<Q16_16> p) noexcept;
// Same with an explicit unit viewer vector v.
Rgb15 shade(const Material& m, const LightingEnv& env, Vec3<Q2_30> n, Vec3<Q16_16> p,
            Vec3<Q2_30> v) noexcept;
// Before the clamp, Q8.24.
RgbQ24 shade_q24(const Material& m, const LightingEnv& env, Vec3<Q2_30> n, Vec3<Q16_16> p,
                 Vec3<Q2_30> v) noexcept;

// Q8.24 -> UQ1.15 clamped to [0, 1], rounded half up.
constexpr uint16_t clamp_to_q15(int32_t c_q24) noexcept {
  if (c_q24 <= 0) return 0;
  const uint32_t v = (static_cast<uint32_t>(c_q24) + 256u) >> 9;
  return static_cast<uint16_t>(v > 32768u ? 32768u : v);
}

// 1 - R.V in Q2.30 from N.L, N.V and L.V (R = 2 (N.L) N - L, so R.V = 2 (N.L)(N.V) - L.V):
// the specular table input of the Phong form. Saturated to the int32 range; phong_u_wide is
// the unsaturated value (|u| < 2^34), for the span loop's lookup (SpecCursor).
constexpr int64_t phong_u_wide(int32_t nl_q30, int32_t nv_q30, int32_t lv_q30) noexcept {
  // |nl nv| <= 2^62, so the rounding bias cannot overflow; rv itself may exceed 32 bits.
  const int64_t rv = ((smul32_wide(nl_q30, nv_q30) + (int64_t{1} << 28)) >> 29) - lv_q30;
  return (int64_t{1} << 30) - rv;
}
constexpr int32_t phong_u_q30(int32_t nl_q30, int32_t nv_q30, int32_t lv_q30) noexcept {
  return saturate<int32_t>(phong_u_wide(nl_q30, nv_q30, lv_q30));
}

}  // namespace fixel
