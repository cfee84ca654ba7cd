// compare in pictures: the per-pixel error heat map with its legend, and the
// sheet (fixed | float | diff side by side, with the figures printed under
// them in a console bitmap font).
#pragma once

#include <string>
#include <vector>

#include "src/compare.hpp"
#include "src/image.hpp"
#include "src/psf_font.hpp"

namespace fixel::host {

// Heat map colours, by the largest channel error of a pixel (LSB):
// 0 black (dark grey where no renderer covers the pixel), 1 blue, 2 green,
// 3 yellow, 4..7 orange, 8+ red; coverage mismatch magenta.
Rgb8 heat_colour(int err, bool covered_either, bool mismatch);

// The heat map of fixed vs ref, the image size, plus (with_legend) a legend
// band below it (labels need `font`; without one the band shows the swatches).
Image diff_heat_map(const Image& fixed, const Image& ref, const CoverageMask& fixed_cov,
                    const CoverageMask& ref_cov, const PsfFont* font, bool with_legend = true);
// Draws the legend's swatches and labels at (x, y), at most `max_w` wide; returns its height.
int draw_legend(Image& img, int x, int y, int max_w, const PsfFont* font);

// Three panels side by side (each scaled up by an integer factor so that it
// is at least `min_panel` pixels wide), titled, the heat map's legend under
// the third, and `lines` printed below. `diff` is a heat map without legend.
Image make_sheet(const Image& fixed, const Image& ref, const Image& diff,
                 const std::vector<std::string>& lines, const PsfFont* font, int min_panel = 240);

// Nearest-neighbour integer upscale.
Image upscale(const Image& src, int factor);

}  // namespace fixel::host
