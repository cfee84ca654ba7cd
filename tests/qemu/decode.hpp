// Turns what a guest shows back into panel pixels, exactly or not at all:
//  - the SSD0323's screendump (512x256, 4x magnified, level g shown as g*17)
//    back to 128x64 4-bit levels;
//  - the PL110's screendump (RGB565 expanded by shifting, low bits zero)
//    back to RGB565;
//  - "FIXEL LINE" console lines (firmware/common/line_out.hpp) back to a frame.
// Every decoder rejects input that is not an exact image of that kind, so a
// decoding slip can never make two different images compare equal.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ppm.hpp"

namespace fixel::qemu {

bool grey4_from_oled_dump(const RgbImage& img, std::vector<uint8_t>* grey, std::string* error);
bool rgb565_from_lcd_dump(const RgbImage& img, int width, int height, std::vector<uint16_t>* px,
                          std::string* error);
// Collects the frame `name` (FIXEL FRAME <name> w h fmt ... FIXEL END <name>)
// from console output: every y in [0, h) exactly once, each w*bpp bytes.
bool frame_from_lines(const std::string& output, const std::string& name, int width, int height,
                      int bytes_per_pixel, std::vector<uint8_t>* bytes, std::string* error);

// "key=value" from a console line such as "FIXEL MEM data=4 bss=8".
bool line_value(const std::string& line, const std::string& key, long* value);

}  // namespace fixel::qemu
