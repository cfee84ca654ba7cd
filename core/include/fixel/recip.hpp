// Reciprocals and 32 / 16 divisions without a divide instruction. Owns recip31 and
// udiv32_by16, and their division-free forms recip31_seeded and udiv32_by16_seeded, which
// return the same quotients.
#pragma once

#include <stdint.h>

#include "fixel/target.hpp"

namespace fixel {
namespace detail {
struct RecipSeed {
  uint16_t v[256];
};
// 2^31 / d at the midpoint of each of 256 intervals of [2^15, 2^16): within 2^-9.
constexpr RecipSeed make_recip_seed() noexcept {
  RecipSeed t{};
  for (uint32_t i = 0; i < 256; ++i) t.v[i] = static_cast<uint16_t>((1u << 31) / ((1u << 15) + 128u * i + 64u));
  return t;
}
inline constexpr RecipSeed kRecipSeed = make_recip_seed();
}  // namespace detail

// floor(2^31 / d) for d in [2^15, 2^16) with no division: the seed, one Newton step (good to
// about 2^-17) and a remainder correction of a step or two. tests/unit/recip.cpp checks it
// against the division for every d.
__attribute__((always_inline)) constexpr uint32_t recip31_seeded(uint32_t d) noexcept {
  uint32_t r = detail::kRecipSeed.v[(d >> 7) - 256u];
  const int32_t e = static_cast<int32_t>((1u << 31) - d * r);  // |e| < 2^23
  r = static_cast<uint32_t>(static_cast<int32_t>(r) + ((static_cast<int32_t>(r) * (e >> 8)) >> 23));
  int32_t rem = static_cast<int32_t>((1u << 31) - d * r);
  while (rem < 0) {
    --r;
    rem += static_cast<int32_t>(d);
  }
  while (rem >= static_cast<int32_t>(d)) {
    ++r;
    rem -= static_cast<int32_t>(d);
  }
  return r;
}

// floor(n / d) for d in [2^15, 2^16), any n, and its remainder, with no division: the
// reciprocal above, one 32x32->64 product (q is then at most 2 short: n / 2^31 < 2) and at
// most two corrections. udiv64_32_portable's digit step on cores without a divide.
constexpr uint32_t udiv32_by16_seeded(uint32_t n, uint32_t d, uint32_t* rem) noexcept {
  const uint32_t r = recip31_seeded(d);
  const uint32_t nl = n & 0xFFFFu, nh = n >> 16;  // n r / 2^31 from 16-bit halves (r <= 2^16)
  uint32_t q = static_cast<uint32_t>(((static_cast<uint64_t>(nh * r) << 16) + nl * r) >> 31);
  uint32_t m = n - q * d;
  while (m >= d) {
    ++q;
    m -= d;
  }
  *rem = m;
  return q;
}

// floor(2^31 / d) for d in [2^15, 2^16), and floor(n / d) with its remainder: the division
// where the core has a divide instruction, the seeded forms where it is a library call
// (Cortex-M0, ARM926; target.hpp); the same values either way.
__attribute__((always_inline)) inline uint32_t recip31(uint32_t d) noexcept {
#if FIXEL_NO_DIVIDE
  return recip31_seeded(d);
#else
  return (1u << 31) / d;
#endif
}
constexpr uint32_t udiv32_by16(uint32_t n, uint32_t d, uint32_t* rem) noexcept {
#if FIXEL_NO_DIVIDE
  return udiv32_by16_seeded(n, d, rem);
#else
  *rem = n % d;
  return n / d;
#endif
}

}  // namespace fixel
