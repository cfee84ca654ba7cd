// boards/fbdev/fb_panel.hpp - a mapped Linux frame buffer as a fixel panel.
//
// Owns: the mapping from the kernel's reported geometry (FBIOGET_VSCREENINFO
// bits_per_pixel and colour bitfields, FBIOGET_FSCREENINFO line_length) to a
// pixel format fixel renders (16 bpp R5G6B5 -> rgb565_le, 32 bpp X8R8G8B8 ->
// xrgb8888; anything else is refused with the reason), and FbPanel, which
// copies the renderer's lines into the frame buffer memory at the reported
// stride, inside a viewport (x0, y0, w, h) of the screen.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "fixel/display/panel.hpp"

namespace fixel::boards {

struct FbGeometry {
  uint32_t xres = 0, yres = 0, bits_per_pixel = 0, line_length = 0;
  uint32_t red_offset = 0, red_length = 0, green_offset = 0, green_length = 0, blue_offset = 0, blue_length = 0;
};

// False (with *why) when fixel has no line format for this layout.
bool fb_pixel_format(const FbGeometry& g, PixelFormat* out, std::string* why);

class FbPanel final : public display::Panel {
 public:
  // `mem` holds at least yres * line_length bytes. A zero w or h means the full screen.
  FbPanel(uint8_t* mem, size_t mem_size, const FbGeometry& g, uint16_t x0 = 0, uint16_t y0 = 0, uint16_t w = 0,
          uint16_t h = 0);
  display::BusStatus init() noexcept override { return status_; }
  uint16_t width() const noexcept override { return w_; }
  uint16_t height() const noexcept override { return h_; }
  PixelFormat format() const noexcept override { return format_; }
  bool begin_frame(const FrameInfo& info) noexcept override;
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override;
  void end_frame(bool ok) noexcept override;
  const std::string& error() const { return error_; }

 private:
  uint8_t* mem_;
  FbGeometry g_;
  uint16_t x0_, y0_, w_, h_;
  PixelFormat format_ = PixelFormat::rgb565_le;
  std::string error_;
  display::Rect rect_{};
  size_t stride_ = 0;
  bool in_frame_ = false;
};

}  // namespace fixel::boards
