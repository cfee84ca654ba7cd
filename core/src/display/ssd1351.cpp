#include "fixel/display/ssd1351.hpp"

namespace fixel::display {

namespace {
constexpr uint8_t kInit[] = {
    0xFD, 1, 0x12,              // unlock the interface
    0xFD, 1, 0xB1,              // unlock A2, B1, B3, BB, BE, C1
    0xAE, 0,                    // display off
    0xB3, 1, 0xF1,              // clock divider / oscillator
    0xCA, 1, 0x7F,              // MUX ratio 128
    0xA1, 1, 0x00,              // start line
    0xA2, 1, 0x00,              // display offset
    0xB5, 1, 0x00,              // GPIO
    0xAB, 1, 0x01,              // internal VDD regulator
    0xB1, 1, 0x32,              // precharge phases
    0xBE, 1, 0x05,              // VCOMH
    0xA6, 0,                    // normal display
    0xC1, 3, 0xC8, 0x80, 0xC8,  // contrast A, B, C
    0xC7, 1, 0x0F,              // master current
    0xB4, 3, 0xA0, 0xB5, 0x55,  // segment low voltage
    0xB6, 1, 0x01,              // second precharge
    0xAF, 0,                    // display on
};
}  // namespace

Ssd1351Panel::Ssd1351Panel(Bus& bus, uint8_t rotation, uint16_t rows) noexcept
    : BusPanel(bus), rotation_(static_cast<uint8_t>(rotation & 3u)), rows_(rows == 96 ? 96 : 128) {}

uint8_t Ssd1351Panel::remap() const noexcept {
  switch (rotation_) {
    case 1: return 0x77;
    case 2: return 0x66;
    case 3: return 0x65;
    default: return 0x74;
  }
}

BusStatus Ssd1351Panel::init() noexcept {
  bus_.clear_status();
  bus_.set_reset(true);
  bus_.delay_us(20);  // RES low >= 2 us
  bus_.set_reset(false);
  bus_.delay_ms(2);
  run_init_seq(bus_, init_seq(kInit), Dc::data);
  const uint8_t r = remap();
  send_command(bus_, ssd1351::SET_REMAP, &r, 1, Dc::data);
  return finish_init();
}

bool Ssd1351Panel::begin_frame(const FrameInfo& info) noexcept {
  in_frame_ = false;
  if (!start_frame(info, rect_)) return false;
  bus_.clear_status();
  stride_ = info.stride;
  const uint8_t x0 = static_cast<uint8_t>(rect_.x), x1 = static_cast<uint8_t>(rect_.x + rect_.w - 1);
  const uint8_t y0 = static_cast<uint8_t>(rect_.y), y1 = static_cast<uint8_t>(rect_.y + rect_.h - 1);
  // With vertical increment the column counter walks the image's y.
  const uint8_t col[2] = {vertical() ? y0 : x0, vertical() ? y1 : x1};
  const uint8_t row[2] = {vertical() ? x0 : y0, vertical() ? x1 : y1};
  send_command(bus_, ssd1351::SET_COLUMN, col, 2, Dc::data);
  send_command(bus_, ssd1351::SET_ROW, row, 2, Dc::data);
  send_command(bus_, ssd1351::WRITE_RAM, nullptr, 0, Dc::data);
  in_frame_ = true;
  return bus_.status() == BusStatus::ok;
}

bool Ssd1351Panel::write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept {
  if (!in_frame_) return false;
  for (uint16_t i = 0; i < count; ++i) {
    const uint32_t line = static_cast<uint32_t>(y) + i;
    if (line < rect_.y || line >= static_cast<uint32_t>(rect_.y) + rect_.h) continue;
    bus_.write(Dc::data, Rate::pixel, data + i * stride_ + rect_.x * 2u, rect_.w * 2u);
  }
  return bus_.status() == BusStatus::ok;
}


}  // namespace fixel::display
