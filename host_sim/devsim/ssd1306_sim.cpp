#include "devsim/ssd1306_sim.hpp"

#include <cstdio>

namespace fixel::devsim {

namespace {
int params_of(uint8_t c) {
  if (c <= 0x1F || (c >= 0x40 && c <= 0x7F) || (c >= 0xB0 && c <= 0xB7)) return 0;
  switch (c) {
    case 0x20: case 0x81: case 0x8D: case 0xA8: case 0xD3: case 0xD5: case 0xD9: case 0xDA: case 0xDB: return 1;
    case 0x21: case 0x22: return 2;
    case 0xA0: case 0xA1: case 0xA4: case 0xA5: case 0xA6: case 0xA7: case 0xAE: case 0xAF:
    case 0xC0: case 0xC8: case 0xE3: return 0;
    default: return -1;
  }
}
}  // namespace

Ssd1306Sim::Ssd1306Sim(unsigned rows) : rows_(rows == 32 ? 32 : 64), ram_(8 * 128, 0) {}

void Ssd1306Sim::reset_line(bool asserted, uint64_t) {
  if (asserted) { in_reset_ = true; return; }
  if (!in_reset_) return;
  in_reset_ = false;
  on_ = pump_ = seg_remap_ = com_dec_ = false;
  mode_ = 2;
  need_ = 0;
  c0_ = 0; c1_ = 127; p0_ = 0; p1_ = 7; col_ = page_ = 0;
}

void Ssd1306Sim::command_byte(uint8_t b) {
  if (need_ == 0) {
    const int n = params_of(b);
    if (n < 0) {
      char m[48];
      std::snprintf(m, sizeof m, "unknown command 0x%02X", b);
      error(m);
      return;
    }
    cmd_ = b;
    params_.clear();
    need_ = static_cast<unsigned>(n);
    if (need_ != 0) return;
  } else {
    params_.push_back(b);
    if (--need_ != 0) return;
  }
  switch (cmd_) {
    case 0x20: mode_ = params_[0] & 3u; break;
    case 0x21:
      if (params_[0] > params_[1] || params_[1] > 127) error("column window outside 0..127");
      c0_ = col_ = params_[0] & 127u; c1_ = params_[1] & 127u; window_set_ = true;
      break;
    case 0x22:
      if (params_[0] > params_[1] || params_[1] >= rows_ / 8) error("page window outside the RAM");
      p0_ = page_ = params_[0] & 7u; p1_ = params_[1] & 7u; window_set_ = true;
      break;
    case 0x8D: pump_ = (params_[0] & 0x04) != 0; break;
    case 0xA0: seg_remap_ = false; break;
    case 0xA1: seg_remap_ = true; break;
    case 0xC0: com_dec_ = false; break;
    case 0xC8: com_dec_ = true; break;
    case 0xAE: on_ = false; break;
    case 0xAF: on_ = true; break;
    default: break;
  }
}

void Ssd1306Sim::spi_bytes(bool dc, const uint8_t* p, size_t n, uint64_t) {
  if (in_reset_) { error("bytes sent during reset"); return; }
  for (size_t i = 0; i < n; ++i) {
    if (!dc) { command_byte(p[i]); continue; }
    if (need_ != 0) { error("data while a command waits for its parameters"); need_ = 0; }
    if (!window_set_) { error("data before any window"); window_set_ = true; }
    if (mode_ == 2) error("page addressing mode: the driver expects horizontal (0x20 0x00)");
    ram_[page_ * 128 + col_] = p[i];
    if (mode_ == 1) {  // vertical
      if (++page_ > p1_) { page_ = p0_; col_ = col_ >= c1_ ? c0_ : col_ + 1; }
    } else {
      if (++col_ > c1_) { col_ = c0_; page_ = page_ >= p1_ ? p0_ : page_ + 1; }
    }
  }
}

std::vector<uint8_t> Ssd1306Sim::visible() const {
  std::vector<uint8_t> out(rows_ * 128u, 0);
  for (unsigned r = 0; r < rows_; ++r) {
    for (unsigned c = 0; c < 128; ++c) {
      const unsigned gx = seg_remap_ ? c : 127 - c;
      const unsigned gy = com_dec_ ? r : rows_ - 1 - r;
      out[gy * 128 + gx] = (ram_[(r / 8) * 128 + c] >> (r % 8)) & 1u;
    }
  }
  return out;
}

std::string Ssd1306Sim::display_problem() const {
  if (in_reset_) return "held in reset";
  if (!pump_) return "charge pump off (no 8D 14)";
  if (!on_) return "display off (no 0xAF)";
  return "";
}

}  // namespace fixel::devsim
