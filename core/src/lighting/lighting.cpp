// General evaluation of the Phong / Blinn model (see fixel/lighting.hpp for the equations,
// formats and bounds).
#include "fixel/lighting.hpp"

namespace fixel {

namespace {

constexpr int32_t kOneQ30 = 1 << 30;

const Vec3<Q2_30> kDefaultView{Q2_30::zero(), Q2_30::zero(), Q2_30::from_raw(kOneQ30)};

// Saturating int32 add.
int32_t add_sat(int32_t a, int32_t b) noexcept {
  return saturate<int32_t>(static_cast<int64_t>(a) + b);
}

// a (Q16.16) * b (Q16.16) -> Q8.24, rounded, saturated.
int32_t mul_q16_q16_to_q24(Q16_16 a, Q16_16 b) noexcept {
  return mul_round_sat32<8>(a.raw, b.raw);
}

// x (Q8.24) * c (Q2.30) -> Q8.24.
int32_t mul_q24_q30(int32_t x, int32_t c) noexcept {
  return mul_round_sat32<30>(x, c);
}


// c^e for c in [0, 1] (Q2.30) and integer e, by binary exponentiation (<= 14 products).
int32_t pow_int_q30(int32_t c, uint32_t e) noexcept {
  int32_t result = kOneQ30, base = c;
  while (e != 0) {
    if (e & 1u) result = mul_round_sat32<30>(result, base);
    e >>= 1;
    if (e != 0) base = mul_round_sat32<30>(base, base);
  }
  return result;
}

// Specular power from u = 1 - x, Q2.30 -> Q2.30. The table is accurate to 0.072/255 in
// absolute terms, which is enough while the gain in front of it (att * Ip * Ks) is <= 1;
// a larger gain (attenuation with den < 1, or Ip * Ks > 1) would magnify the error, so then
// (and without a table) the power is computed exactly (2^-30) by the integer log/exp.
// Kept out of line so that the usual path of shade_q24 has no 64-bit multiply or division
// (__aeabi_lmul / __aeabi_ldivmod on Cortex-M0 are confined to this function).
__attribute__((noinline)) int32_t exact_pow_q30(const Material& m, int32_t u_q30) noexcept {
  if (u_q30 <= 0) return kOneQ30;
  if (u_q30 >= kOneQ30) return 0;
  uint32_t n = m.shininess_q16;
  if (n < SpecTable::kMinExponentQ16) n = SpecTable::kMinExponentQ16;
  if (n > SpecTable::kMaxExponentQ16) n = SpecTable::kMaxExponentQ16;
  const int64_t y = spec_detail::kOne - (static_cast<int64_t>(u_q30) << 26);
  return static_cast<int32_t>(shift_right_round64(spec_detail::pow56(y, n), 26));
}

int32_t spec_power_q30(const Material& m, int32_t u_q30, bool precise) noexcept {
  if (m.spec != nullptr && !precise) return static_cast<int32_t>(m.spec->lookup(u_q30) << 14);
  return exact_pow_q30(m, u_q30);
}

// (v - p) for a light position and a point; both Q16.16; exact in int64.
struct Delta {
  int64_t x, y, z;
};

}  // namespace

Vec3<Q2_30> view_vector(const LightingEnv& env, Vec3<Q16_16> p) noexcept {
  if (env.viewer == Viewer::infinite) return env.view_dir;
  const Vec3<Q16_16> to_eye = -p;
  if (to_eye.x.raw == 0 && to_eye.y.raw == 0 && to_eye.z.raw == 0) return kDefaultView;
  return normalize(to_eye);
}

// Formats in this function: nl60/nv60 exact dots Q4.60; nl, nv, u (= 1 - x), s (x^n), spot:
// Q2.30; out.c, term, ipks: Q8.24; len2, den: Q32.32 (uint64); d_q16: Q16.16; att: ScaleFactor.
RgbQ24 shade_q24(const Material& m, const LightingEnv& env, Vec3<Q2_30> n, Vec3<Q16_16> p,
                 Vec3<Q2_30> v) noexcept {
  const Q16_16 ka[3] = {m.ka.r, m.ka.g, m.ka.b}, kd[3] = {m.kd.r, m.kd.g, m.kd.b};
  const Q16_16 ks[3] = {m.ks.r, m.ks.g, m.ks.b}, ie[3] = {m.ie.r, m.ie.g, m.ie.b};
  const Q16_16 ia[3] = {env.ambient.r, env.ambient.g, env.ambient.b};
  RgbQ24 out{};
  for (int c = 0; c < 3; ++c) {
    out.c[c] = add_sat(ie[c].to<Q8_24>().raw, mul_q16_q16_to_q24(ia[c], ka[c]));
  }
  const int count = env.light_count > kMaxLights ? kMaxLights : env.light_count;
  const int64_t nv60 = dot_wide(n, v);
  const int32_t nv = round_shift_sat32<30>(nv60);
  for (int li = 0; li < count; ++li) {
    const Light& lt = env.lights[li];
    Vec3<Q2_30> l = lt.direction;
    ScaleFactor att{1u << 30, 0};  // 1.0
    bool attenuate = false;
    bool gain_over_one = false;
    int32_t spot = kOneQ30;
    if (lt.type != LightType::directional) {
      // L = (light - p) / d, d = |light - p| from the exact squared distance (Q32).
      const Delta dl{lt.position.x.wide() - p.x.wide(), lt.position.y.wide() - p.y.wide(),
                     lt.position.z.wide() - p.z.wide()};
      auto sq = [](int64_t a) {
        const int64_t am = a < 0 ? -a : a;  // < 2^30 inside the documented range; saturated
        const uint32_t mag = am > 0xFFFFFFFF ? 0xFFFFFFFFu : static_cast<uint32_t>(am);
        return umul32_wide(mag, mag);
      };
      uint64_t len2 = sq(dl.x);
      len2 += sq(dl.y);
      len2 += sq(dl.z);
      if (len2 == 0) continue;  // the light sits on the point: no direction, no light
      const ScaleFactor r = rsqrt_q(len2, 32);
      auto comp = [&](int64_t a) {
        return Q2_30::from_raw(mul_scale(saturate<int32_t>(a), 16, r, 30));
      };
      l = {comp(dl.x), comp(dl.y), comp(dl.z)};
      // d (Q16.16) = len2 * rsqrt(len2): len2 has >= 30 significant bits after the shift.
      const int bits = 64 - clz64(len2);
      const int drop = bits > 31 ? bits - 31 : 0;
      const uint64_t l2 = shr64(len2, drop);
      const int64_t d_q16 = mul_scale(static_cast<int32_t>(l2), 32 - drop, r, 16);
      // den = kc + kl d + kq d^2 in Q32, saturating.
      const uint64_t kc = static_cast<uint64_t>(lt.kc.raw < 0 ? 0 : lt.kc.raw) << 16;
      const uint64_t kl = umul32_wide(static_cast<uint32_t>(lt.kl.raw < 0 ? 0 : lt.kl.raw),
                                      static_cast<uint32_t>(d_q16));
      const uint64_t kq = spec_detail::umul64_shift(
          len2, static_cast<uint64_t>(lt.kq.raw < 0 ? 0 : lt.kq.raw), 16);
      uint64_t den = kc + kl;
      if (den < kc) den = ~uint64_t{0};
      den = (den + kq < den) ? ~uint64_t{0} : den + kq;
      if (den < (uint64_t{1} << 32)) gain_over_one = true;  // att > 1
      if (den != 0) {
        // 1/den; den < 2^63 keeps rsqrt_q in range (larger means att ~ 0 anyway).
        att = recip_q(den >> 63 ? (den >> 1) : den, den >> 63 ? 31 : 32);
        attenuate = true;
      }
      if (lt.type == LightType::spot) {
        const int32_t ld = round_shift_sat32<30>(dot_wide(l, lt.direction));
        const int32_t cs = ld == INT32_MIN ? INT32_MAX : -ld;  // -L.D (no overflow)
        if (cs < lt.spot_cos_cutoff.raw) continue;  // outside the cone
        const uint32_t e = lt.spot_exponent > 128 ? 128u : lt.spot_exponent;
        if (e != 0) {
          if (cs <= 0) continue;  // max(-L.D, 0)^e = 0
          spot = pow_int_q30(cs, e);
        }
      }
    }
    const int64_t nl60 = dot_wide(n, l);
    const int32_t nl = round_shift_sat32<30>(nl60);
    if (nl <= 0) continue;  // no diffuse, and the specular term is 0 where N.L <= 0
    int32_t u;               // 1 - x
    if (m.model == SpecularModel::phong) {
      u = phong_u_q30(nl, nv, round_shift_sat32<30>(dot_wide(l, v)));
    } else {
      // N.H = N.(L + V) / |L + V|, from exact Q60 sums.
      const int64_t hx = l.x.wide() + v.x.wide(), hy = l.y.wide() + v.y.wide();
      const int64_t hz = l.z.wide() + v.z.wide();
      auto sq = [](int64_t a) {
        const uint32_t mag = static_cast<uint32_t>(a < 0 ? -a : a);
        return umul32_wide(mag, mag);
      };
      const uint64_t h2 = sq(hx) + sq(hy) + sq(hz);
      // N.L + N.V in Q60 overflows int64 only for a non-unit normal or viewer (|v| up to 2,
      // as a fuzzed view direction has): then halved, one bit less, same cosine to 2^-30.
      int64_t nlv60 = 0;
      const int32_t nh = h2 == 0 ? 0
                         : !add_overflows(nl60, nv60, &nlv60)
                             ? cos_q30(nlv60, 60, h2, 60)
                             : cos_q30((nl60 >> 1) + (nv60 >> 1), 59, h2, 60);
      u = nh <= 0 ? kOneQ30 : kOneQ30 - nh;
    }
    const Q16_16 ip[3] = {lt.intensity.r, lt.intensity.g, lt.intensity.b};
    int32_t ipks[3];
    for (int c = 0; c < 3; ++c) {
      ipks[c] = mul_q16_q16_to_q24(ip[c], ks[c]);
      if (ipks[c] > (1 << 24)) gain_over_one = true;
    }
    const int32_t s = spec_power_q30(m, u, gain_over_one);
    for (int c = 0; c < 3; ++c) {
      int32_t term = mul_q24_q30(mul_q16_q16_to_q24(ip[c], kd[c]), nl);
      term = add_sat(term, mul_q24_q30(ipks[c], s));
      if (attenuate) term = mul_scale(term, 24, att, 24);
      if (spot != kOneQ30) term = mul_q24_q30(term, spot);
      out.c[c] = add_sat(out.c[c], term);
    }
  }
  return out;
}

Rgb15 shade(const Material& m, const LightingEnv& env, Vec3<Q2_30> n, Vec3<Q16_16> p,
            Vec3<Q2_30> v) noexcept {
  const RgbQ24 q = shade_q24(m, env, n, p, v);
  return {clamp_to_q15(q.c[0]), clamp_to_q15(q.c[1]), clamp_to_q15(q.c[2])};
}

Rgb15 shade(const Material& m, const LightingEnv& env, Vec3<Q2_30> n, Vec3<Q16_16> p) noexcept {
  return shade(m, env, n, p, view_vector(env, p));
}

}  // namespace fixel
