// Span loop: spans, depth, and flat / Gouraud / Phong shading of runs (raster_span.hpp).
#include "fixel/raster_span.hpp"

namespace fixel {
namespace {

constexpr int64_t abs64(int64_t v) noexcept { return v < 0 ? -v : v; }

int bit_length64(uint64_t v) noexcept { return v == 0 ? 0 : 64 - __builtin_clzll(v); }

inline int64_t edge_at(const ActiveTriangle& a, int k, int32_t x) noexcept {
  return a.r[k] + int64_t{a.a16[k]} * x;
}

inline uint32_t threshold(const SpanContext& c, int32_t x, int32_t y) noexcept {
  return c.dither ? dither_threshold(static_cast<uint32_t>(x), static_cast<uint32_t>(y))
                  : kRoundThreshold;
}

// 8-bit -> 5/6-bit round-to-nearest tables (exactly quantize8 with kRoundThreshold).
struct QuantLut {
  uint8_t v[256];
};
constexpr QuantLut make_lut(uint32_t levels_minus_1) noexcept {
  QuantLut l{};
  for (uint32_t i = 0; i < 256; ++i) l.v[i] = static_cast<uint8_t>(quantize8(i, levels_minus_1, kRoundThreshold));
  return l;
}
constexpr QuantLut kQ5 = make_lut(31);
constexpr QuantLut kQ6 = make_lut(63);

// Pixel writers for the span loops: the format switch is hoisted out of the pixel loop.
// Undithered 16-bit formats (the common panel case) and RGB888 are written directly; every
// other case goes through pack_pixel.
struct Writer565 {
  uint8_t* line;
  bool big_endian, bgr;
  void put(int32_t x, uint32_t r, uint32_t g, uint32_t b) const noexcept {
    const uint32_t hi = bgr ? b : r, lo = bgr ? r : b;
    const uint32_t v = (uint32_t{kQ5.v[hi]} << 11) | (uint32_t{kQ6.v[g]} << 5) | kQ5.v[lo];
    uint8_t* p = line + 2 * x;
    p[big_endian ? 0 : 1] = static_cast<uint8_t>(v >> 8);
    p[big_endian ? 1 : 0] = static_cast<uint8_t>(v & 0xFFu);
  }
};
struct Writer888 {
  uint8_t* line;
  void put(int32_t x, uint32_t r, uint32_t g, uint32_t b) const noexcept {
    uint8_t* p = line + 3 * x;
    p[0] = static_cast<uint8_t>(r);
    p[1] = static_cast<uint8_t>(g);
    p[2] = static_cast<uint8_t>(b);
  }
};
struct WriterAny {
  const SpanContext* c;
  uint8_t* line;
  int32_t y;
  void put(int32_t x, uint32_t r, uint32_t g, uint32_t b) const noexcept {
    pack_pixel(c->format, line, static_cast<uint32_t>(x),
               {static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)},
               threshold(*c, x, y));
  }
};

// Interpolation weights of the three vertices at pixel x (perspective: E_k z_k; affine: E_k),
// and their per-pixel slopes. Values < 2^61 (E_k <= area2 < 2^33, z < 2^28 + 1).
inline void weights(const ActiveTriangle& a, bool affine, int32_t x, int64_t w[3],
                    int64_t dw[3]) noexcept {
  for (int k = 0; k < 3; ++k) {
    const int64_t e = edge_at(a, k, x);
    w[k] = affine ? e : e * a.z[k];
    dw[k] = affine ? a.a16[k] : int64_t{a.a16[k]} * a.z[k];
  }
}

// Gouraud colour at pixel x: 8-bit channels with 16 fraction bits (perspective-correct).
void gouraud_at(const ActiveTriangle& a, bool affine, int32_t x, int32_t out[3]) noexcept {
  int64_t w[3], dw[3];
  weights(a, affine, x, w, dw);
  int64_t big = abs64(w[0]) + abs64(w[1]) + abs64(w[2]);
  const int sh = bit_length64(static_cast<uint64_t>(big)) > 30 ? bit_length64(static_cast<uint64_t>(big)) - 30 : 0;
  int64_t sum = 0;
  for (int k = 0; k < 3; ++k) {
    w[k] >>= sh;
    sum += w[k];
  }
  for (int c = 0; c < 3; ++c) {
    if (sum <= 0) {
      out[c] = static_cast<int32_t>(a.v.color[0][c]) * 510;
      continue;
    }
    int64_t s = 0;
    for (int k = 0; k < 3; ++k) s += w[k] * a.v.color[k][c];
    // UQ1.15 * 255 * 2 = 8-bit value with 16 fraction bits.
    out[c] = saturate<int32_t>(div_round64(s * 510, sum));
  }
}

inline uint8_t clamp8_q16(int32_t v) noexcept {
  const int32_t r = (v + 32768) >> 16;
  return static_cast<uint8_t>(r < 0 ? 0 : (r > 255 ? 255 : r));
}

template <class W>
void shade_gouraud(const SpanContext& c, const ActiveTriangle& a, int32_t x0, int32_t x1,
                   const W& out) noexcept {
  int32_t cs[3], ce[3];
  gouraud_at(a, c.affine, x0, cs);
  for (int32_t s = x0; s < x1;) {
    const int32_t e = x1 - s > kGouraudSegment ? s + kGouraudSegment : x1;
    const int32_t len = e - s;
    int32_t step[3] = {0, 0, 0};
    if (len > 1 || e < x1) {
      gouraud_at(a, c.affine, e, ce);
      for (int k = 0; k < 3; ++k) step[k] = (ce[k] - cs[k]) / len;
    }
    int32_t acc[3] = {cs[0], cs[1], cs[2]};
    for (int32_t x = s; x < e; ++x) {
      out.put(x, clamp8_q16(acc[0]), clamp8_q16(acc[1]), clamp8_q16(acc[2]));
      for (int k = 0; k < 3; ++k) acc[k] += step[k];
    }
    for (int k = 0; k < 3; ++k) cs[k] = ce[k];
    s = e;
  }
}

// The interpolated normal along a run: u(i) = u0 + i du, components < 2^31 ("Q30" units).
struct NormalRun {
  int64_t u0[3], du[3];
};

NormalRun normal_run(const ActiveTriangle& a, bool affine, int32_t x0, int32_t n) noexcept {
  int64_t w[3], dw[3];
  weights(a, affine, x0, w, dw);
  // Bring the weights (and their ends) below 2^40 so that sum(w n) fits int64.
  int64_t big = 0;
  for (int k = 0; k < 3; ++k) {
    const int64_t e = w[k] + dw[k] * (n - 1);
    if (abs64(w[k]) > big) big = abs64(w[k]);
    if (abs64(e) > big) big = abs64(e);
  }
  const int s1 = bit_length64(static_cast<uint64_t>(big)) > 40 ? bit_length64(static_cast<uint64_t>(big)) - 40 : 0;
  NormalRun r{};
  if (n <= 1)
    for (int k = 0; k < 3; ++k) dw[k] = 0;  // a one-pixel run has no slope (and no bound on it)
  for (int c = 0; c < 3; ++c) {
    int64_t u = 0, d = 0;
    for (int k = 0; k < 3; ++k) {
      u += (w[k] >> s1) * a.v.normal[k][c];
      d += (dw[k] >> s1) * a.v.normal[k][c];
    }
    r.u0[c] = u;
    r.du[c] = d;
  }
  // Then the vector below 2^30 per component at both ends.
  int64_t m = 0;
  for (int c = 0; c < 3; ++c) {
    const int64_t e = r.u0[c] + r.du[c] * (n - 1);
    if (abs64(r.u0[c]) > m) m = abs64(r.u0[c]);
    if (abs64(e) > m) m = abs64(e);
  }
  const int s2 = bit_length64(static_cast<uint64_t>(m)) > 30 ? bit_length64(static_cast<uint64_t>(m)) - 30 : 0;
  for (int c = 0; c < 3; ++c) {
    r.u0[c] = shift_right_round64(r.u0[c], s2);
    r.du[c] = shift_right_round64(r.du[c], s2);
  }
  return r;
}

// rsqrt_q(x, 60) (rsqrt.hpp) bit for bit, with the constant-shift roundings written out so
// the per-pixel path has no variable 64-bit shifts in its Newton steps (tests/unit/
// raster_span.cpp checks the equality over random inputs).
inline ScaleFactor rsqrt60(uint64_t x) noexcept {
  if (x == 0) return {0, 0};
  const int k = __builtin_clzll(x) & ~1;
  const uint32_t u = static_cast<uint32_t>((x << k) >> 32);
  uint32_t y = static_cast<uint32_t>(detail::kRsqrtSeed.v[(u >> 25) - 32]) << 15;
  for (int step = 0; step < 2; ++step) {
    const uint32_t t = static_cast<uint32_t>((umul32_wide(u, y) + (uint64_t{1} << 31)) >> 32);
    const uint32_t w = static_cast<uint32_t>((umul32_wide(t, y) + (uint64_t{1} << 29)) >> 30);
    const uint32_t z = (3u << 30) - w;
    y = static_cast<uint32_t>((umul32_wide(y, z) + (uint64_t{1} << 30)) >> 31);
  }
  return {y > (1u << 31) ? (1u << 31) : y, 32 - k / 2 - 30};
}

// mul_scale(v, 29, r, 30) with the same rounding and saturation, without its general-case
// branches: the span loop's cosines (one exact 32x32->64 product, no __aeabi_lmul on M0).
inline int32_t cos_of(int32_t v, ScaleFactor r) noexcept {
  const int sh = 29 + r.exp;
  if (sh <= 0) return mul_scale(v, 29, r, 30);
  if (sh >= 63) return 0;
  const bool neg = v < 0;
  const uint32_t mag = neg ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
  const uint64_t q = (umul32_wide(mag, r.mant) + (uint64_t{1} << (sh - 1))) >> sh;
  const int32_t m = q > static_cast<uint64_t>(INT32_MAX) ? INT32_MAX : static_cast<int32_t>(q);
  return neg ? -m : m;
}

// Modular int64 arithmetic for the forward differences below. normal_run bounds the normal
// at the run's pixels (< 2^30 per component), so every dot and |u|^2 used there fits int64,
// but the differences need not: |du| reaches 2^31 on a 2-pixel run and du.du 3 * 2^62
// (found by fuzz.raster). Modular sums are exact wherever the value used is in range.
inline int64_t wrap_add(int64_t a, int64_t b) noexcept {
  return static_cast<int64_t>(static_cast<uint64_t>(a) + static_cast<uint64_t>(b));
}
inline int64_t wrap_mul(int64_t a, int64_t b) noexcept {
  return static_cast<int64_t>(static_cast<uint64_t>(a) * static_cast<uint64_t>(b));
}
inline int64_t wrap_dot(const int64_t u[3], const int64_t v[3]) noexcept {
  return wrap_add(wrap_add(wrap_mul(u[0], v[0]), wrap_mul(u[1], v[1])), wrap_mul(u[2], v[2]));
}

inline int64_t dot_q30(const int64_t u[3], const Vec3<Q2_30>& l) noexcept {
  const int64_t v[3] = {l.x.raw, l.y.raw, l.z.raw};
  return wrap_dot(u, v);
}

template <class W>
void shade_phong_fast(const SpanContext& c, const ActiveTriangle& a, int32_t x0, int32_t x1,
                      const W& out) noexcept {
  const FastShading& fs = *c.fast;
  const int32_t n = x1 - x0;
  const NormalRun run = normal_run(a, c.affine, x0, n);
  const bool blinn = fs.model == SpecularModel::blinn;
  const int nl = fs.count;
  // Forward differences, exact in int64: dots are linear, |u|^2 quadratic.
  int64_t dl[kMaxLights], ddl[kMaxLights], dh[kMaxLights], ddh[kMaxLights];
  for (int i = 0; i < nl; ++i) {
    dl[i] = dot_q30(run.u0, fs.light[i].l);
    ddl[i] = dot_q30(run.du, fs.light[i].l);
    if (blinn) {
      dh[i] = dot_q30(run.u0, fs.light[i].h);
      ddh[i] = dot_q30(run.du, fs.light[i].h);
    }
  }
  int64_t dv = dot_q30(run.u0, fs.v), ddv = dot_q30(run.du, fs.v);
  int64_t uu = wrap_dot(run.u0, run.u0);
  const int64_t udu = wrap_dot(run.u0, run.du);
  const int64_t dudu = wrap_dot(run.du, run.du);
  int64_t d1 = wrap_add(wrap_add(udu, udu), dudu);
  const int64_t d2 = wrap_add(dudu, dudu);
  for (int32_t x = x0; x < x1; ++x) {
    if (x != x0) {  // step to x (never past the run's last pixel: the bounds hold only inside)
      for (int i = 0; i < nl; ++i) {
        dl[i] = wrap_add(dl[i], ddl[i]);
        if (blinn) dh[i] = wrap_add(dh[i], ddh[i]);
      }
      dv = wrap_add(dv, ddv);
      uu = wrap_add(uu, d1);
      d1 = wrap_add(d1, d2);
    }
    const ScaleFactor r = rsqrt60(static_cast<uint64_t>(uu < 0 ? 0 : uu));
    FastAccum acc = fast_begin(fs);
    const int32_t nv = blinn ? 0 : cos_of(static_cast<int32_t>(dv >> 31), r);
    for (int i = 0; i < nl; ++i) {
      const int32_t cl = cos_of(static_cast<int32_t>(dl[i] >> 31), r);
      if (cl > 0) {
        const int32_t u = blinn ? (1 << 30) - cos_of(static_cast<int32_t>(dh[i] >> 31), r)
                                : phong_u_q30(cl, nv, fs.light[i].lv_q30);
        fast_add(acc, fs.light[i], cl, fs.spec->lookup(u));
      }
    }
    const Rgb15 s = fast_finish(acc);
    out.put(x, to_8bit(s.r), to_8bit(s.g), to_8bit(s.b));
  }
}

// Eye position of the centre of pixel (x, y) at depth z (near / w, Q0.28).
Vec3<Q16_16> eye_at_pixel(const Viewport& vp, int32_t x, int32_t y, int32_t z) noexcept {
  const int64_t w = z > 0 ? (int64_t{vp.near_plane.raw} << 28) / z : vp.far_plane.raw;
  // (x + 0.5 - W/2) w / f = (2x + 1 - W) w 2^15 / f.raw in Q16.
  const int64_t f = vp.focal_px.raw;
  const int64_t ex = div_round64(int64_t{2 * x + 1 - vp.width} * w * 32768, f);
  const int64_t ey = div_round64(int64_t{vp.height - 2 * y - 1} * w * 32768, f);
  return {Q16_16::from_raw(saturate<int32_t>(ex)), Q16_16::from_raw(saturate<int32_t>(ey)),
          Q16_16::from_raw(saturate<int32_t>(-w))};
}

void shade_phong_general(const SpanContext& c, const ActiveTriangle& a, int32_t y, int32_t x0,
                         int32_t x1, uint8_t* line) noexcept {
  const NormalRun run = normal_run(a, c.affine, x0, x1 - x0);
  using Raw = Fixed<int32_t, 30>;
  int64_t u[3] = {run.u0[0], run.u0[1], run.u0[2]};
  for (int32_t x = x0; x < x1; ++x) {
    // |u| < 2^31 per component: halve into int32 (direction only).
    const Vec3<Raw> v{Raw::from_raw(static_cast<int32_t>(u[0] >> 1)),
                      Raw::from_raw(static_cast<int32_t>(u[1] >> 1)),
                      Raw::from_raw(static_cast<int32_t>(u[2] >> 1))};
    const Vec3<Q2_30> nrm = normalize(v);
    const Vec3<Q16_16> p = eye_at_pixel(*c.vp, x, y, depth_at(a, x));
    const Rgb15 s = shade(*c.material, *c.env, nrm, p);
    pack_pixel(c.format, line, static_cast<uint32_t>(x), {to_8bit(s.r), to_8bit(s.g), to_8bit(s.b)},
               threshold(c, x, y));
    for (int k = 0; k < 3; ++k) u[k] += run.du[k];
  }
}

}  // namespace

ScaleFactor rsqrt_q60(uint64_t x) noexcept { return rsqrt60(x); }

bool active_span(const ActiveTriangle& a, int32_t xmin, int32_t xmax, int32_t* x0,
                 int32_t* x1) noexcept {
  int64_t lo = xmin, hi = xmax;
  for (int k = 0; k < 3; ++k) {
    const int64_t r = a.r[k];
    const int64_t need = ((a.top_left >> k) & 1u) != 0 ? 0 : 1;
    const int32_t s = a.a16[k];
    if (s > 0) {
      const int64_t first = ceil_div(need - r, s);
      if (first > lo) lo = first;
    } else if (s < 0) {
      const int64_t last = floor_div(r - need, -int64_t{s});
      if (last + 1 < hi) hi = last + 1;
    } else if (r < need) {
      return false;
    }
    if (lo >= hi) return false;
  }
  *x0 = static_cast<int32_t>(lo);
  *x1 = static_cast<int32_t>(hi);
  return true;
}

int32_t depth_at(const ActiveTriangle& a, int32_t x) noexcept {
  int64_t num = 0, den = 0;
  for (int k = 0; k < 3; ++k) {
    const int64_t e = edge_at(a, k, x);
    num += e * a.z[k];
    den += e;
  }
  return den > 0 ? saturate<int32_t>(num / den) : 0;
}

void fill_run(PixelFormat f, bool dither, PixelRgb8 c, int32_t y, int32_t x0, int32_t x1,
              uint8_t* line) noexcept {
  if (x1 <= x0) return;
  if (bits_per_pixel(f) == 16 && !dither) {
    const bool be = f == PixelFormat::rgb565_be || f == PixelFormat::bgr565_be;
    const bool bgr = f == PixelFormat::bgr565_be || f == PixelFormat::bgr565_le;
    const uint32_t hi = bgr ? c.b : c.r, lo = bgr ? c.r : c.b;
    const uint32_t v = (uint32_t{kQ5.v[hi]} << 11) | (uint32_t{kQ6.v[c.g]} << 5) | kQ5.v[lo];
    const uint8_t b0 = static_cast<uint8_t>(be ? v >> 8 : v & 0xFFu);
    const uint8_t b1 = static_cast<uint8_t>(be ? v & 0xFFu : v >> 8);
    for (uint8_t* p = line + 2 * x0; p < line + 2 * x1; p += 2) {
      p[0] = b0;
      p[1] = b1;
    }
    return;
  }
  fill_span(f, c, static_cast<uint32_t>(x1 - x0), line, static_cast<uint32_t>(x0),
            static_cast<uint32_t>(y), dither);
}

uint32_t shade_span(const SpanContext& c, const ActiveTriangle& a, int32_t y, int32_t x0,
                    int32_t x1, uint8_t* line) noexcept {
  if (x1 <= x0) return 0;
  const bool fast16 = bits_per_pixel(c.format) == 16 && !c.dither;
  const bool be = c.format == PixelFormat::rgb565_be || c.format == PixelFormat::bgr565_be;
  const bool bgr = c.format == PixelFormat::bgr565_be || c.format == PixelFormat::bgr565_le;
  switch (static_cast<Shading>(a.shading)) {
    case Shading::flat: fill_run(c.format, c.dither, a.v.flat, y, x0, x1, line); break;
    case Shading::gouraud:
      if (fast16) {
        shade_gouraud(c, a, x0, x1, Writer565{line, be, bgr});
      } else if (c.format == PixelFormat::rgb888) {
        shade_gouraud(c, a, x0, x1, Writer888{line});
      } else {
        shade_gouraud(c, a, x0, x1, WriterAny{&c, line, y});
      }
      break;
    case Shading::phong:
      if (c.fast != nullptr) {
        if (fast16) {
          shade_phong_fast(c, a, x0, x1, Writer565{line, be, bgr});
        } else if (c.format == PixelFormat::rgb888) {
          shade_phong_fast(c, a, x0, x1, Writer888{line});
        } else {
          shade_phong_fast(c, a, x0, x1, WriterAny{&c, line, y});
        }
      } else {
        shade_phong_general(c, a, y, x0, x1, line);
      }
      break;
  }
  return static_cast<uint32_t>(x1 - x0);
}

}  // namespace fixel
