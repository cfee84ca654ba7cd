// devsim/dcs_panel_sim.hpp - a MIPI DCS display controller + glass simulator
// (ST7789 / ILI9341 / ST7735 / GC9A01), written from the datasheets.
//
// Owns: decoding of the D/C + byte stream into the controller's GRAM with
// SWRESET, SLPIN/SLPOUT, INVON/INVOFF, DISPON/DISPOFF, COLMOD (16/18 bit),
// MADCTL (MV exchange, then MX/MY mirror, BGR), CASET/RASET and
// RAMWR/RAMWRC with the controller's wrap-around (column end -> next row at
// the column start, row end -> back to the window's first row); and the glass
// model: where the visible area sits in GRAM, how the module mounts it
// (mirrored, BGR, IPS = needs INVON), so visible() is what a viewer sees.
//
// Protocol errors it flags (errors()): pixel data before RAMWR, data after a
// command that takes no (more) parameters, a wrong parameter count on the
// standard DCS commands, a window outside the RAM or with start > end, an
// unsupported COLMOD, commands before the reset delay (5 ms after RESX
// release or SWRESET / SLPOUT), SLPOUT sooner than 120 ms after a reset.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "devsim/spi_device.hpp"

namespace fixel::devsim {

struct DcsGlass {
  std::string name;
  uint16_t ram_w, ram_h;       // GRAM columns x rows
  uint16_t x, y, w, h;         // visible window in GRAM
  bool mirror_x, mirror_y;     // glass mounted mirrored
  bool bgr;                    // colour filters in B,G,R order
  bool ips;                    // normally black: correct colours need INVON
};

// Module facts (see boards/README.md).
DcsGlass glass_st7789_240x240();  // 1.3" IPS: 240x240 at (0,0) of 240x320 RAM
DcsGlass glass_st7789_240x320();
DcsGlass glass_ili9341_240x320(); // mirrored X, BGR
DcsGlass glass_st7735_128x160();  // green tab: (2,1) in 132x162, turned 180, BGR
DcsGlass glass_gc9a01_240x240();  // mirrored X, BGR, IPS

// A GRAM / visible pixel: 6 bits per channel.
struct Rgb666 {
  uint8_t r, g, b;
  bool operator==(const Rgb666& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb666& o) const { return !(*this == o); }
};
// The controller's 16 -> 18 bit expansion: R and B take their MSB as the new LSB.
Rgb666 rgb565_to_666(uint16_t v);

class DcsPanelSim final : public SpiDevice {
 public:
  explicit DcsPanelSim(DcsGlass glass);

  void reset_line(bool asserted, uint64_t t_us) override;
  void spi_bytes(bool dc_data, const uint8_t* p, size_t n, uint64_t t_us) override;

  // The glass as seen in its native orientation (glass.w x glass.h, row-major).
  std::vector<Rgb666> visible() const;
  // Empty when the panel shows its GRAM (awake, display on); otherwise why not.
  std::string display_problem() const;
  const std::vector<std::string>& errors() const { return errors_; }
  void clear_errors() { errors_.clear(); }

  uint8_t madctl() const { return madctl_; }
  uint8_t colmod() const { return colmod_; }
  uint64_t pixels_written() const { return pixels_written_; }
  uint64_t ramwr_count() const { return ramwr_count_; }
  const DcsGlass& glass() const { return glass_; }

 private:
  void power_on_state();
  void begin_command(uint8_t cmd, uint64_t t_us);
  void end_command();
  void param(uint8_t b);
  void pixel_byte(uint8_t b);
  void store_pixel(Rgb666 c);
  void start_ramwr(bool restart);
  void error(const std::string& what);

  DcsGlass glass_;
  std::vector<Rgb666> gram_;
  std::vector<std::string> errors_;
  bool in_reset_ = false;
  uint64_t ready_at_us_ = 0;     // no command before this
  uint64_t slpout_ok_at_us_ = 0; // no SLPOUT before this
  bool sleeping_ = true, display_on_ = false, inverted_ = false;
  uint8_t madctl_ = 0, colmod_ = 0x66;
  uint16_t xs_ = 0, xe_ = 0, ys_ = 0, ye_ = 0;  // window (logical)
  uint16_t px_ = 0, py_ = 0;                    // write pointer (logical)
  bool have_cmd_ = false, in_ram_write_ = false, window_ok_ = true;
  uint8_t cmd_ = 0;
  std::vector<uint8_t> params_;
  uint8_t pix_[3] = {0, 0, 0};
  unsigned pix_n_ = 0;
  uint64_t pixels_written_ = 0, ramwr_count_ = 0;
};

}  // namespace fixel::devsim
