#include "src/image.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "model/errors.hpp"

namespace fixel::host {

void check_image_size(long w, long h, const std::string& what) {
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels) {
    throw InputError(what + ": image size " + std::to_string(w) + "x" + std::to_string(h) +
                     " is outside 1.." + std::to_string(kMaxImageSide) + " per side / " +
                     std::to_string(kMaxImagePixels) + " pixels");
  }
}

Image::Image(int w, int h, Rgb8 fill) : width(w), height(h) {
  check_image_size(w, h, "image");
  px.assign(static_cast<size_t>(w) * static_cast<size_t>(h), fill);
}

void Image::blit(const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    const int ty = y0 + y;
    if (ty < 0 || ty >= height) continue;
    for (int x = 0; x < src.width; ++x) {
      const int tx = x0 + x;
      if (tx >= 0 && tx < width) at(tx, ty) = src.at(x, y);
    }
  }
}

void Image::fill_rect(int x0, int y0, int w, int h, Rgb8 c) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x)
      if (x >= 0 && y >= 0 && x < width && y < height) at(x, y) = c;
}

namespace {
void append_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}
void no_flush(png_structp) {}
}  // namespace

std::vector<std::uint8_t> encode_png(const Image& img) {
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: out of memory");
  }
  std::vector<png_bytep> rows(static_cast<size_t>(img.height));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: cannot encode the image");
  }
  png_set_write_fn(png, &out, append_bytes, no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height),
               8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  for (int y = 0; y < img.height; ++y) {
    // libpng takes non-const row pointers but does not write through them here.
    rows[static_cast<size_t>(y)] = reinterpret_cast<png_bytep>(
        const_cast<Rgb8*>(&img.px[static_cast<size_t>(y) * static_cast<size_t>(img.width)]));
  }
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void write_png(const std::string& path, const Image& img) {
  const std::vector<std::uint8_t> bytes = encode_png(img);
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  const bool wrote = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int err = errno;
  // fclose flushes: a full disk often shows only here.
  if (std::fclose(f) != 0 || !wrote)
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(wrote ? errno : err));
}

Image read_png(const std::string& path) {
  png_image pi{};
  pi.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&pi, path.c_str())) {
    throw InputError(path + ": cannot read PNG: " + pi.message);
  }
  try {
    check_image_size(static_cast<long>(pi.width), static_cast<long>(pi.height), path);
  } catch (...) {
    png_image_free(&pi);
    throw;
  }
  pi.format = PNG_FORMAT_RGB;
  Image img(static_cast<int>(pi.width), static_cast<int>(pi.height));
  static_assert(sizeof(Rgb8) == 3, "Rgb8 must be packed RGB");
  if (!png_image_finish_read(&pi, nullptr, img.px.data(), 0, nullptr)) {
    const std::string msg = pi.message;
    png_image_free(&pi);
    throw InputError(path + ": cannot decode PNG: " + msg);
  }
  return img;
}

}  // namespace fixel::host
