#include "fixel/display/ssd0323.hpp"

#include "fixel/display/init_seq.hpp"

namespace fixel::display {

namespace {
// Only commands the datasheet lists and QEMU's model accepts.
constexpr uint8_t kInit[] = {
    0xAE, 0,                        // display off
    0xA0, 1, ssd0323::kRemap,       // remap, horizontal increment
    0xA1, 1, 0x00,                  // start line
    0xA2, 1, 0x00,                  // display offset
    0xA4, 0,                        // normal display
    0xA8, 1, 0x3F,                  // multiplex ratio 64
    0xAD, 1, 0x02,                  // DC-DC off (external VCC)
    0x81, 1, 0x33,                  // contrast
    0x86, 0,                        // full current range
    0xB2, 1, 0x23,                  // row period
    0xB3, 1, 0xF1,                  // display clock
    0xBC, 1, 0x0B,                  // precharge voltage
    0xBE, 1, 0x1C,                  // VCOMH
    0xBF, 1, 0x0D,                  // segment low voltage
    0xB8, 8, 0x01, 0x11, 0x22, 0x32, 0x43, 0x54, 0x65, 0x76,  // grey scale table, ~linear
    0xAF, 0,                        // display on
};
}  // namespace

BusStatus Ssd0323Panel::init() noexcept {
  bus_.clear_status();
  bus_.set_reset(true);
  bus_.delay_us(20);
  bus_.set_reset(false);
  bus_.delay_ms(1);
  run_init_seq(bus_, init_seq(kInit), Dc::command);
  return finish_init();
}

bool Ssd0323Panel::begin_frame(const FrameInfo& info) noexcept {
  in_frame_ = false;
  if (!start_frame(info, rect_)) return false;
  // Whole bytes: x0 even, x1 odd.
  const uint16_t x1 = static_cast<uint16_t>((rect_.x + rect_.w - 1u) | 1u);
  rect_.x = static_cast<uint16_t>(rect_.x & ~1u);
  rect_.w = static_cast<uint16_t>(x1 + 1 - rect_.x);
  bus_.clear_status();
  stride_ = info.stride;
  const uint8_t col[2] = {static_cast<uint8_t>(rect_.x / 2), static_cast<uint8_t>(x1 / 2)};
  const uint8_t row[2] = {static_cast<uint8_t>(rect_.y), static_cast<uint8_t>(rect_.y + rect_.h - 1)};
  send_command(bus_, ssd0323::SET_COLUMN, col, 2, Dc::command);
  send_command(bus_, ssd0323::SET_ROW, row, 2, Dc::command);
  in_frame_ = true;
  return bus_.status() == BusStatus::ok;
}

bool Ssd0323Panel::write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept {
  if (!in_frame_) return false;
  for (uint16_t i = 0; i < count; ++i) {
    const uint32_t line = static_cast<uint32_t>(y) + i;
    if (line < rect_.y || line >= static_cast<uint32_t>(rect_.y) + rect_.h) continue;
    bus_.write(Dc::data, Rate::pixel, data + i * stride_ + rect_.x / 2u, rect_.w / 2u);
  }
  return bus_.status() == BusStatus::ok;
}


}  // namespace fixel::display
