// Gouraud spans: N/D colours from the entry's planes, exact at segment ends, linear between.
// Part of the span loop's one translation unit (raster/span.cpp includes it): internal
// linkage, so that the writers and evaluators inline into the span loops.
#pragma once

#include "span_writers.hpp"
#include "fixel/recip.hpp"

namespace fixel {
namespace {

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

}  // namespace
}  // namespace fixel
