// Host-only self-test of the decoders the QEMU cases rely on (no QEMU): an
// exact image decodes to exactly its pixels, and every kind of damage that
// could make two different pictures compare equal is rejected.
#include "selftest_cases.hpp"

#include <vector>

#include "decode.hpp"
#include "test_pattern.hpp"

namespace fixel::qemu {
namespace {

RgbImage oled_image() {
  RgbImage img;
  img.width = 512;
  img.height = 256;
  img.rgb.assign(512 * 256 * 3, 0);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 512; ++x)
      for (int c = 0; c < 3; ++c)
        img.rgb[static_cast<size_t>((y * 512 + x) * 3 + c)] = static_cast<uint8_t>(17 * fw::pattern::grey4(x / 4, y / 4));
  return img;
}

int decode_selftest(const Args&, std::string* why) {
  std::string e;
  std::vector<uint8_t> grey;
  RgbImage img = oled_image();
  if (!grey4_from_oled_dump(img, &grey, &e) || grey[5] != fw::pattern::grey4(5, 0) ||
      grey[128 * 63 + 127] != fw::pattern::grey4(127, 63)) {
    *why = "exact OLED image not decoded: " + e;
    return 1;
  }
  RgbImage bad = img;
  bad.rgb[(10 * 512 + 41) * 3] ^= 17;  // one magnified sub-pixel differs from its block
  if (grey4_from_oled_dump(bad, &grey, &e)) {
    *why = "non-uniform 4x4 block accepted";
    return 1;
  }
  bad = img;
  for (int dy = 0; dy < 4; ++dy)
    for (int dx = 0; dx < 4; ++dx)
      for (int c = 0; c < 3; ++c) bad.rgb[static_cast<size_t>(((8 + dy) * 512 + 16 + dx) * 3 + c)] = 16;  // not g*17
  if (grey4_from_oled_dump(bad, &grey, &e)) {
    *why = "grey level that is not g*17 accepted";
    return 1;
  }
  RgbImage lcd;
  lcd.width = 2;
  lcd.height = 1;
  lcd.rgb = {0xF8, 0xFC, 0xF8, 0x08, 0x04, 0x10};
  std::vector<uint16_t> px;
  if (!rgb565_from_lcd_dump(lcd, 2, 1, &px, &e) || px[0] != 0xFFFF || px[1] != ((1 << 11) | (1 << 5) | 2)) {
    *why = "exact LCD image not decoded: " + e;
    return 1;
  }
  lcd.rgb[4] = 0x05;  // green low bits set
  if (rgb565_from_lcd_dump(lcd, 2, 1, &px, &e)) {
    *why = "LCD pixel with low bits set accepted";
    return 1;
  }
  const std::string ok = "FIXEL FRAME f 2 2 rgb565be\nFIXEL LINE 0 00010203\nFIXEL LINE 1 04050607\nFIXEL END f\n";
  std::vector<uint8_t> bytes;
  if (!frame_from_lines(ok, "f", 2, 2, 2, &bytes, &e) || bytes[5] != 5) {
    *why = "exact line stream not decoded: " + e;
    return 1;
  }
  for (const std::string& broken :
       {std::string("FIXEL FRAME f 2 2 rgb565be\nFIXEL LINE 0 00010203\nFIXEL LINE 0 00010203\nFIXEL END f\n"),
        std::string("FIXEL FRAME f 2 2 rgb565be\nFIXEL LINE 0 00010203\nFIXEL END f\n"),
        std::string("FIXEL FRAME f 2 2 rgb565be\nFIXEL LINE 0 00010203\nFIXEL LINE 1 0405\nFIXEL END f\n"),
        std::string("FIXEL FRAME f 2 2 rgb565be\nFIXEL LINE 0 00010203\nFIXEL LINE 1 04050607\n")}) {
    if (frame_from_lines(broken, "f", 2, 2, 2, &bytes, &e)) {
      *why = "broken line stream accepted (duplicate, missing, short line or no end)";
      return 1;
    }
  }
  *why = "decoders take exact images and reject damaged blocks, levels, low bits, duplicate/missing/short lines";
  return 0;
}

}  // namespace

void add_selftest_cases(std::map<std::string, Case>* m) { (*m)["decode-selftest"] = decode_selftest; }

}  // namespace fixel::qemu
