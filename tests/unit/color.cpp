// Unit tests for fixel/color.hpp and fixel/dither.hpp: quantisation rounding, Bayer dithering.
#include "fixel/color.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "fixel_catch.hpp"

using namespace fixel;

TEST_CASE("quantize rounds half up to every bit depth") {
  for (int bits : {1, 4, 5, 6, 8}) {
    const uint32_t maxv = (1u << bits) - 1;
    CHECK(quantize(0, bits) == 0);
    CHECK(quantize(32768, bits) == maxv);
    CHECK(quantize(40000, bits) == maxv);  // above 1 clamps
    for (uint32_t c = 0; c <= 32768; c += 7) {
      const double exact = c / 32768.0 * maxv;
      REQUIRE(quantize(c, bits) == static_cast<uint32_t>(std::floor(exact + 0.5)));
    }
  }
  // exactly half a level rounds up: 8 bits, c = 0.5/255 -> 1
  CHECK(quantize((32768 + 255) / 510, 8) == 0);     // just under half
  CHECK(quantize(8, 1) == 0);
  CHECK(quantize(16384, 1) == 1);                   // 0.5 -> 1 (half up)
}

TEST_CASE("Bayer matrices are permutations and dithering is deterministic") {
  std::set<uint32_t> s4, s8;
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      s8.insert(bayer_index(Dither::bayer8, x, y));
      if (x < 4 && y < 4) s4.insert(bayer_index(Dither::bayer4, x, y));
      CHECK(bayer_index(Dither::bayer8, x, y) == bayer_index(Dither::bayer8, x + 8, y + 16));
    }
  CHECK(s4.size() == 16);
  CHECK(*s4.rbegin() == 15);
  CHECK(s8.size() == 64);
  CHECK(*s8.rbegin() == 63);
  CHECK(bayer_index(Dither::bayer4, 0, 0) == 0);
  CHECK(bayer_index(Dither::bayer4, 1, 1) == 4);  // classic [[0,8,2,10],[12,4,14,6],...]
  CHECK(bayer_index(Dither::bayer4, 1, 0) == 8);
  CHECK(dither_threshold_q15(Dither::none, 3, 5) == 16384);
}

TEST_CASE("dithered tile averages to the input value") {
  for (Dither d : {Dither::bayer4, Dither::bayer8}) {
    const uint32_t n = d == Dither::bayer4 ? 4 : 8;
    for (int bits : {1, 4, 5}) {
      const uint32_t maxv = (1u << bits) - 1;
      for (uint32_t c = 0; c <= 32768; c += 331) {
        double sum = 0;
        for (uint32_t y = 0; y < n; ++y)
          for (uint32_t x = 0; x < n; ++x) sum += quantize_dither(c, bits, dither_threshold_q15(d, x, y));
        const double mean = sum / (n * n), want = c / 32768.0 * maxv;
        REQUIRE(std::fabs(mean - want) <= 1.0 / (n * n) + 1e-9);
      }
    }
  }
}

TEST_CASE("to_rgb8 and luma") {
  const Rgb15 white{32768, 32768, 32768}, mid{16384, 8192, 0};
  const Rgb8 w = to_rgb8(white);
  CHECK((w.r == 255 && w.g == 255 && w.b == 255));
  const Rgb8 m = to_rgb8(mid);
  CHECK(m.r == 128);  // 127.5 -> 128
  CHECK(m.g == 64);   // 63.75 -> 64
  CHECK(m.b == 0);
  CHECK(luma_q15(white) == 32768);
  CHECK(luma_q15(Rgb15{0, 0, 0}) == 0);
}
