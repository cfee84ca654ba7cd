#include "devsim/ssd1351_sim.hpp"

#include <cstdio>

namespace fixel::devsim {

namespace {
int params_of(uint8_t c) {
  switch (c) {
    case 0x15: case 0x75: return 2;
    case 0x5C: return -1;
    case 0xA0: case 0xA1: case 0xA2: case 0xAB: case 0xB1: case 0xB3: case 0xB5: case 0xB6:
    case 0xBB: case 0xBE: case 0xC7: case 0xCA: case 0xFD: return 1;
    case 0xA4: case 0xA5: case 0xA6: case 0xA7: case 0xAE: case 0xAF: case 0xB9: case 0xD1: case 0xE3: return 0;
    case 0xB2: case 0xB4: case 0xC1: return 3;
    case 0xB8: return 63;
    default: return -2;
  }
}
bool locked_cmd(uint8_t c) { return c == 0xA2 || c == 0xB1 || c == 0xB3 || c == 0xBB || c == 0xBE || c == 0xC1; }
std::string hex2(unsigned v) { char b[8]; std::snprintf(b, sizeof b, "0x%02X", v & 0xFFu); return b; }
}  // namespace

Ssd1351Sim::Ssd1351Sim() : ram_(128 * 128, 0) {}

void Ssd1351Sim::reset_line(bool asserted, uint64_t t) {
  if (asserted) { in_reset_ = true; return; }
  if (!in_reset_) return;
  in_reset_ = false;
  have_cmd_ = writing_ = on_ = unlocked_ = false;
  remap_ = 0x40;
  c0_ = r0_ = 0; c1_ = r1_ = 127; col_ = row_ = 0;
  ready_at_ = t + 1000;  // the module needs ~1 ms after RES# high
}

void Ssd1351Sim::end() {
  if (!have_cmd_) return;
  const int want = params_of(cmd_);
  if (want >= 0 && static_cast<int>(params_.size()) != want) {
    error("command " + hex2(cmd_) + " got " + std::to_string(params_.size()) + " parameter(s), expects " + std::to_string(want));
  }
  if (writing_ && have_hi_) error("write RAM ended inside a pixel");
  have_cmd_ = writing_ = have_hi_ = false;
}

void Ssd1351Sim::begin(uint8_t c, uint64_t t) {
  end();
  if (t < ready_at_) error("command " + hex2(c) + " during the reset delay");
  if (params_of(c) == -2) error("unknown command " + hex2(c));
  if (!unlocked_ && locked_cmd(c)) error("command " + hex2(c) + " while locked (send FD B1 first)");
  have_cmd_ = true;
  cmd_ = c;
  params_.clear();
  if (c == 0xAF) on_ = true;
  if (c == 0xAE) on_ = false;
  if (c == 0x5C) {
    writing_ = true;
    col_ = c0_;
    row_ = r0_;
    if ((remap_ >> 6) >= 2) error("colour depth 262k set; the driver streams 65k (RGB565)");
  }
}

void Ssd1351Sim::param(uint8_t b) {
  const int want = params_of(cmd_);
  if (want >= 0 && static_cast<int>(params_.size()) >= want) {
    if (static_cast<int>(params_.size()) == want) error("data after command " + hex2(cmd_) + " (pixel data before 0x5C?)");
    params_.push_back(b);
    return;
  }
  params_.push_back(b);
  const size_t k = params_.size();
  if (cmd_ == 0xFD && b == 0xB1) unlocked_ = true;
  if (cmd_ == 0xFD && b == 0xB0) unlocked_ = false;
  if (cmd_ == 0xA0) remap_ = b;
  if ((cmd_ == 0x15 || cmd_ == 0x75) && k == 2) {
    const uint8_t s = params_[0], e = params_[1];
    if (s > e || e > 127) error(std::string(cmd_ == 0x15 ? "column" : "row") + " window " + std::to_string(s) + ".." +
                                std::to_string(e) + " outside 0..127");
    if (cmd_ == 0x15) { c0_ = s; c1_ = e; } else { r0_ = s; r1_ = e; }
  }
}

void Ssd1351Sim::pixel(uint8_t b) {
  if (!have_hi_) { hi_ = b; have_hi_ = true; return; }
  have_hi_ = false;
  if (col_ <= 127 && row_ <= 127) ram_[row_ * 128u + col_] = static_cast<uint16_t>((hi_ << 8) | b);
  const bool vertical = (remap_ & 0x01) != 0;
  if (vertical) {
    if (row_ >= r1_) { row_ = r0_; col_ = col_ >= c1_ ? c0_ : static_cast<uint8_t>(col_ + 1); }
    else ++row_;
  } else {
    if (col_ >= c1_) { col_ = c0_; row_ = row_ >= r1_ ? r0_ : static_cast<uint8_t>(row_ + 1); }
    else ++col_;
  }
}

void Ssd1351Sim::spi_bytes(bool dc, const uint8_t* p, size_t n, uint64_t t) {
  if (in_reset_) { error("bytes sent during reset"); return; }
  for (size_t i = 0; i < n; ++i) {
    if (!dc) begin(p[i], t);
    else if (!have_cmd_) { error("data before any command"); return; }
    else if (writing_) pixel(p[i]);
    else param(p[i]);
  }
}

std::vector<uint16_t> Ssd1351Sim::visible() const {
  std::vector<uint16_t> out(128 * 128);
  for (unsigned row = 0; row < 128; ++row) {
    for (unsigned col = 0; col < 128; ++col) {
      const unsigned seg = (remap_ & 0x02) ? 127 - col : col;
      const unsigned com = (remap_ & 0x10) ? 127 - row : row;
      uint16_t v = ram_[row * 128 + col];
      if (!(remap_ & 0x04)) v = static_cast<uint16_t>(((v & 0x1F) << 11) | (v & 0x07E0) | (v >> 11));  // A-B-C order
      out[(127 - com) * 128 + seg] = v;
    }
  }
  return out;
}

std::string Ssd1351Sim::display_problem() const {
  if (in_reset_) return "held in reset";
  if (!on_) return "display off (no 0xAF)";
  return "";
}

}  // namespace fixel::devsim
