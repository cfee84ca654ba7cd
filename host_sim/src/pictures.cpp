#include "src/pictures.hpp"

#include <algorithm>
#include <cstdlib>

namespace fixel::host {
namespace {

struct LegendEntry {
  const char* label;
  Rgb8 colour;
};
const LegendEntry kLegend[] = {
    {"0", {0, 0, 0}},       {"1", {40, 80, 255}}, {"2", {0, 200, 60}},         {"3", {240, 230, 0}},
    {"4-7", {255, 140, 0}}, {"8+", {230, 0, 0}},  {"coverage", {255, 0, 255}},
};
constexpr Rgb8 kUncovered{40, 40, 40};
constexpr Rgb8 kPaper{255, 255, 255};
constexpr Rgb8 kInk{0, 0, 0};

}  // namespace

Rgb8 heat_colour(int err, bool covered_either, bool mismatch) {
  if (mismatch) return kLegend[6].colour;
  if (!covered_either) return kUncovered;
  if (err <= 0) return kLegend[0].colour;
  if (err <= 3) return kLegend[err].colour;
  if (err <= 7) return kLegend[4].colour;
  return kLegend[5].colour;
}

int draw_legend(Image& out, int x0, int y0, int max_w, const PsfFont* font) {
  const int fh = font ? font->height() : 8;
  int x = x0;
  for (const auto& e : kLegend) {
    const int label_w = font ? font->text_width(e.label) : fh;
    const int cell = std::max(label_w, fh) + 6;
    if (x + cell > x0 + max_w && x > x0) break;  // no room for the rest on a tiny image
    out.fill_rect(x, y0, fh, fh, e.colour);
    out.fill_rect(x, y0, fh, 1, kInk);
    out.fill_rect(x, y0 + fh - 1, fh, 1, kInk);
    out.fill_rect(x, y0, 1, fh, kInk);
    out.fill_rect(x + fh - 1, y0, 1, fh, kInk);
    if (font) font->draw(out, x, y0 + fh + 1, e.label, kInk);
    x += cell;
  }
  return 2 * fh + 2;
}

Image diff_heat_map(const Image& a, const Image& b, const CoverageMask& ca, const CoverageMask& cb,
                    const PsfFont* font, bool with_legend) {
  const int fh = font ? font->height() : 8;
  const int band = with_legend ? fh * 2 + 8 : 0;
  Image out(a.width, a.height + band, kPaper);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const size_t i =
          static_cast<size_t>(y) * static_cast<size_t>(a.width) + static_cast<size_t>(x);
      const int e = std::max({std::abs(a.px[i].r - b.px[i].r), std::abs(a.px[i].g - b.px[i].g),
                              std::abs(a.px[i].b - b.px[i].b)});
      out.at(x, y) = heat_colour(e, ca[i] || cb[i], (ca[i] != 0) != (cb[i] != 0));
    }
  if (with_legend) draw_legend(out, 2, a.height + 2, a.width - 4, font);
  return out;
}

Image upscale(const Image& src, int f) {
  if (f <= 1) return src;
  Image out(src.width * f, src.height * f);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) out.at(x, y) = src.at(x / f, y / f);
  return out;
}

Image make_sheet(const Image& fixed, const Image& ref, const Image& diff,
                 const std::vector<std::string>& lines, const PsfFont* font, int min_panel) {
  const int f = std::max(1, (min_panel + fixed.width - 1) / fixed.width);
  const Image p[3] = {upscale(fixed, f), upscale(ref, f), upscale(diff, f)};
  const char* titles[3] = {"fixed point (core)", "double reference", "difference (LSB)"};
  const int gap = 8, fh = font ? font->height() : 0;
  const int panel_h = std::max({p[0].height, p[1].height, p[2].height});
  const int legend_h = 2 * (font ? fh : 8) + 2 + gap;
  const int text_h = font ? fh * static_cast<int>(lines.size()) + 2 * gap : 0;
  const int w = p[0].width + p[1].width + p[2].width + 4 * gap;
  Image out(w, gap + fh + 4 + panel_h + legend_h + text_h + gap, kPaper);
  int x = gap;
  for (int k = 0; k < 3; ++k) {
    if (font) font->draw(out, x, gap, titles[k], kInk);
    out.blit(p[k], x, gap + fh + 4);
    x += p[k].width + gap;
  }
  const int x_diff = gap + p[0].width + gap + p[1].width + gap;
  draw_legend(out, x_diff, gap + fh + 4 + panel_h + gap / 2, p[2].width, font);
  if (font) {
    int y = gap + fh + 4 + panel_h + legend_h + gap;
    for (const auto& l : lines) {
      font->draw(out, gap, y, l, kInk);
      y += fh;
    }
  }
  return out;
}

}  // namespace fixel::host
