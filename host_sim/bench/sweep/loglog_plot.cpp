// Log-log chart rendering (loglog_plot.hpp).
#include "sweep/loglog_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "src/psf_font.hpp"

namespace fixel::bench {
namespace {

using host::Image;
using host::Rgb8;

void put(Image& img, int x, int y, Rgb8 c) {
  if (x >= 0 && y >= 0 && x < img.width && y < img.height) img.at(x, y) = c;
}

// Distinct colours for up to eight series (then they repeat).
const Rgb8 kPalette[] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44},  {255, 127, 14},
                         {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {23, 190, 207}};

// 1-2-5 tick values covering [lo, hi].
std::vector<double> ticks(double lo, double hi, bool minor) {
  std::vector<double> t;
  for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e) {
    const double d = std::pow(10.0, e);
    for (double m : minor ? std::vector<double>{2, 3, 4, 5, 6, 7, 8, 9} : std::vector<double>{1, 2, 5}) {
      const double v = m * d;
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
    }
  }
  return t;
}

std::string label(double v) {
  char buf[32];
  if (v >= 1e6) std::snprintf(buf, sizeof buf, "%gM", v / 1e6);
  else if (v >= 1e3) std::snprintf(buf, sizeof buf, "%gk", v / 1e3);
  else std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Expands [lo, hi] to whole 1-2-5 steps so the data never touches the frame.
void widen(double& lo, double& hi) {
  if (hi <= lo) hi = lo * 10, lo = lo / 10;
  double l = std::pow(10.0, std::floor(std::log10(lo))), h = std::pow(10.0, std::ceil(std::log10(hi)));
  for (double m : {5.0, 2.0})
    if (l * m <= lo) { l *= m; break; }
  for (double m : {0.2, 0.5})
    if (h * m >= hi) { h *= m; break; }
  lo = l, hi = h;
}

}  // namespace

void draw_line(Image& img, int x0, int y0, int x1, int y1, Rgb8 c, int thickness) {
  // Bresenham, each step stamping a thickness x thickness square.
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  const int h = thickness / 2;
  for (;;) {
    for (int j = -h; j < thickness - h; ++j)
      for (int i = -h; i < thickness - h; ++i) put(img, x0 + i, y0 + j, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

Image LogLogPlot::draw() const {
  double xlo = INFINITY, xhi = 0, ylo = INFINITY, yhi = 0;
  for (const auto& s : series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (s.x[i] > 0 && s.y[i] > 0 && std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xlo = std::min(xlo, s.x[i]), xhi = std::max(xhi, s.x[i]);
        ylo = std::min(ylo, s.y[i]), yhi = std::max(yhi, s.y[i]);
      }
  if (!(xhi > 0)) throw std::invalid_argument("log-log plot \"" + title + "\": no positive data");
  widen(xlo, xhi);
  widen(ylo, yhi);

  const Rgb8 white{255, 255, 255}, black{0, 0, 0}, grid{225, 225, 225}, minor_grid{242, 242, 242};
  Image img(width, height, white);
  static const std::optional<host::PsfFont> font = host::PsfFont::load_default();
  const int fh = font ? font->height() : 0;
  const int left = 70, right = width - 170, top = 20 + 2 * fh, bottom = height - 30 - 2 * fh;
  auto px = [&](double v) { return left + static_cast<int>(std::lround((std::log10(v) - std::log10(xlo)) / (std::log10(xhi) - std::log10(xlo)) * (right - left))); };
  auto py = [&](double v) { return bottom - static_cast<int>(std::lround((std::log10(v) - std::log10(ylo)) / (std::log10(yhi) - std::log10(ylo)) * (bottom - top))); };

  for (double v : ticks(xlo, xhi, true)) draw_line(img, px(v), top, px(v), bottom, minor_grid);
  for (double v : ticks(ylo, yhi, true)) draw_line(img, left, py(v), right, py(v), minor_grid);
  for (double v : ticks(xlo, xhi, false)) {
    draw_line(img, px(v), top, px(v), bottom, grid);
    draw_line(img, px(v), bottom, px(v), bottom + 4, black);
    if (font) {
      const std::string t = label(v);
      font->draw(img, px(v) - font->text_width(t) / 2, bottom + 6, t, black);
    }
  }
  for (double v : ticks(ylo, yhi, false)) {
    draw_line(img, left, py(v), right, py(v), grid);
    draw_line(img, left - 4, py(v), left, py(v), black);
    if (font) {
      const std::string t = label(v);
      font->draw(img, left - 6 - font->text_width(t), py(v) - fh / 2, t, black);
    }
  }
  draw_line(img, left, top, left, bottom, black);
  draw_line(img, left, bottom, right, bottom, black);
  draw_line(img, right, top, right, bottom, black);
  draw_line(img, left, top, right, top, black);

  for (size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const Rgb8 c = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
    int lx = 0, ly = 0;
    bool have = false;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!(s.x[i] > 0 && s.y[i] > 0 && std::isfinite(s.x[i]) && std::isfinite(s.y[i]))) continue;
      const int x = px(s.x[i]), y = py(s.y[i]);
      if (have) draw_line(img, lx, ly, x, y, c, 2);
      img.fill_rect(x - 3, y - 3, 7, 7, c);
      lx = x, ly = y, have = true;
    }
    const int ly0 = top + 8 + static_cast<int>(k) * (std::max(fh, 10) + 6);
    draw_line(img, right + 12, ly0 + std::max(fh, 10) / 2, right + 36, ly0 + std::max(fh, 10) / 2, c, 2);
    img.fill_rect(right + 21, ly0 + std::max(fh, 10) / 2 - 3, 7, 7, c);
    if (font) font->draw(img, right + 42, ly0, s.name, black);
  }
  if (font) {
    font->draw(img, left, 8, title, black, 1);
    font->draw(img, (left + right - font->text_width(x_label)) / 2, height - 8 - fh, x_label, black);
    font->draw(img, 8, 8 + fh + 2, y_label, black);
  }
  return img;
}

}  // namespace fixel::bench
