// A reader for Linux console bitmap fonts (PSF1 and PSF2, optionally gzip'ed,
// with their Unicode tables) and a text painter for host_sim images. The font
// comes from Debian's console-setup-linux package (/usr/share/consolefonts);
// no glyphs are drawn by hand here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "src/image.hpp"

namespace fixel::host {

class PsfFont {
 public:
  // Parses a PSF1/PSF2 file held in memory (already decompressed); throws InputError.
  static PsfFont parse(const std::vector<std::uint8_t>& bytes, const std::string& name);
  // Reads (and gunzips, for *.gz) a font file; throws InputError.
  static PsfFont load(const std::string& path);
  // The sheet font: $FIXEL_FONT if set, else the configured console font
  // directory's Lat15-Terminus12x6; std::nullopt (with no exception) if absent.
  static std::optional<PsfFont> load_default(std::string* why_not = nullptr);

  int width() const { return width_; }
  int height() const { return height_; }
  int glyph_count() const { return static_cast<int>(glyphs_); }
  // Glyph index for a Unicode code point (the font's table, else the code itself);
  // falls back to '?' and then to glyph 0.
  std::uint32_t glyph_for(std::uint32_t codepoint) const;
  bool pixel(std::uint32_t glyph, int x, int y) const;

  // Paints ASCII/Latin-1 text with its top-left corner at (x, y), each font
  // pixel drawn as a scale x scale block. '\n' starts a new line. Returns the
  // width in pixels of the longest line.
  int draw(Image& img, int x, int y, const std::string& text, Rgb8 colour, int scale = 1) const;
  int text_width(const std::string& text, int scale = 1) const;

 private:
  int width_ = 0, height_ = 0;
  std::uint32_t glyphs_ = 0, bytes_per_row_ = 0, bytes_per_glyph_ = 0;
  std::vector<std::uint8_t> bitmap_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> unicode_;  // (code point, glyph), sorted
};

}  // namespace fixel::host
