// set_planes: the shading inputs of an active entry as affine functions of the pixel
// (raster_active.hpp).
#include "fixel/raster_active.hpp"

namespace fixel {
namespace {

// round(v / 2^s) modulo 2^32, s in [1, 63], and v + 2^(s-1) does not overflow.
int32_t round_wrap(int64_t v, int s) noexcept {
#if FIXEL_ARM_BASELINE
  // Only the low word is kept, so it comes from 32-bit shifts of the halves: Cortex-M0 would
  // call __aeabi_llsl and __aeabi_lasr for the 64-bit shifts (twelve a triangle). Same value.
  const uint64_t w = static_cast<uint64_t>(v) + shl64(1, s - 1);
  if (s < 32) return static_cast<int32_t>(low32_shr(w, s));
  return static_cast<int32_t>(static_cast<uint32_t>(w >> 32)) >> (s - 32);  // arithmetic (GCC, Clang)
#else
  return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>((v + (int64_t{1} << (s - 1))) >> s)));
#endif
}

// round_wrap for s > 0, v * 2^-s modulo 2^32 for s <= 0 (s in [-63, 63]; set_planes' sums
// are below 2^62).
int32_t scale_wrap(int64_t v, int s) noexcept {
  if (s <= 0) return -s < 32 ? static_cast<int32_t>(static_cast<uint32_t>(v) << -s) : 0;
  return round_wrap(v, s);
}

// D is affine, so over the triangle it lies between its vertex values area2 w_k / 2^sh
// (w_k: the denominator's weights, < 2^30; sh > 0). A common shift that brings the largest
// into [2^15, 2^16) keeps the smallest >= 2^14 + 2^8 when the vertex depths differ by less
// than a factor of about 2 (nearly always).
void set_d_shift(ActiveTriangle& a, int64_t area, const int32_t w[3], int sh) noexcept {
  int64_t dmin = INT64_MAX, dmax = 0;
  for (int k = 0; k < 3; ++k) {
    const int64_t dk = (area >= INT32_MIN && area <= INT32_MAX ? smul32_wide(static_cast<int32_t>(area), w[k])
                                                              : area * w[k]) >> sh;
    dmin = dk < dmin ? dk : dmin;
    dmax = dk > dmax ? dk : dmax;
  }
  const int gs = bit_length64(static_cast<uint64_t>(dmax)) - 16;
  if (gs >= 0 && gs < 31 && (dmin >> gs) >= (1 << 14) + (1 << 8)) a.d_shift = static_cast<uint8_t>(gs);
}

}  // namespace

// With E_k(x, y) = 16 A_k x + 16 B_k y + E_k(0, 0) exact (int64) and weights a_k = zeta_k
// attr_k (zeta_k in Q0.15, < 2^15, so |a_k| <= 2^30), plane value = sum(E_k a_k) / 2^s with
// s = bits(area2) + 1: since sum(E_k) = area2 and |attr| <= 2^15 that is < 2^29 at covered
// pixels. The origin is the pixel under vertex 0, where |E_k| <= area2 + 8 (|A_k| + |B_k|),
// so the int64 sums cannot overflow once the weights drop t bits (bm - 31 below; t > 0 only
// for triangles far larger than any screen). The coefficients are rounded to nearest, so a
// value d pixels from the origin is within (1 + d) / 2 units (2^-29 of full scale) of exact.
void set_planes(ActiveTriangle& a, const ScreenTriangle& s, const int32_t attr[3][4], int count,
                bool affine, Plane* out) noexcept {
  set_planes(a, s, make_edges(s), attr, count, affine, out);
}

void set_planes(ActiveTriangle& a, const ScreenTriangle& s, const TriangleEdges& e,
                const int32_t attr[3][4], int count, bool affine, Plane* out) noexcept {
  const int32_t ox = s.v[0].x_q4 >> 4, oy = s.v[0].y_q4 >> 4;  // arithmetic: floor
  a.ox = static_cast<int16_t>(ox);
  a.oy = static_cast<int16_t>(oy);
  a.d_shift = kNoDShift;  // set_d_shift may set it (Gouraud)
  uint32_t zmax = 1;
  for (int k = 0; k < 3; ++k) zmax = s.v[k].z.raw > zmax ? s.v[k].z.raw : zmax;
  const int zb = bit_length64(zmax);
  int64_t eo[3], ea[3], eb[3];
  uint64_t m = 0;
  for (int k = 0; k < 3; ++k) {
    ea[k] = int64_t{e.e[k].a} * 16;
    eb[k] = int64_t{e.e[k].b} * 16;
    // E_k at the origin's centre (< 2^15 in Q.4): two exact 32x32->64 products.
    eo[k] = smul32_wide_small(static_cast<int32_t>(pixel_centre_q4(ox)), e.e[k].a) +
            smul32_wide_small(static_cast<int32_t>(pixel_centre_q4(oy)), e.e[k].b) + e.e[k].c;
    // Only E at the origin can reach 2^31 (t > 0): |16 A|, |16 B| < 2^21 never set t.
    const uint64_t mk = magnitude64(eo[k]);
    m = mk > m ? mk : m;
  }
  const int64_t area = eo[0] + eo[1] + eo[2];  // sum of the edge functions, everywhere
  const int bm = bit_length64(m);
  const int t = bm > 31 ? bm - 31 : 0;
  const int sh = bit_length64(magnitude64(area)) + 1 - t;
  uint32_t zeta[3];
  for (int k = 0; k < 3; ++k) zeta[k] = (1u << 15) - 1u;
  if (!affine && zb > 15) {
    for (int k = 0; k < 3; ++k) zeta[k] = s.v[k].z.raw >> (zb - 15);
  } else if (!affine) {
    for (int k = 0; k < 3; ++k) zeta[k] = s.v[k].z.raw << (15 - zb);
  }
  // Plane i = sum over k of E_k(origin / per x / per y) * w_ki, w_ki = attr_ki zeta_k >> t.
  if (t == 0) {  // every E term below 2^31 (any on-screen triangle): 32x32->64 products
    // The steps' coefficients sum to zero (sum A_k = sum B_k = 0), so sum(16 A_k w_k) =
    // 16 A_1 (w_1 - w_0) + 16 A_2 (w_2 - w_0): seven exact products a plane, not nine.
    // |w| < 2^30, so the differences fit int32; E is small on small triangles (the cheap
    // operand of smul32_wide_small).
    int32_t eo32[3];
    for (int k = 0; k < 3; ++k) eo32[k] = static_cast<int32_t>(eo[k]);
    const int32_t a1 = static_cast<int32_t>(ea[1]), a2 = static_cast<int32_t>(ea[2]);
    const int32_t b1 = static_cast<int32_t>(eb[1]), b2 = static_cast<int32_t>(eb[2]);
    // Here sh = bits(area2) + 1 > 0: the rounding shift. After the loop w holds the last
    // plane's weights (Gouraud: the denominator's, for d_shift below).
    int32_t w[3];
    for (int i = 0; i < count; ++i) {
      for (int k = 0; k < 3; ++k) w[k] = attr[k][i] * static_cast<int32_t>(zeta[k]);  // < 2^30
      const int64_t v = smul32_wide_small(w[0], eo32[0]) + smul32_wide_small(w[1], eo32[1]) +
                        smul32_wide_small(w[2], eo32[2]);
      const int32_t w10 = w[1] - w[0], w20 = w[2] - w[0];
      const int64_t dx = smul32_wide_small(w10, a1) + smul32_wide_small(w20, a2);
      const int64_t dy = smul32_wide_small(w10, b1) + smul32_wide_small(w20, b2);
      out[i] = {round_wrap(v, sh), round_wrap(dx, sh), round_wrap(dy, sh)};
    }
    if (count == 4) set_d_shift(a, area, w, sh);
  } else {
    for (int i = 0; i < count; ++i) {
      int64_t v = 0, dx = 0, dy = 0;
      for (int k = 0; k < 3; ++k) {
        const int64_t w = (int64_t{attr[k][i]} * zeta[k]) >> t;
        v += eo[k] * w;
        dx += ea[k] * w;
        dy += eb[k] * w;
      }
      out[i] = {scale_wrap(v, sh), scale_wrap(dx, sh), scale_wrap(dy, sh)};
    }
  }
  if (count == 3) {  // Phong: du.du of the x steps, exact modulo 2^64 (the span loop's d2 / 2)
    uint64_t dd = 0;
    for (int i = 0; i < 3; ++i) dd += static_cast<uint64_t>(smul32_wide(out[i].dx, out[i].dx));
    a.v.phong.dudu_lo = static_cast<uint32_t>(dd);
    a.v.phong.dudu_hi = static_cast<uint32_t>(dd >> 32);
  }
}

}  // namespace fixel
