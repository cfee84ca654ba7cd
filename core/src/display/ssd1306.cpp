#include "fixel/display/ssd1306.hpp"

#include "fixel/display/init_seq.hpp"

namespace fixel::display {

namespace {
constexpr uint8_t kInit[] = {
    0xAE, 0,        // display off
    0xD5, 1, 0x80,  // clock divide / oscillator
    0xD3, 1, 0x00,  // display offset
    0x40, 0,        // start line 0
    0x8D, 1, 0x14,  // charge pump on
    0x20, 1, 0x00,  // horizontal addressing mode
    0x81, 1, 0xCF,  // contrast
    0xD9, 1, 0xF1,  // precharge
    0xDB, 1, 0x40,  // VCOMH deselect
    0xA4, 0,        // resume to RAM content
    0xA6, 0,        // normal (not inverted)
};
}  // namespace

Ssd1306Panel::Ssd1306Panel(Bus& bus, uint8_t rotation, uint16_t rows) noexcept
    : BusPanel(bus), flipped_((rotation & 3u) == 2), rows_(rows == 32 ? 32 : 64) {}

BusStatus Ssd1306Panel::init() noexcept {
  bus_.clear_status();
  bus_.set_reset(true);
  bus_.delay_us(10);  // RES# low >= 3 us
  bus_.set_reset(false);
  bus_.delay_ms(1);
  run_init_seq(bus_, init_seq(kInit), Dc::command);
  const uint8_t mux = static_cast<uint8_t>(rows_ - 1);
  send_command(bus_, 0xA8, &mux, 1, Dc::command);
  const uint8_t compins = rows_ == 32 ? 0x02 : 0x12;
  send_command(bus_, 0xDA, &compins, 1, Dc::command);
  // Modules are wired so that A1 + C8 is upright; rotation 2 undoes both.
  const uint8_t seg = flipped_ ? ssd1306::SEG_REMAP_OFF : ssd1306::SEG_REMAP_ON;
  const uint8_t com = flipped_ ? ssd1306::COM_SCAN_INC : ssd1306::COM_SCAN_DEC;
  send_command(bus_, seg, nullptr, 0, Dc::command);
  send_command(bus_, com, nullptr, 0, Dc::command);
  send_command(bus_, 0xAF, nullptr, 0, Dc::command);
  bus_.delay_ms(100);  // VCC settles after display on
  return finish_init();
}

bool Ssd1306Panel::begin_frame(const FrameInfo& info) noexcept {
  in_frame_ = false;
  if (!start_frame(info, rect_)) return false;
  const uint16_t y1 = static_cast<uint16_t>((rect_.y + rect_.h - 1u) | 7u);
  rect_.y = static_cast<uint16_t>(rect_.y & ~7u);
  rect_.h = static_cast<uint16_t>(y1 + 1 - rect_.y);
  bus_.clear_status();
  stride_ = info.stride;
  const uint8_t cols[2] = {static_cast<uint8_t>(rect_.x), static_cast<uint8_t>(rect_.x + rect_.w - 1)};
  const uint8_t pages[2] = {static_cast<uint8_t>(rect_.y / 8), static_cast<uint8_t>(y1 / 8)};
  send_command(bus_, ssd1306::SET_COLUMN_ADDR, cols, 2, Dc::command);
  send_command(bus_, ssd1306::SET_PAGE_ADDR, pages, 2, Dc::command);
  for (uint8_t& b : page_) b = 0;
  in_frame_ = true;
  return bus_.status() == BusStatus::ok;
}

bool Ssd1306Panel::write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept {
  if (!in_frame_) return false;
  for (uint16_t i = 0; i < count; ++i) {
    const uint32_t line = static_cast<uint32_t>(y) + i;
    if (line < rect_.y || line >= static_cast<uint32_t>(rect_.y) + rect_.h) continue;
    const uint8_t* src = data + i * stride_;
    const uint8_t bit = static_cast<uint8_t>(1u << (line & 7u));
    for (uint32_t x = rect_.x; x < static_cast<uint32_t>(rect_.x) + rect_.w; ++x) {
      if ((static_cast<uint32_t>(src[x >> 3]) >> (7u - (x & 7u))) & 1u) page_[x - rect_.x] = static_cast<uint8_t>(page_[x - rect_.x] | bit);
    }
    if ((line & 7u) == 7u) {
      bus_.write(Dc::data, Rate::pixel, page_, rect_.w);
      for (uint8_t& b : page_) b = 0;
    }
  }
  return bus_.status() == BusStatus::ok;
}


}  // namespace fixel::display
