// Pixel packing of every format and byte order against hand-computed values, the exact
// divide-by-255, quantisation rounding, dithering thresholds and the read-back.
#include <cstring>
#include <vector>

#include "fixel/pixel_format.hpp"
#include "fixel_catch.hpp"

using namespace fixel;

namespace {

std::vector<uint8_t> pack1(PixelFormat f, PixelRgb8 c, uint32_t width = 8, uint32_t x = 0) {
  std::vector<uint8_t> line(line_bytes(f, width), 0);
  pack_pixel(f, line.data(), x, c, kRoundThreshold);
  return line;
}

}  // namespace

TEST_CASE("div255 is exact on its whole domain") {
  for (uint32_t x = 0; x <= 65534; ++x) REQUIRE(div255(x) == x / 255u);
}

TEST_CASE("quantize8 rounds to nearest") {
  // 5 bits: v * 31 / 255 rounded. 4 -> 0.486 -> 0, 5 -> 0.608 -> 1, 255 -> 31, 128 -> 15.56 -> 16.
  CHECK(quantize8(4, 31, kRoundThreshold) == 0);
  CHECK(quantize8(5, 31, kRoundThreshold) == 1);
  CHECK(quantize8(128, 31, kRoundThreshold) == 16);
  CHECK(quantize8(255, 31, kRoundThreshold) == 31);
  CHECK(quantize8(0, 63, kRoundThreshold) == 0);
  CHECK(quantize8(255, 63, kRoundThreshold) == 63);
  for (uint32_t v = 0; v < 256; ++v) {
    for (uint32_t m : {1u, 15u, 31u, 63u}) {
      const uint32_t q = quantize8(v, m, kRoundThreshold);
      // |q/m - v/255| <= 1/(2m): nearest level.
      const int64_t err2 = std::abs(static_cast<int64_t>(q) * 255 * 2 - static_cast<int64_t>(v) * m * 2);
      REQUIRE(err2 <= 255);
    }
  }
}

TEST_CASE("sizes of every format") {
  CHECK(line_bytes(PixelFormat::rgb565_be, 240) == 480);
  CHECK(line_bytes(PixelFormat::bgr565_le, 3) == 6);
  CHECK(line_bytes(PixelFormat::rgb666, 240) == 720);
  CHECK(line_bytes(PixelFormat::rgb888, 5) == 15);
  CHECK(line_bytes(PixelFormat::xrgb8888, 5) == 20);
  CHECK(line_bytes(PixelFormat::grey4, 128) == 64);
  CHECK(line_bytes(PixelFormat::grey4, 3) == 2);
  CHECK(line_bytes(PixelFormat::mono1, 9) == 2);
  CHECK(pixel_format_ditherable(PixelFormat::rgb565_le));
  CHECK_FALSE(pixel_format_ditherable(PixelFormat::rgb666));
}

TEST_CASE("16-bit formats, both byte orders, against hand-computed values") {
  // (255, 128, 0): R5 = 31, G6 = round(128 * 63 / 255) = 32, B5 = 0 -> 0xF800 | 0x0400 = 0xFC00.
  const PixelRgb8 orange{255, 128, 0};
  CHECK(pack1(PixelFormat::rgb565_be, orange)[0] == 0xFC);
  CHECK(pack1(PixelFormat::rgb565_be, orange)[1] == 0x00);
  CHECK(pack1(PixelFormat::rgb565_le, orange)[0] == 0x00);
  CHECK(pack1(PixelFormat::rgb565_le, orange)[1] == 0xFC);
  // BGR565: B in the top bits: 0x0000 | 0x0400 | 31 = 0x041F.
  CHECK(pack1(PixelFormat::bgr565_be, orange)[0] == 0x04);
  CHECK(pack1(PixelFormat::bgr565_be, orange)[1] == 0x1F);
  CHECK(pack1(PixelFormat::bgr565_le, orange)[0] == 0x1F);
  CHECK(pack1(PixelFormat::bgr565_le, orange)[1] == 0x04);
  // (16, 64, 200): R5 = round(1.945) = 2, G6 = round(15.81) = 16, B5 = round(24.31) = 24
  // -> 0001 0|010 000|1 1000 = 0x1218.
  const auto v = pack1(PixelFormat::rgb565_be, {16, 64, 200});
  CHECK(v[0] == 0x12);
  CHECK(v[1] == 0x18);
  // Second pixel lands at byte 2.
  const auto w = pack1(PixelFormat::rgb565_le, {255, 255, 255}, 4, 1);
  CHECK(w[0] == 0);
  CHECK(w[2] == 0xFF);
  CHECK(w[3] == 0xFF);
}

TEST_CASE("24- and 32-bit formats") {
  const PixelRgb8 c{0x12, 0x80, 0xFE};
  const auto a = pack1(PixelFormat::rgb888, c, 2, 1);
  CHECK(a[3] == 0x12);
  CHECK(a[4] == 0x80);
  CHECK(a[5] == 0xFE);
  const auto b = pack1(PixelFormat::xrgb8888, c);
  CHECK(b[0] == 0xFE);  // 0x001280FE little-endian
  CHECK(b[1] == 0x80);
  CHECK(b[2] == 0x12);
  CHECK(b[3] == 0x00);
  // RGB666: 6 bits in 7..2. 0x12 = 18 -> round(4.45) = 4 -> 0x10; 0x80 -> 32 -> 0x80;
  // 0xFE = 254 -> round(62.75) = 63 -> 0xFC.
  const auto d = pack1(PixelFormat::rgb666, c);
  CHECK(d[0] == 0x10);
  CHECK(d[1] == 0x80);
  CHECK(d[2] == 0xFC);
}

TEST_CASE("grey4 packs two pixels per byte, high nibble first") {
  std::vector<uint8_t> line(line_bytes(PixelFormat::grey4, 4), 0);
  pack_pixel(PixelFormat::grey4, line.data(), 0, {255, 255, 255}, kRoundThreshold);  // 15
  pack_pixel(PixelFormat::grey4, line.data(), 1, {0, 0, 0}, kRoundThreshold);        // 0
  // Pure green 200: luma = (150 * 200 + 128) >> 8 = 117 -> round(117 * 15 / 255) = 7.
  pack_pixel(PixelFormat::grey4, line.data(), 2, {0, 200, 0}, kRoundThreshold);
  pack_pixel(PixelFormat::grey4, line.data(), 3, {255, 0, 0}, kRoundThreshold);  // luma 77 -> 5
  CHECK(line[0] == 0xF0);
  CHECK(line[1] == 0x75);
  // Overwriting one nibble keeps the other.
  pack_pixel(PixelFormat::grey4, line.data(), 1, {255, 255, 255}, kRoundThreshold);
  CHECK(line[0] == 0xFF);
  CHECK(line[1] == 0x75);
}

TEST_CASE("mono1 packs 8 pixels per byte, MSB first, lit at luma >= 128") {
  std::vector<uint8_t> line(line_bytes(PixelFormat::mono1, 10), 0);
  pack_pixel(PixelFormat::mono1, line.data(), 0, {255, 255, 255}, kRoundThreshold);
  pack_pixel(PixelFormat::mono1, line.data(), 7, {128, 128, 128}, kRoundThreshold);
  pack_pixel(PixelFormat::mono1, line.data(), 6, {127, 127, 127}, kRoundThreshold);
  pack_pixel(PixelFormat::mono1, line.data(), 9, {200, 200, 200}, kRoundThreshold);
  CHECK(line[0] == 0x81);
  CHECK(line[1] == 0x40);
  pack_pixel(PixelFormat::mono1, line.data(), 0, {0, 0, 0}, kRoundThreshold);
  CHECK(line[0] == 0x01);
}

TEST_CASE("dither thresholds are the 4x4 Bayer pattern with mean 127") {
  uint32_t sum = 0;
  bool seen[16] = {};
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      const uint32_t t = dither_threshold(x, y);
      REQUIRE(t < 255u);
      sum += t;
      seen[(t * 32 / 255) / 2] = true;
      CHECK(dither_threshold(x + 4, y + 8) == t);  // periodic
    }
  CHECK(sum / 16 == 127);
  for (bool s : seen) CHECK(s);
  CHECK(dither_threshold(0, 0) == 7);    // B = 0: 255 / 32
  CHECK(dither_threshold(0, 3) == 247);  // B = 15: 31 * 255 / 32
  // A flat mid-grey dithers into a mix of two adjacent levels whose mean is the value.
  std::vector<uint8_t> line(line_bytes(PixelFormat::rgb565_be, 16), 0);
  uint32_t total = 0;
  for (uint32_t y = 0; y < 4; ++y) {
    fill_span(PixelFormat::rgb565_be, {100, 100, 100}, 16, line.data(), 0, y, true);
    for (uint32_t x = 0; x < 16; ++x) total += unpack_pixel(PixelFormat::rgb565_be, line.data(), x).r >> 3;
  }
  // 100 * 31 / 255 = 12.16: the average level over the 64 pixels is 12.16 +- 1/16.
  CHECK(total >= 64 * 12);
  CHECK(total <= 64 * 12 + 14);
}

TEST_CASE("unpack reverses pack at every format's precision") {
  const PixelRgb8 cols[] = {{0, 0, 0}, {255, 255, 255}, {255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {17, 99, 201}};
  for (int fi = 0; fi < kPixelFormatCount; ++fi) {
    const auto f = static_cast<PixelFormat>(fi);
    for (const PixelRgb8& c : cols) {
      const auto line = pack1(f, c, 8, 3);
      const PixelRgb8 r = unpack_pixel(f, line.data(), 3);
      if (f == PixelFormat::rgb888 || f == PixelFormat::xrgb8888) {
        CHECK((r.r == c.r && r.g == c.g && r.b == c.b));
      } else if (bits_per_pixel(f) >= 16) {
        CHECK(std::abs(r.r - c.r) <= 4);
        CHECK(std::abs(r.g - c.g) <= 4);
        CHECK(std::abs(r.b - c.b) <= 4);
      } else {
        const int y = static_cast<int>(luma8(c));
        CHECK(std::abs(r.g - (f == PixelFormat::mono1 ? (y >= 128 ? 255 : 0) : y)) <= 9);
      }
    }
  }
  const auto b = pack1(PixelFormat::bgr565_le, {255, 0, 0});
  CHECK(unpack_pixel(PixelFormat::bgr565_le, b.data(), 0).r == 255);
  CHECK(unpack_pixel(PixelFormat::bgr565_le, b.data(), 0).b == 0);
}

TEST_CASE("names round-trip and aliases parse") {
  for (int fi = 0; fi < kPixelFormatCount; ++fi) {
    const auto f = static_cast<PixelFormat>(fi);
    PixelFormat g = PixelFormat::mono1;
    REQUIRE(parse_pixel_format(pixel_format_name(f), g));
    CHECK(g == f);
  }
  PixelFormat g = PixelFormat::mono1;
  CHECK(parse_pixel_format("rgb565", g));
  CHECK(g == PixelFormat::rgb565_be);
  CHECK(parse_pixel_format("bgr565", g));
  CHECK(g == PixelFormat::bgr565_be);
  CHECK_FALSE(parse_pixel_format("rgb565x", g));
  CHECK_FALSE(parse_pixel_format(nullptr, g));
  CHECK(std::strcmp(pixel_format_name(static_cast<PixelFormat>(99)), "?") == 0);
}

TEST_CASE("fill_span fills whole-byte and sub-byte formats alike") {
  for (int fi = 0; fi < kPixelFormatCount; ++fi) {
    const auto f = static_cast<PixelFormat>(fi);
    std::vector<uint8_t> a(line_bytes(f, 13), 0), b(line_bytes(f, 13), 0);
    fill_span(f, {10, 200, 90}, 9, a.data(), 3, 0, false);
    for (uint32_t x = 3; x < 12; ++x) pack_pixel(f, b.data(), x, {10, 200, 90}, kRoundThreshold);
    CHECK(a == b);
  }
}
