// compare's figures on images with known differences.
#include <cmath>

#include "fixel_catch.hpp"
#include "src/compare.hpp"
#include "src/pictures.hpp"

using namespace fixel::host;

TEST_CASE("identical images: infinite PSNR, all within 0") {
  Image a(4, 4, {10, 20, 30});
  CoverageMask c(16, 1);
  const CompareStats s = compare_images(a, a, c, c);
  CHECK(std::isinf(s.psnr_db));
  CHECK(s.max_abs_err == 0);
  CHECK(s.pct_within_0 == 100);
  CHECK(s.histogram[0] == 16);
}

TEST_CASE("known errors give the expected figures") {
  Image a(10, 10, {100, 100, 100}), b = a;
  CoverageMask c(100, 1);
  b.at(0, 0).r = 101;  // 1 LSB
  b.at(1, 0).g = 98;   // 2 LSB
  b.at(2, 0).b = 110;  // 10 LSB
  const CompareStats s = compare_images(a, b, c, c);
  CHECK(s.max_abs_err_rgb[0] == 1);
  CHECK(s.max_abs_err_rgb[1] == 2);
  CHECK(s.max_abs_err_rgb[2] == 10);
  CHECK(s.max_abs_err == 10);
  CHECK(s.pct_within_0 == Approx(97.0));
  CHECK(s.pct_within_1 == Approx(98.0));
  CHECK(s.pct_within_2 == Approx(99.0));
  CHECK(s.histogram[1] == 1);
  CHECK(s.histogram[2] == 1);
  CHECK(s.histogram[10] == 1);
  const double mse = (1.0 + 4.0 + 100.0) / 300.0;
  CHECK(s.psnr_db == Approx(10 * std::log10(255.0 * 255.0 / mse)));
}

TEST_CASE("coverage mismatch and uncovered pixels") {
  Image a(3, 1, {0, 0, 0}), b = a;
  CoverageMask ca{1, 0, 0}, cb{1, 1, 0};
  const CompareStats s = compare_images(a, b, ca, cb);
  CHECK(s.coverage_mismatch == 1);
  CHECK(s.pixels_covered == 1);
  CHECK(s.pixels_compared == 2);
  CHECK(s.pixels_total == 3);
}

TEST_CASE("heat map colours by error class; the legend adds a band") {
  CHECK(heat_colour(0, true, false) == Rgb8{0, 0, 0});
  CHECK(heat_colour(1, true, false) != heat_colour(2, true, false));
  CHECK(heat_colour(5, true, false) == heat_colour(7, true, false));
  CHECK(heat_colour(8, true, false) == heat_colour(200, true, false));
  CHECK(heat_colour(0, true, true) == heat_colour(0, false, true));
  Image a(8, 8, {50, 50, 50}), b = a;
  b.at(3, 3).r = 60;
  CoverageMask c(64, 1);
  const Image d = diff_heat_map(a, b, c, c, nullptr);
  CHECK(d.width == 8);
  CHECK(d.height > 8);
  CHECK(d.at(3, 3) == heat_colour(10, true, false));
  CHECK(d.at(0, 0) == heat_colour(0, true, false));
}
