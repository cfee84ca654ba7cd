// fixel/display/dcs_panel.hpp - driver for MIPI DCS (DBI type C) panels:
// ST7789, ILI9341, ST7735, GC9A01 and anything else that speaks DCS.
//
// Owns: the panel description (controller RAM, where the glass sits in it,
// the MADCTL bits this glass needs, init sequence, reset timing), rotations
// with their window offsets, COLMOD RGB565/RGB666, and CASET/RASET/RAMWR
// window streaming of the renderer's lines, full or dirty rectangle.
//
// DMA overlap: with use_line_buffers(&ring) the panel offers the ring's buffers to the
// renderer (LineSink::acquire_lines), which renders each band straight into one; the panel
// sends the band with Bus::start_write and returns at once, so band N is on the wire while
// band N + 1 renders. Offering a buffer first waits (Bus::wait) for its previous transfer.
// A bus error seen then, or after starting a band, aborts the frame; end_frame waits for
// every transfer. Without a ring (or with a band larger than a buffer) lines go out through
// the blocking Bus::write from the renderer's own band buffer, as before.
//
// Rotation r (0..3) turns the image r * 90 degrees clockwise on the glass.
// MADCTL model (ST7789V / ILI9341 datasheets, "memory data access control"):
// the address counters give a logical (x, y); MV exchanges them into
// (column, row); MX then mirrors the column and MY the row of GRAM. So
//   r0: -   r1: MV|MX   r2: MX|MY   r3: MV|MY, each XORed with the glass's
// own mirror bits. The window offset follows from where the glass sits in
// GRAM: for an ST7789 240x240 glass in its 240x320 RAM, r2 needs rows 80..319
// and r3 columns (after MV) 80..319.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/display/bus.hpp"
#include "fixel/display/init_seq.hpp"
#include "fixel/display/panel.hpp"
#include "fixel/line_buffers.hpp"

namespace fixel::display {

struct DcsPanelDesc {
  const char* name;
  uint16_t ram_w, ram_h;        // GRAM columns x rows at MADCTL = 0
  uint16_t glass_x, glass_y;    // top-left of the visible glass in GRAM (MADCTL = 0)
  uint16_t glass_w, glass_h;    // visible size in native orientation
  uint8_t madctl_base;          // MX/MY for a mirrored glass mount, BGR for BGR glass
  InitSeq init;                 // records (init_seq.hpp); COLMOD/MADCTL are resent after it
  uint16_t reset_pulse_us;      // RESX low time
  uint16_t reset_wait_ms;       // after RESX high, before the first command
  uint32_t max_write_hz;        // reliable SPI write clock
};

// Built-in descriptions (init sequences from the datasheets' power-on
// recommendations; see boards/README.md for the modules they match).
extern const DcsPanelDesc kSt7789_240x240;   // 1.3" IPS, 240x240 glass in 240x320 RAM
extern const DcsPanelDesc kSt7789_240x320;   // 2.0" IPS
extern const DcsPanelDesc kIli9341_240x320;  // 2.4"/2.8" TFT, BGR, mirrored X
extern const DcsPanelDesc kSt7735_128x160;   // 1.8" TFT "green tab": 128x160 at (2,1) in 132x162
extern const DcsPanelDesc kGc9a01_240x240;   // 1.28" round IPS
// Looks a built-in up by name ("st7789-240x240", ...); nullptr when unknown.
const DcsPanelDesc* find_dcs_panel(const char* name);

class DcsPanel final : public BusPanel {
 public:
  // `init_override`, when not empty, replaces the description's sequence
  // (e.g. a Linux panel-mipi-dbi file, mipi_dbi_file.hpp).
  DcsPanel(Bus& bus, const DcsPanelDesc& desc, uint8_t rotation,
           PixelFormat format = PixelFormat::rgb565_be, InitSeq init_override = {}) noexcept;

  BusStatus init() noexcept override;
  uint16_t width() const noexcept override { return width_; }
  uint16_t height() const noexcept override { return height_; }
  PixelFormat format() const noexcept override { return format_; }
  bool accepts(PixelFormat f) const noexcept override {
    return f == PixelFormat::rgb565_be || f == PixelFormat::rgb666;
  }

  bool begin_frame(const FrameInfo& info) noexcept override;
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override;
  bool acquire_lines(uint16_t y, uint16_t count, uint8_t** buffer) noexcept override;

  // Buffers to render into and send by DMA (see the top of this file); nullptr: none. The
  // ring must outlive its use; a ring that is not ok() is ignored.
  void use_line_buffers(LineBufferRing* ring) noexcept { ring_ = ring != nullptr && ring->ok() ? ring : nullptr; }

  // Exposed for tests and the bytes-on-the-wire report.
  uint8_t madctl() const noexcept { return madctl_; }
  uint16_t x_offset() const noexcept { return xoff_; }
  uint16_t y_offset() const noexcept { return yoff_; }
  // Opens a window (panel coordinates, inclusive ends) and starts RAMWR.
  void set_window(uint16_t x0, uint16_t y0, uint16_t x1, uint16_t y1) noexcept;

 private:
  void send_colmod() noexcept;
  const DcsPanelDesc& desc_;
  InitSeq init_;
  uint8_t rotation_;
  PixelFormat format_;
  PixelFormat frame_format_;
  uint8_t madctl_ = 0;
  uint16_t width_ = 0, height_ = 0, xoff_ = 0, yoff_ = 0;
  FrameInfo info_{};
  LineBufferRing* ring_ = nullptr;
};

}  // namespace fixel::display
