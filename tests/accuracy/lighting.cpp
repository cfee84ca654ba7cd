// Accuracy of the whole lighting equation against the double reference (<= 1.0/255
// over >= 10^6 random samples with a fixed seed, plus edge cases), and of the fast path.
#include <cstdio>

#include "fixel_catch.hpp"
#include "src/accuracy.hpp"

using namespace fixel::host;

TEST_CASE("whole equation: 10^6 random samples within 1 LSB") {
  const LightingErr e = measure_lighting_random(1000000, 0x5EED1234ull);
  std::printf("lighting, random: %llu samples, max %.4f LSB, mean %.5f LSB, bound %.1f\n  worst: %s\n",
              static_cast<unsigned long long>(e.samples), e.max_err_lsb, e.mean_err_lsb, kLightingBoundLsb,
              e.worst.c_str());
  CHECK(e.samples == 1000000);
  CHECK(e.max_err_lsb <= kLightingBoundLsb);
  CHECK(e.mean_err_lsb > 0);  // the comparison measured something
}

TEST_CASE("whole equation: edge cases within 1 LSB") {
  const LightingErr e = measure_lighting_edges();
  std::printf("lighting, edge cases: %llu cases, max %.4f LSB, bound %.1f\n  worst: %s\n",
              static_cast<unsigned long long>(e.samples), e.max_err_lsb, kLightingBoundLsb, e.worst.c_str());
  CHECK(e.samples > 1000);
  CHECK(e.max_err_lsb <= kLightingBoundLsb);
}

TEST_CASE("fast path (directional lights, infinite viewer) within 1 LSB") {
  const LightingErr e = measure_fast_random(200000, 0xFA57ull);
  std::printf("lighting, fast path: %llu samples, max %.4f LSB, mean %.5f LSB\n  worst: %s\n",
              static_cast<unsigned long long>(e.samples), e.max_err_lsb, e.mean_err_lsb, e.worst.c_str());
  CHECK(e.samples > 100000);
  CHECK(e.max_err_lsb <= kLightingBoundLsb);
}
