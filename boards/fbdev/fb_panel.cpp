#include "fbdev/fb_panel.hpp"

#include <cstring>

namespace fixel::boards {

using display::BusStatus;

bool fb_pixel_format(const FbGeometry& g, PixelFormat* out, std::string* why) {
  auto is = [&](uint32_t ro, uint32_t rl, uint32_t go, uint32_t gl, uint32_t bo, uint32_t bl) {
    return g.red_offset == ro && g.red_length == rl && g.green_offset == go && g.green_length == gl &&
           g.blue_offset == bo && g.blue_length == bl;
  };
  if (g.bits_per_pixel == 16 && is(11, 5, 5, 6, 0, 5)) { *out = PixelFormat::rgb565_le; return true; }
  if (g.bits_per_pixel == 16 && is(0, 5, 5, 6, 11, 5)) { *out = PixelFormat::bgr565_le; return true; }
  if (g.bits_per_pixel == 32 && is(16, 8, 8, 8, 0, 8)) { *out = PixelFormat::xrgb8888; return true; }
  *why = std::to_string(g.bits_per_pixel) + " bpp with red " + std::to_string(g.red_length) + "@" +
         std::to_string(g.red_offset) + ", green " + std::to_string(g.green_length) + "@" + std::to_string(g.green_offset) +
         ", blue " + std::to_string(g.blue_length) + "@" + std::to_string(g.blue_offset) +
         " is not a layout fixel renders (16 bpp RGB565 or 32 bpp XRGB8888)";
  return false;
}

FbPanel::FbPanel(uint8_t* mem, size_t mem_size, const FbGeometry& g, uint16_t x0, uint16_t y0, uint16_t w, uint16_t h)
    : mem_(mem), g_(g), x0_(x0), y0_(y0), w_(w), h_(h) {
  if (!fb_pixel_format(g, &format_, &error_)) {
    status_ = BusStatus::protocol;
  } else if (static_cast<uint64_t>(g.yres) * g.line_length > mem_size ||
             g.line_length < static_cast<uint64_t>(g.xres) * g.bits_per_pixel / 8) {
    status_ = BusStatus::protocol;
    error_ = "frame buffer memory smaller than yres * line_length";
  }
  if (w_ == 0 || h_ == 0) {
    w_ = static_cast<uint16_t>(g.xres > x0_ ? g.xres - x0_ : 0);
    h_ = static_cast<uint16_t>(g.yres > y0_ ? g.yres - y0_ : 0);
  }
  if (static_cast<uint32_t>(x0_) + w_ > g.xres || static_cast<uint32_t>(y0_) + h_ > g.yres) {
    status_ = BusStatus::protocol;
    error_ = "viewport outside the " + std::to_string(g.xres) + "x" + std::to_string(g.yres) + " screen";
  }
}

bool FbPanel::begin_frame(const FrameInfo& info) noexcept {
  in_frame_ = false;
  if (!error_.empty()) return false;
  if (info.width != w_ || info.height != h_ || info.format != format_) {
    status_ = BusStatus::protocol;
    return false;
  }
  status_ = BusStatus::ok;
  if (!frame_rect(rect_)) return false;
  stride_ = info.stride;
  in_frame_ = true;
  return true;
}

bool FbPanel::write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept {
  if (!in_frame_) return false;
  const size_t bpp = g_.bits_per_pixel / 8;
  for (uint16_t i = 0; i < count; ++i) {
    const uint32_t line = static_cast<uint32_t>(y) + i;
    if (line < rect_.y || line >= static_cast<uint32_t>(rect_.y) + rect_.h) continue;
    uint8_t* dst = mem_ + (y0_ + line) * static_cast<size_t>(g_.line_length) + (x0_ + rect_.x) * bpp;
    std::memcpy(dst, data + i * stride_ + rect_.x * bpp, rect_.w * bpp);
  }
  return true;
}

void FbPanel::end_frame(bool ok) noexcept {
  if (!ok && status_ == BusStatus::ok) status_ = BusStatus::protocol;
  in_frame_ = false;
  dirty_ = display::Rect{};
}

}  // namespace fixel::boards
