// Minimal binary PPM (P6, maxval 255) reader for QEMU screendumps.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace fixel::qemu {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3
  const uint8_t* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

// False (with a reason in *error) on a missing file or a malformed header.
bool read_ppm(const std::string& path, RgbImage* img, std::string* error);

}  // namespace fixel::qemu
