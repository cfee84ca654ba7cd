// Fixed-versus-reference comparison in numbers: PSNR, maximum absolute error
// per channel, share of pixels within 0/1/2 LSB, the error histogram and the
// coverage mismatch. Errors are in LSB of the 8-bit output. Statistics are
// taken over the pixels that either renderer covers (the background, identical
// by construction, would only inflate them); pixels_total gives the frame size.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "src/image.hpp"

namespace fixel::host {

// One flag per pixel, row-major: true where some triangle covers the pixel.
using CoverageMask = std::vector<std::uint8_t>;

struct CompareStats {
  long pixels_total = 0;
  long pixels_covered = 0;     // covered by the fixed-point renderer
  long pixels_compared = 0;    // covered by either renderer
  long coverage_mismatch = 0;  // covered by one renderer and not by the other
  std::array<int, 3> max_abs_err_rgb{0, 0, 0};
  int max_abs_err = 0;
  double mse = 0;      // over compared pixels and channels
  double psnr_db = 0;  // +inf when the images are identical
  double pct_within_0 = 100, pct_within_1 = 100, pct_within_2 = 100;
  // histogram[e] = number of compared pixels whose largest channel error is e (0..255).
  std::array<long, 256> histogram{};
};

CompareStats compare_images(const Image& fixed, const Image& ref, const CoverageMask& fixed_cov,
                            const CoverageMask& ref_cov);

// Compact histogram text, e.g. "0:31012 1:204 2:3", zero bins left out.
std::string histogram_text(const CompareStats& s);

}  // namespace fixel::host
