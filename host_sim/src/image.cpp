#include "src/image.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "src/errors.hpp"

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
struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};
}  // namespace

void write_png(const std::string& path, const Image& img) {
  std::unique_ptr<FILE, FileCloser> f(std::fopen(path.c_str(), "wb"));
  if (!f) throw std::runtime_error("cannot open " + path + " for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: out of memory");
  }
  std::vector<png_bytep> rows(static_cast<size_t>(img.height));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: cannot write " + path);
  }
  png_init_io(png, f.get());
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
  if (std::fflush(f.get()) != 0) throw std::runtime_error("cannot write " + path);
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
