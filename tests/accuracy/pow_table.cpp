// Accuracy of the specular power tables against std::pow (<= 0.5/255 for every
// integer n in 1..2000 and fractional n, over dense x). The measuring code is shared with
// `fixel-sim accuracy` (host_sim/src/accuracy.cpp). Sampling: every Q16 x from 1 down to the
// first x whose lookup is 0 (below it the lookup stays 0 while pow(x, n) only falls, so that x
// bounds all smaller ones), plus 2048 evenly spaced Q30 x across the table's range, plus every
// knot and knot midpoint (where linear interpolation error peaks).
#include <cstdio>

#include "fixel_catch.hpp"
#include "src/accuracy.hpp"

using namespace fixel::host;

TEST_CASE("specular tables: max error <= 0.5 LSB for n = 1..2000 and fractional n") {
  const PowSweep s = measure_pow_sweep(2000, default_fractional_exponents(), 2048);
  double frac_max = 0;
  for (const PowByN& p : s.by_n) {
    if (p.n != static_cast<int>(p.n)) frac_max = std::max(frac_max, p.max_err_lsb);
  }
  std::printf("pow tables: %zu exponents, max error %.4f LSB (at n = %g), fractional n max %.4f, bound %.2f\n",
              s.by_n.size(), s.max_err_lsb, s.worst_n, frac_max, kPowBoundLsb);
  for (const PowByN& p : s.by_n) {
    if (p.n == 1 || p.n == 10 || p.n == 100 || p.n == 1000 || p.n == 2000)
      std::printf("  n = %6g: %.4f LSB\n", p.n, p.max_err_lsb);
  }
  CHECK(s.by_n.size() == 2000 + default_fractional_exponents().size());
  CHECK(s.max_err_lsb <= kPowBoundLsb);
  CHECK(frac_max > 0);  // the sweep really compared something
}
