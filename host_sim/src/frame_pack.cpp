// Packing and unpacking whole frames with the core's pixel-format code.
#include "fixel/pixel_format.hpp"
#include "src/renderers.hpp"

namespace fixel::host {

std::vector<std::uint8_t> pack_frame(const Image& rgb, PixelFormat format, bool dither) {
  const size_t stride = fixel::line_bytes(format, static_cast<std::uint32_t>(rgb.width));
  std::vector<std::uint8_t> out(stride * static_cast<size_t>(rgb.height), 0);
  std::vector<fixel::PixelRgb8> line(static_cast<size_t>(rgb.width));
  for (int y = 0; y < rgb.height; ++y) {
    for (int x = 0; x < rgb.width; ++x) {
      const Rgb8 c = rgb.at(x, y);
      line[static_cast<size_t>(x)] = {c.r, c.g, c.b};
    }
    fixel::pack_span(format, line.data(), static_cast<std::uint32_t>(rgb.width),
                     out.data() + stride * static_cast<size_t>(y), 0, static_cast<std::uint32_t>(y),
                     dither);
  }
  return out;
}

Image unpack_frame(const std::vector<std::uint8_t>& packed, int width, int height,
                   PixelFormat format) {
  const size_t stride = fixel::line_bytes(format, static_cast<std::uint32_t>(width));
  Image img(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const fixel::PixelRgb8 p = fixel::unpack_pixel(
          format, packed.data() + stride * static_cast<size_t>(y), static_cast<std::uint32_t>(x));
      img.at(x, y) = {p.r, p.g, p.b};
    }
  return img;
}

}  // namespace fixel::host
