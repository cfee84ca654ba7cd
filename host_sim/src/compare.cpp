#include "src/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace fixel::host {

CompareStats compare_images(const Image& a, const Image& b, const CoverageMask& ca,
                            const CoverageMask& cb) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("compare: image sizes differ");
  const size_t n = a.px.size();
  if (ca.size() != n || cb.size() != n)
    throw std::invalid_argument("compare: coverage mask size differs");
  CompareStats s;
  s.pixels_total = static_cast<long>(n);
  double sq = 0;
  long w0 = 0, w1 = 0, w2 = 0;
  for (size_t i = 0; i < n; ++i) {
    s.pixels_covered += ca[i] ? 1 : 0;
    if ((ca[i] != 0) != (cb[i] != 0)) ++s.coverage_mismatch;
    if (!ca[i] && !cb[i]) continue;
    ++s.pixels_compared;
    const int d[3] = {std::abs(a.px[i].r - b.px[i].r), std::abs(a.px[i].g - b.px[i].g),
                      std::abs(a.px[i].b - b.px[i].b)};
    int e = 0;
    for (int k = 0; k < 3; ++k) {
      s.max_abs_err_rgb[static_cast<size_t>(k)] =
          std::max(s.max_abs_err_rgb[static_cast<size_t>(k)], d[k]);
      e = std::max(e, d[k]);
      sq += static_cast<double>(d[k]) * d[k];
    }
    ++s.histogram[static_cast<size_t>(e)];
    w0 += e <= 0, w1 += e <= 1, w2 += e <= 2;
  }
  s.max_abs_err = std::max({s.max_abs_err_rgb[0], s.max_abs_err_rgb[1], s.max_abs_err_rgb[2]});
  if (s.pixels_compared > 0) {
    const double m = static_cast<double>(s.pixels_compared);
    s.mse = sq / (3 * m);
    s.pct_within_0 = 100.0 * static_cast<double>(w0) / m;
    s.pct_within_1 = 100.0 * static_cast<double>(w1) / m;
    s.pct_within_2 = 100.0 * static_cast<double>(w2) / m;
  }
  s.psnr_db =
      s.mse > 0 ? 10 * std::log10(255.0 * 255.0 / s.mse) : std::numeric_limits<double>::infinity();
  return s;
}

std::string histogram_text(const CompareStats& s) {
  std::string t;
  for (size_t e = 0; e < s.histogram.size(); ++e) {
    if (!s.histogram[e]) continue;
    if (!t.empty()) t += ' ';
    t += std::to_string(e) + ":" + std::to_string(s.histogram[e]);
  }
  return t.empty() ? "(no covered pixels)" : t;
}

}  // namespace fixel::host
