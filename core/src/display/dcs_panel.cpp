#include "fixel/display/dcs_panel.hpp"

#include "fixel/display/dcs.hpp"

namespace fixel::display {

namespace {
uint8_t rotation_bits(uint8_t r) {
  switch (r & 3u) {
    case 1: return dcs::MADCTL_MV | dcs::MADCTL_MX;
    case 2: return dcs::MADCTL_MX | dcs::MADCTL_MY;
    case 3: return dcs::MADCTL_MV | dcs::MADCTL_MY;
    default: return 0;
  }
}
void put_be16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v >> 8);
  p[1] = static_cast<uint8_t>(v & 0xFFu);
}
}  // namespace

DcsPanel::DcsPanel(Bus& bus, const DcsPanelDesc& desc, uint8_t rotation, PixelFormat format,
                   InitSeq init_override) noexcept
    : BusPanel(bus),
      desc_(desc),
      init_(init_override.empty() ? desc.init : init_override),
      rotation_(static_cast<uint8_t>(rotation & 3u)),
      format_(format == PixelFormat::rgb666 ? PixelFormat::rgb666 : PixelFormat::rgb565_be),
      frame_format_(format_) {
  const uint8_t mirror = static_cast<uint8_t>(desc.madctl_base & (dcs::MADCTL_MX | dcs::MADCTL_MY));
  const uint8_t extra = static_cast<uint8_t>(desc.madctl_base & ~(dcs::MADCTL_MX | dcs::MADCTL_MY | dcs::MADCTL_MV));
  madctl_ = static_cast<uint8_t>((rotation_bits(rotation_) ^ mirror) | extra);
  const bool mv = (madctl_ & dcs::MADCTL_MV) != 0;
  const bool mx = (madctl_ & dcs::MADCTL_MX) != 0;
  const bool my = (madctl_ & dcs::MADCTL_MY) != 0;
  // GRAM column/row where the glass starts, as the (pre-mirror) counters see it.
  const uint16_t col0 = mx ? static_cast<uint16_t>(desc.ram_w - desc.glass_x - desc.glass_w) : desc.glass_x;
  const uint16_t row0 = my ? static_cast<uint16_t>(desc.ram_h - desc.glass_y - desc.glass_h) : desc.glass_y;
  xoff_ = mv ? row0 : col0;
  yoff_ = mv ? col0 : row0;
  width_ = mv ? desc.glass_h : desc.glass_w;
  height_ = mv ? desc.glass_w : desc.glass_h;
}

void DcsPanel::send_colmod() noexcept {
  const uint8_t v = frame_format_ == PixelFormat::rgb666 ? dcs::COLMOD_18BIT : dcs::COLMOD_16BIT;
  send_command(bus_, dcs::COLMOD, &v, 1, Dc::data);
}

BusStatus DcsPanel::init() noexcept {
  bus_.clear_status();
  bus_.set_backlight(false);
  bus_.set_reset(true);
  bus_.delay_us(desc_.reset_pulse_us);
  bus_.set_reset(false);
  bus_.delay_ms(desc_.reset_wait_ms);
  if (!run_init_seq(bus_, init_, Dc::data)) {
    status_ = BusStatus::protocol;
    return status_;
  }
  frame_format_ = format_;
  send_colmod();
  send_command(bus_, dcs::MADCTL, &madctl_, 1, Dc::data);
  bus_.set_backlight(true);
  return finish_init();
}

void DcsPanel::set_window(uint16_t x0, uint16_t y0, uint16_t x1, uint16_t y1) noexcept {
  uint8_t p[4];
  put_be16(p, static_cast<uint16_t>(x0 + xoff_));
  put_be16(p + 2, static_cast<uint16_t>(x1 + xoff_));
  send_command(bus_, dcs::CASET, p, 4, Dc::data);
  put_be16(p, static_cast<uint16_t>(y0 + yoff_));
  put_be16(p + 2, static_cast<uint16_t>(y1 + yoff_));
  send_command(bus_, dcs::RASET, p, 4, Dc::data);
  send_command(bus_, dcs::RAMWR, nullptr, 0, Dc::data);
}

bool DcsPanel::begin_frame(const FrameInfo& info) noexcept {
  in_frame_ = false;
  bus_.wait_all();  // a previous frame's transfers go first (end_frame waited already)
  if (!start_frame(info, rect_)) return false;
  bus_.clear_status();
  info_ = info;
  if (info.format != frame_format_) {
    frame_format_ = info.format;
    send_colmod();
  }
  // Every frame sets its whole window: whatever a failed frame left in the
  // controller's address counters, this one starts at its own first pixel.
  set_window(rect_.x, rect_.y, static_cast<uint16_t>(rect_.x + rect_.w - 1),
             static_cast<uint16_t>(rect_.y + rect_.h - 1));
  in_frame_ = true;
  return bus_.status() == BusStatus::ok;
}

bool DcsPanel::acquire_lines(uint16_t y, uint16_t count, uint8_t** buffer) noexcept {
  (void)y;
  *buffer = nullptr;
  if (!in_frame_) return false;
  if (ring_ == nullptr || size_t{count} * info_.stride > ring_->bytes_each()) return true;
  bus_.wait(ring_->next_ticket());  // its last transfer must have left the buffer
  if (bus_.status() != BusStatus::ok) return false;
  *buffer = ring_->next();
  return true;
}

bool DcsPanel::write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept {
  if (!in_frame_) return false;
  // A ring buffer the renderer filled: started, not waited for (acquire_lines waits).
  const bool async = ring_ != nullptr && data == ring_->next();
  const size_t bpp = bits_per_pixel(frame_format_) / 8u;
  const size_t off = rect_.x * bpp, n = rect_.w * bpp;
  for (uint16_t i = 0; i < count; ++i) {
    const uint32_t line = static_cast<uint32_t>(y) + i;
    if (line < rect_.y || line >= static_cast<uint32_t>(rect_.y) + rect_.h) continue;
    const uint8_t* p = data + i * info_.stride + off;
    if (async) {
      bus_.start_write(Dc::data, Rate::pixel, p, n);
    } else {
      bus_.write(Dc::data, Rate::pixel, p, n);
    }
  }
  if (async) ring_->submit(bus_.writes_started());
  return bus_.status() == BusStatus::ok;
}


}  // namespace fixel::display
