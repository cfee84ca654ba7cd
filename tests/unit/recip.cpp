// The division-free reciprocal of the Gouraud span loop equals the division for every
// divisor it is used with.
#include "fixel/recip.hpp"

#include <random>
#include "fixel_catch.hpp"

TEST_CASE("recip31_seeded is floor(2^31 / d) for every d in [2^15, 2^16)") {
  uint32_t wrong = 0, first_wrong = 0;
  for (uint32_t d = 1u << 15; d < (1u << 16); ++d) {
    if (fixel::recip31_seeded(d) != (1u << 31) / d) {
      if (wrong++ == 0) first_wrong = d;
    }
    if (fixel::recip31(d) != (1u << 31) / d) ++wrong;
  }
  INFO("first wrong divisor " << first_wrong);
  CHECK(wrong == 0);
  CHECK(fixel::recip31_seeded(1u << 15) == 1u << 16);
  CHECK(fixel::recip31_seeded(0xFFFFu) == (1u << 31) / 0xFFFFu);
}

TEST_CASE("udiv32_by16_seeded is the exact 32 / 16 division for every normalised divisor") {
  std::mt19937 rng(99);
  for (uint32_t d = 1u << 15; d < (1u << 16); ++d) {
    const uint32_t ns[] = {0u, d - 1u, d, 0xFFFFFFFFu, 0xFFFFFFFFu - d, static_cast<uint32_t>(rng()),
                           static_cast<uint32_t>(rng()), static_cast<uint32_t>(rng()) >> (rng() % 17u)};
    for (const uint32_t n : ns) {
      uint32_t r = 0;
      const uint32_t q = fixel::udiv32_by16_seeded(n, d, &r);
      if (q != n / d || r != n % d) FAIL("n " << n << " d " << d << " q " << q << " r " << r);
    }
  }
  SUCCEED("every divisor in [2^15, 2^16) with 8 numerators each");
}
