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

TEST_CASE("target.hpp's leading-zero counts: the shift search equals the instruction") {
  // The search is what cores without CLZ run (FIXEL_NO_CLZ); on the host both are there.
  auto ref = [](uint32_t x) {
    int n = 0;
    while ((x & 0x80000000u) == 0) {
      x <<= 1;
      ++n;
    }
    return n;
  };
  std::mt19937 rng(5);
  uint32_t wrong = 0;
  for (int i = 0; i < 200000; ++i) {
    uint32_t x = static_cast<uint32_t>(rng()) >> (rng() % 32u);
    if (i < 64) x = (i < 32 ? 1u : 3u) << (i % 32);  // every bit length, and two-bit values
    if (x == 0) x = 1;
    const int r = ref(x);
    if (fixel::clz32_search(x) != r || fixel::even_clz32_search(x) != (r & ~1) || fixel::clz32_nonzero(x) != r ||
        fixel::even_clz32(x) != (r & ~1) || fixel::clz32(x) != r)
      ++wrong;
    const uint64_t w = (static_cast<uint64_t>(x) << (rng() % 33u)) | (rng() & 1u);
    int rw = 0;
    for (uint64_t t = w; (t & (uint64_t{1} << 63)) == 0; t <<= 1) ++rw;
    if (fixel::clz64(w) != rw) ++wrong;
  }
  CHECK(wrong == 0);
  CHECK(fixel::clz32(0) == 32);
  CHECK(fixel::clz64(0) == 64);
  CHECK(fixel::clz64(uint64_t{1} << 63) == 0);
}
