// PNG round trip, size limits, the PSF font reader and all-or-nothing output.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fixel_catch.hpp"
#include "model/errors.hpp"
#include "src/image.hpp"
#include "src/output_files.hpp"
#include "src/psf_font.hpp"

using namespace fixel::host;
namespace fs = std::filesystem;

TEST_CASE("PNG write then read gives the same pixels") {
  Image img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      img.at(x, y) = {static_cast<std::uint8_t>(x * 30), static_cast<std::uint8_t>(y * 50),
                      static_cast<std::uint8_t>(x ^ y)};
  const std::string p =
      (fs::temp_directory_path() / ("fixel-hostsim-rt-" + std::to_string(::getpid()) + ".png"))
          .string();
  write_png(p, img);
  const Image back = read_png(p);
  std::remove(p.c_str());
  REQUIRE(back.width == 7);
  REQUIRE(back.height == 5);
  CHECK(back.px == img.px);
}

TEST_CASE("images beyond the limits are refused before allocating") {
  CHECK_THROWS_AS(Image(0, 10), InputError);
  CHECK_THROWS_AS(Image(kMaxImageSide + 1, 1), InputError);
  CHECK_THROWS_AS(Image(8192, 8192), InputError);
  CHECK_THROWS_AS(read_png("no-such-file.png"), InputError);
}

TEST_CASE("PSF2 parse of a hand-made two-glyph font with a Unicode table") {
  // header: magic, version 0, header size 32, flags 1 (table), 2 glyphs, 2 bytes each, 2 rows, 3 px
  // wide
  std::vector<std::uint8_t> b = {0x72, 0xb5, 0x4a, 0x86, 0, 0, 0, 0, 32, 0, 0, 0, 1, 0, 0, 0,
                                 2,    0,    0,    0,    2, 0, 0, 0, 2,  0, 0, 0, 3, 0, 0, 0};
  b.insert(b.end(), {0xA0, 0x40, 0xE0, 0x00});  // glyph 0: "X.X" ".X." ; glyph 1: "XXX" "..."
  b.insert(b.end(), {'A', 0xFF, 'B', 0xC3, 0xA9, 0xFF});  // glyph 0 = 'A', glyph 1 = 'B' and U+00E9
  const PsfFont f = PsfFont::parse(b, "mem");
  CHECK(f.width() == 3);
  CHECK(f.height() == 2);
  CHECK(f.glyph_for('A') == 0);
  CHECK(f.glyph_for('B') == 1);
  CHECK(f.glyph_for(0xE9) == 1);
  CHECK(f.pixel(0, 0, 0));
  CHECK_FALSE(f.pixel(0, 1, 0));
  CHECK(f.pixel(0, 1, 1));
  CHECK(f.pixel(1, 2, 0));
  CHECK_FALSE(f.pixel(1, 0, 1));
  Image img(10, 4, {255, 255, 255});
  CHECK(f.draw(img, 0, 0, "AB", {0, 0, 0}) == 6);
  CHECK(img.at(0, 0) == Rgb8{0, 0, 0});
  CHECK(img.at(1, 0) == Rgb8{255, 255, 255});
  CHECK(img.at(5, 0) == Rgb8{0, 0, 0});
  CHECK_THROWS_AS(PsfFont::parse({1, 2, 3}, "junk"), InputError);
}

TEST_CASE("the sheet font from console-setup-linux loads and has ASCII") {
  std::string why;
  const auto f = PsfFont::load_default(&why);
  INFO(why);
  REQUIRE(f.has_value());  // a declared dependency (cmake/debian-packages.txt)
  CHECK(f->width() == 6);
  CHECK(f->height() == 12);
  // '0' and 'O' have different bitmaps; ' ' is blank.
  int diff = 0, lit_space = 0;
  for (int y = 0; y < f->height(); ++y)
    for (int x = 0; x < f->width(); ++x) {
      diff += f->pixel(f->glyph_for('0'), x, y) != f->pixel(f->glyph_for('O'), x, y);
      lit_space += f->pixel(f->glyph_for(' '), x, y);
    }
  CHECK(diff > 0);
  CHECK(lit_space == 0);
}

TEST_CASE("staged output appears only on commit and vanishes on failure") {
  const fs::path dir =
      fs::temp_directory_path() / ("fixel-hostsim-out-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  make_dirs(dir.string());
  {
    OutputFiles f;
    f.write_text((dir / "a.txt").string(), "x");
    CHECK_FALSE(fs::exists(dir / "a.txt"));
  }  // destroyed without commit
  CHECK(fs::is_empty(dir));
  {
    OutputFiles f;
    f.write_text((dir / "b.txt").string(), "y");
    f.commit();
  }
  CHECK(fs::exists(dir / "b.txt"));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
  fs::remove_all(dir);
}
