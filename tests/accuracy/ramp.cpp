// The SGI conformance "Light - Specular Exponent" style ramp: the ideal specular value rises
// in quarter-LSB steps; the 8-bit output must be monotonic, within one shade of the ideal,
// reach full saturation, and channels whose ideal is zero must be exactly 0.
#include <cstdio>

#include "fixel_catch.hpp"
#include "src/accuracy.hpp"

using namespace fixel::host;

TEST_CASE("specular exponent ramp at n = 1, 10, 128, 500, 2000") {
  for (double n : {1.0, 10.0, 128.0, 500.0, 2000.0}) {
    for (fixel::SpecularModel model : {fixel::SpecularModel::phong, fixel::SpecularModel::blinn}) {
      const RampResult r = measure_ramp(n, model);
      std::printf("ramp n = %6g %s: %d steps, monotonic %d, max err %.3f LSB, zeros exact %d, saturates %d\n", n,
                  model == fixel::SpecularModel::phong ? "phong" : "blinn", r.steps, r.monotonic, r.max_err_lsb,
                  r.zero_channels_exact, r.saturates);
      CHECK(r.steps == 1021);
      CHECK(r.monotonic);
      CHECK(r.within_one_shade);
      CHECK(r.max_err_lsb <= 1.0 + 0x1.0p-13);
      CHECK(r.zero_channels_exact);
      CHECK(r.saturates);
    }
  }
}
