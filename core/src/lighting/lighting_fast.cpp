// Setup of the per-pixel fast lighting path (fixel/lighting_fast.hpp).
#include "fixel/lighting_fast.hpp"

namespace fixel {

namespace {

// a * b (Q16.16) -> UQ4.12 rounded; false if negative-clamped or >= 16.
bool product_q12(Q16_16 a, Q16_16 b, uint16_t& out) noexcept {
  int64_t p = shift_right_round64(smul32_wide(a.raw, b.raw), 20);  // Q32 -> Q12
  if (p < 0) p = 0;
  if (p >= (8 << 12)) {  // the 0.072/255 table error grows with Ip*K: keep the gain below 8
    out = 0xFFFF;
    return false;
  }
  out = static_cast<uint16_t>(p);
  return true;
}

}  // namespace

bool make_fast_shading(const Material& m, const LightingEnv& env, FastShading& out) noexcept {
  out = FastShading{};
  if (env.viewer != Viewer::infinite || m.spec == nullptr) return false;
  const int count = env.light_count > kMaxLights ? kMaxLights : env.light_count;
  out.count = static_cast<uint8_t>(count);
  out.model = m.model;
  out.v = env.view_dir;
  out.spec = m.spec;
  const Q16_16 ka[3] = {m.ka.r, m.ka.g, m.ka.b}, ie[3] = {m.ie.r, m.ie.g, m.ie.b};
  const Q16_16 ia[3] = {env.ambient.r, env.ambient.g, env.ambient.b};
  const Q16_16 kd[3] = {m.kd.r, m.kd.g, m.kd.b}, ks[3] = {m.ks.r, m.ks.g, m.ks.b};
  for (int c = 0; c < 3; ++c) {
    const int64_t b = static_cast<int64_t>(ie[c].to<Q8_24>().raw) +
                      shift_right_round64(smul32_wide(ia[c].raw, ka[c].raw), 8);
    if (b < 0) return false;  // negative emission: the unsigned accumulator cannot hold it
    out.base[c] = static_cast<uint32_t>(b > INT32_MAX ? INT32_MAX : b);
    out.base8[c] = base8_q16(out.base[c]);
  }
  bool ok = true;
  for (int i = 0; i < count; ++i) {
    const Light& lt = env.lights[i];
    if (lt.type != LightType::directional) return false;
    FastLight& f = out.light[i];
    f.l = lt.direction;
    f.lv_q30 = shift_round_sat32(dot_wide(f.l, out.v), 30);
    const Vec3<Q2_30> h{Q2_30::from_raw(saturate<int32_t>((f.l.x.wide() + out.v.x.wide()) / 2)),
                        Q2_30::from_raw(saturate<int32_t>((f.l.y.wide() + out.v.y.wide()) / 2)),
                        Q2_30::from_raw(saturate<int32_t>((f.l.z.wide() + out.v.z.wide()) / 2))};
    f.h = normalize(h);
    const Q16_16 ip[3] = {lt.intensity.r, lt.intensity.g, lt.intensity.b};
    for (int c = 0; c < 3; ++c) {
      ok = product_q12(ip[c], kd[c], f.kd[c]) && ok;
      ok = product_q12(ip[c], ks[c], f.ks[c]) && ok;
    }
  }
  // Light 0: no specular (u >= u_stop) wherever 2 (N.L)(N.V) - L.V <= 1 - u_stop, which holds
  // for every N.V when N.L < cl_spec: with N.V < 1 + 5 2^-30 (the span loop's cosine bound for
  // unit vectors) 2 cl cx / 2^30 rounded is at most 2 cl + 11, and cl_spec keeps 34 ulp of
  // margin. In [-2^30, 2^30]: an int32 for the per-pixel compare. (Computed here once, not
  // per span: S1 Phong on Cortex-M0 -4 instructions a pixel.)
  if (count > 0)
    out.cl_spec = static_cast<int32_t>(((int64_t{1} << 30) + out.light[0].lv_q30 - m.spec->cursor().u_stop) / 2 - 17);
  return ok;
}

Rgb15 shade_fast(const FastShading& s, Vec3<Q2_30> n) noexcept {
  FastAccum acc = fast_begin(s);
  const int32_t nv = round_shift_sat32<30>(dot_wide(n, s.v));
  for (int i = 0; i < s.count; ++i) {
    const FastLight& l = s.light[i];
    const int32_t nl = round_shift_sat32<30>(dot_wide(n, l.l));
    if (nl <= 0) continue;
    int32_t u;
    if (s.model == SpecularModel::blinn) {
      const int32_t nh = round_shift_sat32<30>(dot_wide(n, l.h));
      u = nh <= 0 ? (1 << 30) : (1 << 30) - nh;
    } else {
      u = phong_u_q30(nl, nv, l.lv_q30);
    }
    fast_add(acc, l, nl, s.spec->lookup(u));
  }
  return fast_finish(acc);
}

}  // namespace fixel
