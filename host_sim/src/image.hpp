// host_sim images: an 8-bit RGB raster (the currency of render, compare and the
// sheet), PNG read/write with libpng, and the size limits every image-producing
// path checks before it allocates.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fixel::host {

// Largest image any host tool will allocate (each side and in total); checked
// before allocation so that a hostile scene or PNG cannot exhaust memory.
inline constexpr int kMaxImageSide = 8192;
inline constexpr long kMaxImagePixels = 16L * 1024 * 1024;

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb8& o) const { return !(*this == o); }
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<Rgb8> px;  // row-major, top row first

  Image() = default;
  Image(int w, int h, Rgb8 fill = {});  // throws InputError past the limits
  Rgb8& at(int x, int y) {
    return px[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  }
  const Rgb8& at(int x, int y) const {
    return px[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  }
  // Copies `src` with its top-left corner at (x, y), clipped to this image.
  void blit(const Image& src, int x, int y);
  void fill_rect(int x, int y, int w, int h, Rgb8 c);
};

// Throws InputError if w x h is outside [1, kMaxImageSide] or above kMaxImagePixels.
void check_image_size(long w, long h, const std::string& what);

// The 8-bit RGB PNG file of `img`, in memory.
std::vector<std::uint8_t> encode_png(const Image& img);
// Writes an 8-bit RGB PNG to `path` (throws std::runtime_error naming path and the
// reason). Commands write through OutputFiles instead (all-or-nothing, safe targets).
void write_png(const std::string& path, const Image& img);
// Reads any PNG libpng understands as 8-bit RGB (throws InputError).
Image read_png(const std::string& path);

}  // namespace fixel::host
