#include "devsim/ssd0323_sim.hpp"

#include <cstdio>
#include <cstring>

namespace fixel::devsim {

namespace {
// Parameters per command; -1 = unknown to the datasheet / QEMU.
int params_of(uint8_t c) {
  switch (c) {
    case 0x15: case 0x75: return 2;
    case 0x81: case 0xA0: case 0xA1: case 0xA2: case 0xA8: case 0xAD:
    case 0xB1: case 0xB2: case 0xB3: case 0xBC: case 0xBE: case 0xBF: return 1;
    case 0x84: case 0x85: case 0x86: case 0xA4: case 0xA5: case 0xA6: case 0xA7:
    case 0xAE: case 0xAF: case 0xE3: return 0;
    case 0xB8: return 8;
    default: return -1;
  }
}
}  // namespace

Ssd0323Sim::Ssd0323Sim() { std::memset(gram_, 0, sizeof gram_); }

void Ssd0323Sim::reset_line(bool asserted, uint64_t) {
  if (asserted) { in_reset_ = true; return; }
  if (!in_reset_) return;
  in_reset_ = false;
  on_ = false;
  cmd_len_ = 0;
  remap_ = 0;
  col_ = col_start_ = 0; col_end_ = 63; row_ = row_start_ = 0; row_end_ = 79;
}

void Ssd0323Sim::command_byte(uint8_t b) {
  if (cmd_len_ == 0) {
    cmd_ = b;
    if (params_of(b) < 0) {
      char m[64];
      std::snprintf(m, sizeof m, "unknown command 0x%02X", b);
      error(m);
      return;
    }
  } else {
    cmd_data_[cmd_len_ - 1] = b;
  }
  ++cmd_len_;
  if (static_cast<int>(cmd_len_) <= params_of(cmd_)) return;  // wait for the parameters
  switch (cmd_) {
    case 0x15:
      if (cmd_data_[0] > cmd_data_[1] || cmd_data_[1] > 63) error("column window outside 0..63 bytes");
      col_ = col_start_ = cmd_data_[0] % 64u;
      col_end_ = cmd_data_[1] % 64u;
      window_set_ = true;
      break;
    case 0x75:
      if (cmd_data_[0] > cmd_data_[1] || cmd_data_[1] > 79) error("row window outside 0..79");
      row_ = row_start_ = cmd_data_[0] % 80u;
      row_end_ = cmd_data_[1] % 80u;
      window_set_ = true;
      break;
    case 0xA0:
      remap_ = cmd_data_[0];
      if (remap_ & 0x04) error("vertical address increment set (remap bit 2)");
      break;
    case 0xAE: on_ = false; break;
    case 0xAF: on_ = true; break;
    default: break;
  }
  cmd_len_ = 0;
}

void Ssd0323Sim::spi_bytes(bool dc, const uint8_t* p, size_t n, uint64_t) {
  if (in_reset_) { error("bytes sent during reset"); return; }
  for (size_t i = 0; i < n; ++i) {
    if (!dc) { command_byte(p[i]); continue; }
    if (cmd_len_ != 0) { error("data while a command waits for its parameters"); cmd_len_ = 0; }
    if (!window_set_) { error("data before any 0x15/0x75 window"); window_set_ = true; }
    gram_[col_ + row_ * 64] = p[i];
    if (remap_ & 0x04) {
      if (++row_ > row_end_) { row_ = row_start_; ++col_; }
      if (col_ > col_end_) col_ = col_start_;
    } else {
      if (++col_ > col_end_) { ++row_; col_ = col_start_; }
      if (row_ > row_end_) row_ = row_start_;
    }
  }
}

std::vector<uint8_t> Ssd0323Sim::visible() const { return std::vector<uint8_t>(gram_, gram_ + 64 * 64); }

}  // namespace fixel::devsim
