#include "devsim/dcs_panel_sim.hpp"

#include <cstdio>

#include "fixel/display/dcs.hpp"

namespace fixel::devsim {

namespace dcs = display::dcs;

namespace {
// Parameter counts of the standard commands (-1: any, e.g. pixel data).
int standard_params(uint8_t cmd) {
  switch (cmd) {
    case dcs::NOP: case dcs::SWRESET: case dcs::SLPIN: case dcs::SLPOUT: case dcs::NORON:
    case dcs::INVOFF: case dcs::INVON: case dcs::DISPOFF: case dcs::DISPON: case dcs::TEOFF:
    case dcs::IDMOFF: case dcs::IDMON: case 0x12: /* PTLON */
      return 0;
    case dcs::GAMSET: case dcs::TEON: case dcs::MADCTL: case dcs::COLMOD:
      return 1;
    case dcs::CASET: case dcs::RASET: case 0x30: /* PTLAR */
      return 4;
    case dcs::RAMWR: case dcs::RAMWRC:
      return -1;
    default:
      return -2;  // vendor command: not checked
  }
}
std::string hex2(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%02X", v & 0xFFu);
  return b;
}
constexpr uint64_t kCmdDelayUs = 5000;     // after RESX release / SWRESET / SLPOUT
constexpr uint64_t kSlpoutDelayUs = 120000;  // reset -> SLPOUT
}  // namespace

Rgb666 rgb565_to_666(uint16_t v) {
  const uint8_t r5 = static_cast<uint8_t>(v >> 11), g6 = static_cast<uint8_t>((v >> 5) & 0x3F),
                b5 = static_cast<uint8_t>(v & 0x1F);
  return Rgb666{static_cast<uint8_t>((r5 << 1) | (r5 >> 4)), g6,
                static_cast<uint8_t>((b5 << 1) | (b5 >> 4))};
}

DcsGlass glass_st7789_240x240() { return {"st7789-240x240", 240, 320, 0, 0, 240, 240, false, false, false, true}; }
DcsGlass glass_st7789_240x320() { return {"st7789-240x320", 240, 320, 0, 0, 240, 320, false, false, false, true}; }
DcsGlass glass_ili9341_240x320() { return {"ili9341-240x320", 240, 320, 0, 0, 240, 320, true, false, true, false}; }
DcsGlass glass_st7735_128x160() { return {"st7735-128x160", 132, 162, 2, 1, 128, 160, true, true, true, false}; }
DcsGlass glass_gc9a01_240x240() { return {"gc9a01-240x240", 240, 240, 0, 0, 240, 240, true, false, true, true}; }

DcsPanelSim::DcsPanelSim(DcsGlass glass) : glass_(std::move(glass)) {
  gram_.assign(static_cast<size_t>(glass_.ram_w) * glass_.ram_h, Rgb666{0, 0, 0});
  power_on_state();
}

void DcsPanelSim::power_on_state() {
  sleeping_ = true;
  display_on_ = false;
  inverted_ = false;
  madctl_ = 0;
  colmod_ = 0x66;  // 18-bit after reset
  xs_ = 0;
  ys_ = 0;
  xe_ = static_cast<uint16_t>(glass_.ram_w - 1);
  ye_ = static_cast<uint16_t>(glass_.ram_h - 1);
  have_cmd_ = false;
  in_ram_write_ = false;
  params_.clear();
  pix_n_ = 0;
}

void DcsPanelSim::error(const std::string& what) {
  if (errors_.size() < 64) errors_.push_back(what);
}

void DcsPanelSim::reset_line(bool asserted, uint64_t t_us) {
  if (asserted) {
    in_reset_ = true;
    return;
  }
  if (!in_reset_) return;
  in_reset_ = false;
  power_on_state();  // GRAM content is undefined after reset; keep it
  ready_at_us_ = t_us + kCmdDelayUs;
  slpout_ok_at_us_ = t_us + kSlpoutDelayUs;
}

void DcsPanelSim::spi_bytes(bool dc_data, const uint8_t* p, size_t n, uint64_t t_us) {
  if (in_reset_) {
    error("bytes sent while RESX is held low");
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    if (!dc_data) {
      begin_command(p[i], t_us);
    } else if (!have_cmd_) {
      error("data byte " + hex2(p[i]) + " before any command (pixel data before RAMWR)");
      return;
    } else if (in_ram_write_) {
      pixel_byte(p[i]);
    } else {
      param(p[i]);
    }
  }
}

void DcsPanelSim::end_command() {
  if (!have_cmd_) return;
  const int want = standard_params(cmd_);
  if (want >= 0 && static_cast<int>(params_.size()) != want) {
    error("command " + hex2(cmd_) + " got " + std::to_string(params_.size()) + " parameter(s), expects " +
          std::to_string(want));
  }
  if (in_ram_write_ && pix_n_ != 0) error("RAMWR ended inside a pixel (" + std::to_string(pix_n_) + " byte(s))");
  in_ram_write_ = false;
  pix_n_ = 0;
  have_cmd_ = false;
}

void DcsPanelSim::begin_command(uint8_t cmd, uint64_t t_us) {
  end_command();
  if (t_us < ready_at_us_) {
    error("command " + hex2(cmd) + " at " + std::to_string(t_us) + " us, before the reset/wake delay ends at " +
          std::to_string(ready_at_us_) + " us");
  }
  have_cmd_ = true;
  cmd_ = cmd;
  params_.clear();
  switch (cmd) {
    case dcs::SWRESET:
      power_on_state();
      have_cmd_ = true;
      cmd_ = cmd;
      ready_at_us_ = t_us + kCmdDelayUs;
      slpout_ok_at_us_ = t_us + kSlpoutDelayUs;
      break;
    case dcs::SLPOUT:
      if (t_us < slpout_ok_at_us_) error("SLPOUT sooner than 120 ms after reset");
      sleeping_ = false;
      ready_at_us_ = t_us + kCmdDelayUs;
      break;
    case dcs::SLPIN: sleeping_ = true; ready_at_us_ = t_us + kCmdDelayUs; break;
    case dcs::INVON: inverted_ = true; break;
    case dcs::INVOFF: inverted_ = false; break;
    case dcs::DISPON: display_on_ = true; break;
    case dcs::DISPOFF: display_on_ = false; break;
    case dcs::RAMWR: start_ramwr(true); break;
    case dcs::RAMWRC: start_ramwr(false); break;
    default: break;
  }
}

void DcsPanelSim::param(uint8_t b) {
  const int want = standard_params(cmd_);
  if (want >= 0 && static_cast<int>(params_.size()) >= want) {
    if (params_.size() == static_cast<size_t>(want)) {
      error("data after command " + hex2(cmd_) + ", which takes " + std::to_string(want) +
            " parameter(s) (pixel data before RAMWR?)");
    }
    params_.push_back(b);
    return;
  }
  params_.push_back(b);
  const size_t k = params_.size();
  auto be16 = [&](size_t i) { return static_cast<uint16_t>((params_[i] << 8) | params_[i + 1]); };
  switch (cmd_) {
    case dcs::MADCTL: madctl_ = b; break;
    case dcs::COLMOD:
      if ((b & 0x0F) != 0x05 && (b & 0x0F) != 0x06) error("COLMOD " + hex2(b) + " not 16 or 18 bit");
      colmod_ = b;
      break;
    case dcs::CASET: if (k == 4) { xs_ = be16(0); xe_ = be16(2); } break;
    case dcs::RASET: if (k == 4) { ys_ = be16(0); ye_ = be16(2); } break;
    default: break;
  }
}

void DcsPanelSim::start_ramwr(bool restart) {
  in_ram_write_ = true;
  pix_n_ = 0;
  ++ramwr_count_;
  const bool mv = (madctl_ & dcs::MADCTL_MV) != 0;
  const uint32_t lim_x = mv ? glass_.ram_h : glass_.ram_w;
  const uint32_t lim_y = mv ? glass_.ram_w : glass_.ram_h;
  window_ok_ = xs_ <= xe_ && ys_ <= ye_ && xe_ < lim_x && ye_ < lim_y;
  if (!window_ok_) {
    error("window columns " + std::to_string(xs_) + ".." + std::to_string(xe_) + ", rows " + std::to_string(ys_) +
          ".." + std::to_string(ye_) + " outside the " + std::to_string(lim_x) + "x" + std::to_string(lim_y) +
          " RAM (MADCTL " + hex2(madctl_) + ")");
  }
  if (restart) {
    px_ = xs_;
    py_ = ys_;
  }
}

void DcsPanelSim::pixel_byte(uint8_t b) {
  pix_[pix_n_++] = b;
  const bool c16 = (colmod_ & 0x0F) == 0x05;
  if (c16 && pix_n_ == 2) {
    store_pixel(rgb565_to_666(static_cast<uint16_t>((pix_[0] << 8) | pix_[1])));
    pix_n_ = 0;
  } else if (!c16 && pix_n_ == 3) {
    store_pixel(Rgb666{static_cast<uint8_t>(pix_[0] >> 2), static_cast<uint8_t>(pix_[1] >> 2),
                       static_cast<uint8_t>(pix_[2] >> 2)});
    pix_n_ = 0;
  }
}

void DcsPanelSim::store_pixel(Rgb666 c) {
  ++pixels_written_;
  if (window_ok_) {
    uint32_t col = px_, row = py_;
    if (madctl_ & dcs::MADCTL_MV) std::swap(col, row);
    if (madctl_ & dcs::MADCTL_MX) col = glass_.ram_w - 1u - col;
    if (madctl_ & dcs::MADCTL_MY) row = glass_.ram_h - 1u - row;
    if (madctl_ & dcs::MADCTL_BGR) std::swap(c.r, c.b);  // the controller swaps on the way to the glass
    // A RAMWRC (continue) after MADCTL or the window changed can leave the address
    // counter outside the RAM of the new orientation (found by fuzz.mipi_dbi).
    if (col >= glass_.ram_w || row >= glass_.ram_h) {
      error("pixel address column " + std::to_string(col) + ", row " + std::to_string(row) + " outside the RAM");
      window_ok_ = false;
    } else {
      gram_[row * glass_.ram_w + col] = c;
    }
  }
  // Address counter: column first, then row, wrapping inside the window.
  if (px_ >= xe_) {
    px_ = xs_;
    py_ = py_ >= ye_ ? ys_ : static_cast<uint16_t>(py_ + 1);
  } else {
    ++px_;
  }
}

std::vector<Rgb666> DcsPanelSim::visible() const {
  std::vector<Rgb666> out(static_cast<size_t>(glass_.w) * glass_.h);
  const bool invert = inverted_ != glass_.ips;
  for (uint32_t v = 0; v < glass_.h; ++v) {
    for (uint32_t u = 0; u < glass_.w; ++u) {
      const uint32_t col = glass_.x + (glass_.mirror_x ? glass_.w - 1u - u : u);
      const uint32_t row = glass_.y + (glass_.mirror_y ? glass_.h - 1u - v : v);
      Rgb666 c = gram_[row * glass_.ram_w + col];
      if (glass_.bgr) std::swap(c.r, c.b);
      if (invert) c = Rgb666{static_cast<uint8_t>(63 - c.r), static_cast<uint8_t>(63 - c.g), static_cast<uint8_t>(63 - c.b)};
      out[v * glass_.w + u] = c;
    }
  }
  return out;
}

std::string DcsPanelSim::display_problem() const {
  if (in_reset_) return "held in reset";
  if (sleeping_) return "in sleep mode (no SLPOUT)";
  if (!display_on_) return "display off (no DISPON)";
  return "";
}

}  // namespace fixel::devsim
