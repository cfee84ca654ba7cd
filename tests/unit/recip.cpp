// The division-free reciprocal of the Gouraud span loop equals the division for every
// divisor it is used with.
#include "fixel/recip.hpp"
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
