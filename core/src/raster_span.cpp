// Span loop: spans, depth, and flat / Gouraud / Phong shading of runs (raster_span.hpp).
#include "fixel/raster_span.hpp"

#include "fixel/recip.hpp"
#include "fixel/rsqrt.hpp"

namespace fixel {
namespace {

// Pixel stores into the line: every 16-bit pixel of a line is 2-byte aligned (lines start
// 8-byte aligned in the band, strides are even), so these are single STRH / STR even on
// Cortex-M0, which has no unaligned access (there memcpy would be a library call a pixel).
typedef uint16_t __attribute__((may_alias)) alias_u16;
typedef uint32_t __attribute__((may_alias)) alias_u32;
inline void store16(uint8_t* p, uint16_t v) noexcept { *reinterpret_cast<alias_u16*>(p) = v; }
inline void store32(uint8_t* p, uint32_t v) noexcept { *reinterpret_cast<alias_u32*>(p) = v; }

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
// The four 16-bit formats: each 8-bit channel's share of the output value, rounded to
// 5/6 bits (exactly quantize8 with kRoundThreshold), shifted into place and byte-ordered
// for a native 16-bit store, so a pixel is three loads, two ORs and one store.
// One array, red then green then blue (256 entries each), so that the pixel loop indexes all
// three from one base register: Cortex-M0 has eight low registers, and with three table
// bases its Gouraud loop spilled (29 instructions a pixel).
struct Lut565 {
  uint16_t v[3 * 256];
  constexpr uint16_t r(uint32_t i) const noexcept { return v[i]; }
  constexpr uint16_t g(uint32_t i) const noexcept { return v[256 + i]; }
  constexpr uint16_t b(uint32_t i) const noexcept { return v[512 + i]; }
};
constexpr uint16_t to_memory_order(uint32_t v, bool big_endian) noexcept {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  const bool swap = !big_endian;
#else
  const bool swap = big_endian;
#endif
  return static_cast<uint16_t>(swap ? ((v >> 8) | (v << 8)) & 0xFFFFu : v);
}
constexpr Lut565 make_565(bool big_endian, bool bgr) noexcept {
  Lut565 l{};
  for (uint32_t i = 0; i < 256; ++i) {
    const uint32_t q5 = kQ5.v[i], q6 = kQ6.v[i];
    l.v[i] = to_memory_order(bgr ? q5 : q5 << 11, big_endian);
    l.v[256 + i] = to_memory_order(q6 << 5, big_endian);
    l.v[512 + i] = to_memory_order(bgr ? q5 << 11 : q5, big_endian);
  }
  return l;
}
// Indexed by PixelFormat (rgb565_be, rgb565_le, bgr565_be, bgr565_le are 0..3).
static_assert(static_cast<int>(PixelFormat::rgb565_be) == 0 && static_cast<int>(PixelFormat::rgb565_le) == 1 &&
                  static_cast<int>(PixelFormat::bgr565_be) == 2 && static_cast<int>(PixelFormat::bgr565_le) == 3,
              "kLut565 is indexed by the 16-bit formats' enum values");
constexpr Lut565 kLut565[4] = {make_565(true, false), make_565(false, false), make_565(true, true),
                               make_565(false, true)};

struct Writer565 {
  uint8_t* line;
  const Lut565* lut;
  __attribute__((always_inline)) void put(int32_t x, uint32_t r, uint32_t g, uint32_t b) const noexcept {
    const uint16_t v = static_cast<uint16_t>(lut->r(r) | lut->g(g) | lut->b(b));
    store16(line + 2 * x, v);
  }
  // n >= 1 pixels from x: channels 8.16 (+ 0.5 folded in) stepped linearly. The values stay in
  // [0, 256 << 16) (shade_gouraud), so unsigned modular steps are exact and index directly;
  // green and blue carry their table's offset (256 and 512 entries) in the integer part.
  void run(int32_t x, int32_t n, uint32_t r, uint32_t g, uint32_t b, uint32_t dr, uint32_t dg,
           uint32_t db) const noexcept {
    const uint16_t* t = lut->v;
    g += 256u << 16;
    b += 512u << 16;
    uint8_t* p = line + 2 * x;
    uint8_t* const end = p + 2 * n;
    do {  // n >= 1 (every caller): the test at the bottom, one branch a pixel
      const uint16_t v = static_cast<uint16_t>(t[r >> 16] | t[g >> 16] | t[b >> 16]);
      store16(p, v);
      r += dr;
      g += dg;
      b += db;
      p += 2;
    } while (p != end);
  }
};

// The generic linear run for the writers without a specialised one.
template <class W>
inline void run_of(const W& out, int32_t x, int32_t n, uint32_t r, uint32_t g, uint32_t b, uint32_t dr,
                   uint32_t dg, uint32_t db) noexcept {
  for (int32_t i = 0; i < n; ++i) {
    out.put(x + i, r >> 16, g >> 16, b >> 16);
    r += dr;
    g += dg;
    b += db;
  }
}
inline void run_of(const Writer565& out, int32_t x, int32_t n, uint32_t r, uint32_t g, uint32_t b,
                   uint32_t dr, uint32_t dg, uint32_t db) noexcept {
  out.run(x, n, r, g, b, dr, dg, db);
}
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

// Gouraud colour along a row from the entry's planes (raster_active.hpp): the colour
// numerators N_c and the denominator D are affine, so the perspective-correct colour at a
// pixel is N_c / D: D and N_c scaled to 16 bits, one reciprocal, three products. Precision:
// N_c keeps 16 bits of D's scale, the reciprocal 16: within 0.01/255 of N_c / D. Colours
// come out as 8-bit values with 16 fraction bits in [0, 255 << 16].
// Inlining GouraudEval::at (called twice a span) pays at -O2 (S1 Gouraud: x86-64 -5.6
// instructions a pixel, Cortex-M3 -2.7 %) but not at -Os (Cortex-M0: no faster, 1.5 KB larger),
// where it is left to the compiler.
#if defined(__OPTIMIZE_SIZE__)
#define FIXEL_GOURAUD_AT_INLINE
#else
#define FIXEL_GOURAUD_AT_INLINE __attribute__((always_inline))
#endif

struct GouraudEval {
  uint32_t nr, ng, nb, nd;  // N_r, N_g, N_b, D at x0 (modulo 2^32)
  uint32_t dr, dg, db, dd;  // their steps per pixel
  int gs;                   // the entry's d_shift

  void init(const ActiveTriangle& t, int32_t x0, int32_t y) noexcept {
    const Plane* p = t.v.gouraud;
    nr = plane_at(p[0], t, x0, y);
    ng = plane_at(p[1], t, x0, y);
    nb = plane_at(p[2], t, x0, y);
    nd = plane_at(p[3], t, x0, y);
    dr = static_cast<uint32_t>(p[0].dx);
    dg = static_cast<uint32_t>(p[1].dx);
    db = static_cast<uint32_t>(p[2].dx);
    dd = static_cast<uint32_t>(p[3].dx);
    gs = t.d_shift;
  }

  // One channel from its numerator n and the reciprocal r of D, both scaled by 2^-shr 2^shl.
  template <bool kShiftLeft>
  static int32_t channel(uint32_t n, int shr, int shl, uint32_t r) noexcept {
    if (static_cast<int32_t>(n) < 0) return 0;  // N_c in [0, D] at covered pixels
    const uint32_t nn = kShiftLeft ? (n >> shr) << shl : n >> shr;
    // nn r <= 2^31 + a little (the fraction N / D in Q.31); >> 15 then * 255: 8 bits + 16
    // fraction bits (modular where N exceeds D, which only a degenerate entry does).
    const uint32_t v = ((nn * r) >> 15) * 255u;
    return static_cast<int32_t>(v > (255u << 16) ? 255u << 16 : v);
  }

  // The reciprocal of a positive D with the entry's common shift gs: (D >> gs) clamped to
  // [2^14, 2^16) (it is in [2^14, 2^16] at covered pixels), then 2^31 / it in (2^15, 2^17].
  static uint32_t recip_shifted(uint32_t den, int gs) noexcept {
    uint32_t q = den >> gs;
    q = q > 0xFFFFu ? 0xFFFFu : (q < (1u << 14) ? 1u << 14 : q);
    return q >= (1u << 15) ? recip31(q) : recip31(q << 1) << 1;
  }

  // The colour dx pixels right of x0.
  FIXEL_GOURAUD_AT_INLINE void at(int32_t dx, int32_t out[3]) const noexcept {
    const uint32_t u = static_cast<uint32_t>(dx);
    const int32_t den = static_cast<int32_t>(nd + dd * u);
    if (den <= 0) {  // cannot happen at a covered pixel (D > 0 there); keeps the maths defined
      out[0] = out[1] = out[2] = 0;
      return;
    }
    uint32_t q = static_cast<uint32_t>(den);
    // Written out per channel: -O2 does not unroll a 3-trip loop over arrays.
    if (gs != kNoDShift) {  // the entry's common shift: D >> gs in [2^14, 2^16]
      const uint32_t r = recip_shifted(q, gs);
      out[0] = channel<false>(nr + dr * u, gs, 0, r);
      out[1] = channel<false>(ng + dg * u, gs, 0, r);
      out[2] = channel<false>(nb + db * u, gs, 0, r);
      return;
    }
    const int sh = 16 - clz32_nonzero(q);  // bits(D) - 16
    const int shr = sh > 0 ? sh : 0, shl = sh < 0 ? -sh : 0;
    q = (q >> shr) << shl;          // [2^15, 2^16)
    const uint32_t r = recip31(q);  // (2^15, 2^16]
    out[0] = channel<true>(nr + dr * u, shr, shl, r);
    out[1] = channel<true>(ng + dg * u, shr, shl, r);
    out[2] = channel<true>(nb + db * u, shr, shl, r);
  }
};

// (e - s) / n rounded toward zero, approximately and without a division (n <= 16): the
// linear steps between two exact colours. |e - s| <= 255 << 16, so the product fits 32 bits.
struct Rcp16 {
  uint32_t v[kGouraudSegment + 1];  // floor(2^16 / n); v[0] unused
};
constexpr Rcp16 make_rcp16() noexcept {
  Rcp16 t{};
  for (uint32_t n = 1; n <= static_cast<uint32_t>(kGouraudSegment); ++n) t.v[n] = 65536u / n;
  return t;
}
constexpr Rcp16 kRcp16 = make_rcp16();
// A call at -Os, as GCC chose with three span writers to instantiate: with two it inlined
// this into the Gouraud span loop, which then took 1.6 instructions a pixel more (Cortex-M0).
#if defined(__OPTIMIZE_SIZE__)
__attribute__((noinline))
#endif
inline int32_t step_toward_zero(int32_t s, int32_t e, int32_t n) noexcept {
  const int32_t diff = e - s;
  const uint32_t m = diff < 0 ? 0u - static_cast<uint32_t>(diff) : static_cast<uint32_t>(diff);
  const int32_t q = static_cast<int32_t>(((m >> 8) * kRcp16.v[n]) >> 8);  // <= |diff| / n
  return diff < 0 ? -q : q;
}

// A channel in 8.16 rounded to its 8 bits (+ 0.5).
inline uint32_t round8(int32_t v) noexcept { return static_cast<uint32_t>(v + 32768) >> 16; }

// shade_gouraud for the common case, written straight: an entry with its common shift
// (d_shift) and a span of at most kGouraudSegment pixels, so one segment: exact at both ends,
// linear between (n >= 3), the same values as the general loop below. S1 Gouraud: nearly
// every span; host -5.9 instructions a covered pixel, and on Cortex-M0 -9.
template <class W>
__attribute__((always_inline)) inline void shade_gouraud_short(const ActiveTriangle& a, int32_t y, int32_t x0,
                                                             int32_t n, const W& out) noexcept {
  const Plane* p = a.v.gouraud;
  const int gs = a.d_shift;
  const uint32_t nr = plane_at(p[0], a, x0, y), ng = plane_at(p[1], a, x0, y);
  const uint32_t nb = plane_at(p[2], a, x0, y), nd = plane_at(p[3], a, x0, y);
  // GouraudEval::at: D <= 0 cannot happen at a covered pixel; it gives 0 (r = 0 does).
  auto rcp = [gs](uint32_t den) {
    return static_cast<int32_t>(den) > 0 ? GouraudEval::recip_shifted(den, gs) : 0u;
  };
  auto ch = [gs](uint32_t num, uint32_t r) { return GouraudEval::channel<false>(num, gs, 0, r); };
  const uint32_t r0 = rcp(nd);
  const int32_t sr = ch(nr, r0), sg = ch(ng, r0), sb = ch(nb, r0);
  if (n == 1) {
    out.put(x0, round8(sr), round8(sg), round8(sb));
    return;
  }
  const uint32_t m = static_cast<uint32_t>(n - 1);  // the last pixel
  const uint32_t r1 = rcp(nd + static_cast<uint32_t>(p[3].dx) * m);
  const int32_t er = ch(nr + static_cast<uint32_t>(p[0].dx) * m, r1);
  const int32_t eg = ch(ng + static_cast<uint32_t>(p[1].dx) * m, r1);
  const int32_t eb = ch(nb + static_cast<uint32_t>(p[2].dx) * m, r1);
  if (n == 2) {
    out.put(x0, round8(sr), round8(sg), round8(sb));
    out.put(x0 + 1, round8(er), round8(eg), round8(eb));
    return;
  }
  const int32_t k = n - 1;
  auto u = [](int32_t v) { return static_cast<uint32_t>(v); };
  run_of(out, x0, n, u(sr + 32768), u(sg + 32768), u(sb + 32768), u(step_toward_zero(sr, er, k)),
         u(step_toward_zero(sg, eg, k)), u(step_toward_zero(sb, eb, k)));
}

// Exact (perspective-correct) at the ends of segments of at most kGouraudSegment pixels
// and at the span's last pixel, linear between; the steps are truncated toward zero, so
// every value stays between two exact ones and no clamping is needed.
template <class W>
void shade_gouraud(const ActiveTriangle& a, int32_t y, int32_t x0, int32_t x1,
                   const W& out) noexcept {
  if (a.d_shift != kNoDShift && x1 - x0 <= kGouraudSegment) {
    shade_gouraud_short(a, y, x0, x1 - x0, out);
    return;
  }
  GouraudEval g;
  g.init(a, x0, y);
  int32_t cs[3], ce[3];
  g.at(0, cs);
  auto put8 = [&out](int32_t x, const int32_t c[3]) { out.put(x, round8(c[0]), round8(c[1]), round8(c[2])); };
  if (x1 - x0 <= 2) {  // a third of S1's spans (5.2 pixels on average): each pixel exact, no steps
    put8(x0, cs);
    if (x1 - x0 == 2) {
      g.at(1, ce);
      put8(x0 + 1, ce);
    }
    return;
  }
  for (int32_t s = x0; s < x1;) {
    const bool last = x1 - s <= kGouraudSegment;
    const int32_t e = last ? x1 - 1 : s + kGouraudSegment;  // the next exact value's pixel
    const int32_t n = e - s;                                // steps to it
    int32_t step[3] = {0, 0, 0};
    if (n > 0) {
      g.at(e - x0, ce);
      for (int k = 0; k < 3; ++k) step[k] = step_toward_zero(cs[k], ce[k], n);
    } else {
      for (int k = 0; k < 3; ++k) ce[k] = cs[k];
    }
    const int32_t stop = last ? x1 : e;
    // + 0.5 folded in: the writers take the rounded 8 bits as acc >> 16.
    auto u = [](int32_t v) { return static_cast<uint32_t>(v); };
    run_of(out, s, stop - s, u(cs[0] + 32768), u(cs[1] + 32768), u(cs[2] + 32768), u(step[0]),
           u(step[1]), u(step[2]));
    for (int k = 0; k < 3; ++k) cs[k] = ce[k];
    s = stop;
  }
}

// The interpolated normal along a run: u(i) = u0 + i du, from the entry's normal planes
// (raster_active.hpp): components < 2^29 at covered pixels, and so the step too when the run
// has a second pixel (0 otherwise).
struct NormalRun {
  int32_t u0[3], du[3];
  int64_t dudu;  // du.du (modulo 2^64), from the entry
};

// Written out per component (-O2 does not unroll 3-trip loops; this runs once per span).
inline NormalRun normal_run(const ActiveTriangle& a, int32_t y, int32_t x0, int32_t n) noexcept {
  const Plane* p = a.v.phong.normal;
  auto at = [&](int c) __attribute__((always_inline)) {  // mod 2^32; a call a component at -Os
    return static_cast<int32_t>(plane_at(p[c], a, x0, y));
  };
  if (n <= 1) return {{at(0), at(1), at(2)}, {0, 0, 0}, 0};
  const uint64_t dd = (uint64_t{a.v.phong.dudu_hi} << 32) | a.v.phong.dudu_lo;
  return {{at(0), at(1), at(2)}, {p[0].dx, p[1].dx, p[2].dx}, static_cast<int64_t>(dd)};
}

// The cosines' common factor at one pixel, from |u|^2 (Q60, u in Q30 units): with the even
// shift k that puts |u|^2 << k in [2^62, 2^64), u' = u 2^(k/2) has |u'| in [2^31, 2^32), so
// a dot d = u.l (Q60, |l| = 1 in Q2.30) gives d' = d 2^(k/2) >> 32 = d >> shift with
// |d'| <= |l| <= 2^30 + 2 and 30 significant bits, and cos = d' mant / 2^29 in Q2.30.
struct CosScale {
  int32_t mant;  // 2^61 / |u'| (rsqrt_mant_q29 of the top 32 bits of |u'|^2); 0: no direction
  int shift;     // 32 - k / 2, in [2, 30]
};
__attribute__((always_inline)) inline CosScale cos_scale(int64_t len2_q60) noexcept {
  const uint64_t x = static_cast<uint64_t>(len2_q60);
  // Covered pixels have |u|^2 < 3 * 2^58 (components < 2^29). Below 4 (or negative: a
  // modular difference on a degenerate entry) or from 2^60 on there is no usable direction:
  // every cosine is 0 (mant 0).
  if (x - 4u >= (uint64_t{1} << 60) - 4u) return {0, 2};
#if FIXEL_64BIT
  const int k = clz64(x) & ~1;  // [4, 60]
  const uint32_t top = static_cast<uint32_t>((x << k) >> 32);
#else  // the same on 32-bit halves (no 64-bit shift by a variable: a library call on M0)
  const uint32_t hi = static_cast<uint32_t>(x >> 32), lo = static_cast<uint32_t>(x);
  int k = 0;
  uint32_t top = 0;
  if (hi != 0) {  // hi < 2^28: k in [4, 30]
    k = even_clz32(hi);
    top = (hi << k) | (lo >> (32 - k));
  } else {  // lo >= 4: k in [32, 60]
    const int k2 = even_clz32(lo);
    k = 32 + k2;
    top = lo << k2;
  }
#endif
  return {static_cast<int32_t>(rsqrt_mant_q29(top)), 32 - k / 2};
}
// dot / |u| in Q2.30 (rounded half up) for a dot (Q60) of u with a unit Q2.30 vector. A dot
// outside |u| |l| (a degenerate entry) gives some value modulo 2^32, without UB.
__attribute__((always_inline)) inline int32_t cos_at(int64_t dot_q60, CosScale s) noexcept {
  const int32_t d = static_cast<int32_t>(low32_shr(static_cast<uint64_t>(dot_q60), s.shift));
  return static_cast<int32_t>((smul32_wide(d, s.mant) + (int64_t{1} << 28)) >> 29);
}

// Modular int64 arithmetic for the forward differences below. The normal's components are
// int32 (< 2^29 at the run's pixels), so every product is one exact 32x32->64 multiply
// (smul32_wide: no __aeabi_lmul on Cortex-M0) and every dot and |u|^2 used fits int64, but
// the differences need not: on a degenerate entry |du| reaches 2^31 and du.du 3 * 2^62
// (found by fuzz.raster). Modular sums are exact wherever the value used is in range.
inline int64_t wrap_add(int64_t a, int64_t b) noexcept {
  return static_cast<int64_t>(static_cast<uint64_t>(a) + static_cast<uint64_t>(b));
}
inline int64_t wrap_dot(const int32_t u[3], const int32_t v[3]) noexcept {
  return wrap_add(wrap_add(smul32_wide(u[0], v[0]), smul32_wide(u[1], v[1])), smul32_wide(u[2], v[2]));
}

__attribute__((always_inline)) inline int64_t dot_q30(const int32_t u[3], const Vec3<Q2_30>& l) noexcept {
  const int32_t v[3] = {l.x.raw, l.y.raw, l.z.raw};
  return wrap_dot(u, v);
}

// 1 - N.H for Blinn, modulo 2^32 (no overflow when a degenerate entry's cosine is far out).
__attribute__((always_inline)) inline int32_t blinn_u_q30(int32_t nh_q30) noexcept {
  return static_cast<int32_t>((1u << 30) - static_cast<uint32_t>(nh_q30));
}

// One light, the common case: the same arithmetic as the loop below with every difference in
// a register (the general loop keeps them in arrays).
template <bool kBlinn, class W>
void shade_phong_one_light(const FastShading& fs, const NormalRun& run, int32_t x0, int32_t x1,
                           const W& out) noexcept {
  const FastLight& lt = fs.light[0];
  const SpecCursor spec = fs.spec->cursor();
  int64_t dl = dot_q30(run.u0, lt.l);
  int64_t dx = dot_q30(run.u0, kBlinn ? lt.h : fs.v);  // N.H (Blinn) or N.V (Phong)
  int64_t uu = wrap_dot(run.u0, run.u0);
  // The differences only when there is a second pixel (slivers give many one-pixel spans).
  int64_t ddl = 0, ddx = 0, d1 = 0, d2 = 0;
  if (x1 - x0 > 1) {
    ddl = dot_q30(run.du, lt.l);
    ddx = dot_q30(run.du, kBlinn ? lt.h : fs.v);
    const int64_t udu = wrap_dot(run.u0, run.du);
    d1 = wrap_add(wrap_add(udu, udu), run.dudu);
    d2 = wrap_add(run.dudu, run.dudu);
  }
  const uint32_t b0 = fs.base8[0], b1 = fs.base8[1], b2 = fs.base8[2];
  const int32_t cl_spec = kBlinn ? 0 : fs.cl_spec;  // Phong: no specular below (FastShading)
  for (int32_t x = x0;;) {
    uint32_t c[3] = {b0, b1, b2};  // U8.16
    // N.L <= 0 gives cos <= 0: no rsqrt is needed for the base alone.
    if (dl > 0) {
      const CosScale s = cos_scale(uu);
      const int32_t cl = cos_at(dl, s);
      if (cl > 0) {
        add_diffuse8(c, lt, cl);
        if (cl >= cl_spec) {
          const int32_t cx = cos_at(dx, s);
          const uint32_t sp =
              kBlinn ? spec(blinn_u_q30(cx)) : spec(phong_u_wide(cl, cx, lt.lv_q30));
          if (sp != 0) add_specular8(c, lt, sp);
        }
      }
    }
    finish8(c);
    out.put(x, c[0], c[1], c[2]);
    if (++x == x1) break;
    // Step to x (never past the run's last pixel: the bounds hold only inside).
    dl = wrap_add(dl, ddl);
    dx = wrap_add(dx, ddx);
    uu = wrap_add(uu, d1);
    d1 = wrap_add(d1, d2);
  }
}

// Not inlined into shade_span: its registers and frame would burden the Gouraud case there
// (S1 Gouraud +5 instructions a pixel on the host when it was).
template <class W>
__attribute__((noinline)) void shade_phong_fast(const SpanContext& c, const ActiveTriangle& a, int32_t y,
                                                int32_t x0, int32_t x1, const W& out) noexcept {
  const FastShading& fs = *c.fast;
  const int32_t n = x1 - x0;
  const NormalRun run = normal_run(a, y, x0, n);
  const bool blinn = fs.model == SpecularModel::blinn;
  const int nl = fs.count;
  if (nl == 1) {
    if (blinn) {
      shade_phong_one_light<true>(fs, run, x0, x1, out);
    } else {
      shade_phong_one_light<false>(fs, run, x0, x1, out);
    }
    return;
  }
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
  int64_t d1 = wrap_add(wrap_add(udu, udu), run.dudu);
  const int64_t d2 = wrap_add(run.dudu, run.dudu);
  const SpecCursor spec = fs.spec->cursor();
  const uint32_t b0 = fs.base8[0], b1 = fs.base8[1], b2 = fs.base8[2];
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
    const CosScale s = cos_scale(uu);
    uint32_t acc[3] = {b0, b1, b2};  // U8.16
    const int32_t nv = blinn ? 0 : cos_at(dv, s);
    for (int i = 0; i < nl; ++i) {
      const int32_t cl = cos_at(dl[i], s);
      if (cl > 0) {
        const FastLight& lt = fs.light[i];
        add_diffuse8(acc, lt, cl);
        const uint32_t sp =
            blinn ? spec(blinn_u_q30(cos_at(dh[i], s))) : spec(phong_u_wide(cl, nv, lt.lv_q30));
        if (sp != 0) add_specular8(acc, lt, sp);
      }
    }
    finish8(acc);
    out.put(x, acc[0], acc[1], acc[2]);
  }
}

// Eye position of the centre of pixel (x, y) at depth z (near / w, Q0.28).
Vec3<Q16_16> eye_at_pixel(const Viewport& vp, int32_t x, int32_t y, int32_t z) noexcept {
  // The same integers as the plain 64-bit expressions, without library products or
  // divisions where the operands fit 32 bits (always, for depths on screen).
  const int64_t w = z > 0 ? div64_den32(int64_t{vp.near_plane.raw} << 28, z) : vp.far_plane.raw;
  // (x + 0.5 - W/2) w / f = (2x + 1 - W) w 2^15 / f.raw in Q16.
  const int64_t f = vp.focal_px.raw;
  auto times_w = [w](int32_t c) {
    return (w >= INT32_MIN && w <= INT32_MAX ? smul32_wide(c, static_cast<int32_t>(w)) : c * w) * 32768;
  };
  const int64_t ex = div_round64_den32(times_w(2 * x + 1 - vp.width), f);
  const int64_t ey = div_round64_den32(times_w(vp.height - 2 * y - 1), f);
  return {Q16_16::from_raw(saturate<int32_t>(ex)), Q16_16::from_raw(saturate<int32_t>(ey)),
          Q16_16::from_raw(saturate<int32_t>(-w))};
}

void shade_phong_general(const SpanContext& c, const ActiveTriangle& a, int32_t y, int32_t x0,
                         int32_t x1, uint8_t* line) noexcept {
  const NormalRun run = normal_run(a, y, x0, x1 - x0);
  using Raw = Fixed<int32_t, 30>;
  int64_t u[3] = {run.u0[0], run.u0[1], run.u0[2]};  // |u| < 2^31 per component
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

uint32_t span_rsqrt_mant(uint32_t u) noexcept {
  return rsqrt_mant_q29(u);
}
int32_t span_cos_q30(int64_t dot_q60, int64_t len2_q60) noexcept {
  return cos_at(dot_q60, cos_scale(len2_q60));
}

int32_t depth_at(const ActiveTriangle& a, int32_t x) noexcept {
  int64_t e[3];
  edge_values(a, x, e);
  int64_t num = 0, den = 0;
  for (int k = 0; k < 3; ++k) {
    num += smul64x32(e[k], a.z[k]);
    den += e[k];
  }
  // den = area2 (< 2^32 for any triangle a target holds): a 64 / 32 division, exact.
  return den > 0 ? saturate<int32_t>(div64_den32(num, den)) : 0;
}

int32_t depth_step(const ActiveTriangle& a) noexcept {
  int64_t e[3];
  int32_t de[3];
  edge_values(a, 0, e);
  edge_steps(a, de);
  const int64_t area = e[0] + e[1] + e[2];  // sum of the edge functions: area2 everywhere
  int64_t dz = 0;
  for (int k = 0; k < 3; ++k) dz += smul32_wide(de[k], static_cast<int32_t>(a.z[k]));  // z < 2^28
  return area > 0 ? saturate<int32_t>(div_round64_den32(dz, area)) : 0;
}

void fill_run(PixelFormat f, bool dither, PixelRgb8 c, int32_t y, int32_t x0, int32_t x1,
              uint8_t* line) noexcept {
  if (x1 <= x0) return;
  if (static_cast<int>(f) < 4 && !dither) {  // the four 16-bit formats (kLut565's order)
    const Lut565& l = kLut565[static_cast<int>(f)];
    const uint16_t v = static_cast<uint16_t>(l.r(c.r) | l.g(c.g) | l.b(c.b));
    uint8_t* p = line + 2 * x0;
    uint8_t* const end = line + 2 * x1;
    if ((reinterpret_cast<uintptr_t>(p) & 2u) != 0 && p != end) {  // to a 4-byte boundary
      store16(p, v);
      p += 2;
    }
    const uint32_t vv = uint32_t{v} | (uint32_t{v} << 16);  // two pixels, either byte order
    for (; end - p >= 4; p += 4) store32(p, vv);
    if (p != end) store16(p, v);
    return;
  }
  fill_span(f, c, static_cast<uint32_t>(x1 - x0), line, static_cast<uint32_t>(x0),
            static_cast<uint32_t>(y), dither);
}

// RGB888 has its own pixel writer where the build optimises for speed; at -Os (the Cortex-M0
// build, whose panels take 16-bit pixels) it goes through pack_pixel instead, which keeps
// one Gouraud and one Phong span loop (about 2.8 KB) out of the code.
#if defined(__OPTIMIZE_SIZE__)
constexpr bool kWriter888 = false;
#else
constexpr bool kWriter888 = true;
#endif

SpanContext make_span_context(PixelFormat format, bool dither, bool affine, const Viewport* vp,
                              const Material* material, const LightingEnv* env,
                              const FastShading* fast) noexcept {
  SpanContext c{format, dither, affine, vp, material, env, fast, SpanWriter::any, nullptr};
  if (bits_per_pixel(format) == 16 && !dither) {
    c.writer = SpanWriter::rgb16;
    c.lut = &kLut565[static_cast<int>(format)];
  } else if (kWriter888 && format == PixelFormat::rgb888) {
    c.writer = SpanWriter::rgb888;
  }
  return c;
}

uint32_t shade_span(const SpanContext& c, const ActiveTriangle& a, int32_t y, int32_t x0,
                    int32_t x1, uint8_t* line) noexcept {
  if (x1 <= x0) return 0;
  const Lut565* lut = static_cast<const Lut565*>(c.lut);
  switch (static_cast<Shading>(a.shading)) {
    // A mode compiled out (fixel/config.hpp) never gets here (the renderer refuses its
    // scene); `if constexpr` keeps its span loops out of the link.
    case Shading::flat:
      if constexpr (config::kShadingFlat) fill_run(c.format, c.dither, a.v.flat, y, x0, x1, line);
      break;
    case Shading::gouraud:
      if constexpr (!config::kShadingGouraud) {
      } else if (c.writer == SpanWriter::rgb16) {
        shade_gouraud(a, y, x0, x1, Writer565{line, lut});
      } else if (c.writer == SpanWriter::rgb888) {
        if constexpr (kWriter888) shade_gouraud(a, y, x0, x1, Writer888{line});
      } else {
        shade_gouraud(a, y, x0, x1, WriterAny{&c, line, y});
      }
      break;
    case Shading::phong:
      if constexpr (!config::kShadingPhong) {
      } else if (c.fast != nullptr) {
        if (c.writer == SpanWriter::rgb16) {
          shade_phong_fast(c, a, y, x0, x1, Writer565{line, lut});
        } else if (c.writer == SpanWriter::rgb888) {
          if constexpr (kWriter888) shade_phong_fast(c, a, y, x0, x1, Writer888{line});
        } else {
          shade_phong_fast(c, a, y, x0, x1, WriterAny{&c, line, y});
        }
      } else {
        shade_phong_general(c, a, y, x0, x1, line);
      }
      break;
  }
  return static_cast<uint32_t>(x1 - x0);
}

}  // namespace fixel
