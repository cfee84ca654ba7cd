// Accuracy of rsqrt, reciprocal and normalisation (relative error <= 1e-6).
#include <cstdio>

#include "fixel_catch.hpp"
#include "src/accuracy.hpp"

using namespace fixel::host;

TEST_CASE("rsqrt, recip and normalize: relative error <= 1e-6") {
  const RsqrtErr e = measure_rsqrt(1000000, 0xABCDEFull);
  std::printf("rsqrt: %llu samples, max rel err %.3g; recip %.3g; normalize %.3g; bound %.0e\n",
              static_cast<unsigned long long>(e.samples), e.rsqrt_max_rel_err, e.recip_max_rel_err,
              e.normalize_max_rel_err, kRsqrtBound);
  CHECK(e.samples >= 1000000);
  CHECK(e.rsqrt_max_rel_err <= kRsqrtBound);
  CHECK(e.recip_max_rel_err <= kRsqrtBound);
  CHECK(e.normalize_max_rel_err <= kRsqrtBound);
}
