// See decode.hpp.
#include "decode.hpp"

#include <sstream>

namespace fixel::qemu {

bool grey4_from_oled_dump(const RgbImage& img, std::vector<uint8_t>* grey, std::string* error) {
  constexpr int kW = 128, kH = 64, kMag = 4;
  if (img.width != kW * kMag || img.height != kH * kMag) {
    *error = "OLED screendump is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
             ", expected 512x256";
    return false;
  }
  grey->assign(kW * kH, 0);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const uint8_t* p0 = img.at(x * kMag, y * kMag);
      for (int dy = 0; dy < kMag; ++dy)
        for (int dx = 0; dx < kMag; ++dx) {
          const uint8_t* p = img.at(x * kMag + dx, y * kMag + dy);
          if (p[0] != p0[0] || p[1] != p0[1] || p[2] != p0[2]) {
            *error = "OLED pixel (" + std::to_string(x) + "," + std::to_string(y) + ") is not a uniform 4x4 block";
            return false;
          }
        }
      if (p0[0] != p0[1] || p0[1] != p0[2] || p0[0] % 17 != 0) {
        *error = "OLED pixel (" + std::to_string(x) + "," + std::to_string(y) + ") is not a grey level g*17";
        return false;
      }
      (*grey)[static_cast<size_t>(y * kW + x)] = static_cast<uint8_t>(p0[0] / 17);
    }
  }
  return true;
}

bool rgb565_from_lcd_dump(const RgbImage& img, int width, int height, std::vector<uint16_t>* px,
                          std::string* error) {
  if (img.width != width || img.height != height) {
    *error = "LCD screendump is " + std::to_string(img.width) + "x" + std::to_string(img.height) + ", expected " +
             std::to_string(width) + "x" + std::to_string(height);
    return false;
  }
  px->assign(static_cast<size_t>(width * height), 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const uint8_t* p = img.at(x, y);
      if ((p[0] & 7) || (p[1] & 3) || (p[2] & 7)) {
        *error = "LCD pixel (" + std::to_string(x) + "," + std::to_string(y) +
                 ") has low bits set: not an RGB565 value shifted up";
        return false;
      }
      (*px)[static_cast<size_t>(y * width + x)] =
          static_cast<uint16_t>(((p[0] >> 3) << 11) | ((p[1] >> 2) << 5) | (p[2] >> 3));
    }
  return true;
}

bool frame_from_lines(const std::string& output, const std::string& name, int width, int height,
                      int bytes_per_pixel, std::vector<uint8_t>* bytes, std::string* error) {
  const size_t line_bytes = static_cast<size_t>(width * bytes_per_pixel);
  bytes->assign(line_bytes * static_cast<size_t>(height), 0);
  std::vector<int> seen(static_cast<size_t>(height), 0);
  std::istringstream in(output);
  std::string l;
  bool inside = false, ended = false;
  const std::string begin = "FIXEL FRAME " + name + " ";
  while (std::getline(in, l)) {
    if (l.rfind(begin, 0) == 0) {
      std::istringstream h(l.substr(begin.size()));
      int w = 0, hh = 0;
      h >> w >> hh;
      if (w != width || hh != height) {
        *error = "frame " + name + " announced as " + std::to_string(w) + "x" + std::to_string(hh);
        return false;
      }
      inside = true;
      continue;
    }
    if (l == "FIXEL END " + name) {
      ended = inside;
      inside = false;
      continue;
    }
    if (!inside || l.rfind("FIXEL LINE ", 0) != 0) continue;
    std::istringstream ls(l.substr(11));
    int y = -1;
    std::string hex;
    ls >> y >> hex;
    if (y < 0 || y >= height || hex.size() != line_bytes * 2) {
      *error = "bad line record: " + l.substr(0, 40);
      return false;
    }
    if (seen[static_cast<size_t>(y)]++) {
      *error = "line " + std::to_string(y) + " sent twice";
      return false;
    }
    for (size_t i = 0; i < line_bytes; ++i)
      (*bytes)[static_cast<size_t>(y) * line_bytes + i] =
          static_cast<uint8_t>(std::stoi(hex.substr(2 * i, 2), nullptr, 16));
  }
  if (!ended) {
    *error = "frame " + name + " not complete (no FIXEL END)";
    return false;
  }
  for (int y = 0; y < height; ++y)
    if (!seen[static_cast<size_t>(y)]) {
      *error = "line " + std::to_string(y) + " missing";
      return false;
    }
  return true;
}

bool line_value(const std::string& line, const std::string& key, long* value) {
  const std::string k = " " + key + "=";
  const size_t p = line.find(k);
  if (p == std::string::npos) return false;
  try {
    *value = std::stol(line.substr(p + k.size()));
  } catch (...) {
    return false;
  }
  return true;
}

}  // namespace fixel::qemu
