#include "devsim/ft232h_sim.hpp"

#include <cstdio>

namespace fixel::devsim {

namespace {
constexpr int kSck = 0, kCs = 3;
std::string hex2(unsigned v) { char b[8]; std::snprintf(b, sizeof b, "0x%02X", v & 0xFFu); return b; }
// Header bytes after the opcode (-1: not an opcode this model knows).
int header_len(uint8_t op) {
  switch (op) {
    case 0x80: case 0x82: case 0x86: return 2;
    case 0x84: case 0x85: case 0x87: case 0x8A: case 0x8B: case 0x8C: case 0x8D: case 0x96: case 0x97: return 0;
    case 0x10: case 0x11: case 0x18: case 0x19: case 0x31: case 0x39: return 2;  // byte data, length
    default: return -1;
  }
}
}  // namespace

Ft232hSim::Ft232hSim(SpiDevice& panel, int dc_pin, int reset_pin, std::function<uint64_t()> now_us)
    : panel_(panel), dc_pin_(dc_pin), reset_pin_(reset_pin), now_(std::move(now_us)) {}

void Ft232hSim::power_cycle() {
  mpsse_ = false;
  value_ = dir_ = 0;
  div5_ = true;
  divisor_ = 0;
  need_ = hdr_n_ = 0;
  data_left_ = 0;
  reply_.clear();
}

uint32_t Ft232hSim::sck_hz() const { return (div5_ ? 6000000u : 30000000u) / (1u + divisor_); }

int Ft232hSim::control_out(uint8_t request, uint16_t value, uint16_t index) {
  if (index != 1) { error("vendor request for interface index " + std::to_string(index) + ", FT232H has only A (1)"); return -1; }
  switch (request) {
    case 0x00:  // SIO_RESET
      if (value == 1) reply_.clear();
      if (value == 0) { need_ = hdr_n_ = 0; data_left_ = 0; reply_.clear(); }
      return 0;
    case 0x09: return 0;  // latency timer
    case 0x0B: {          // bitmode
      const uint8_t mode = static_cast<uint8_t>(value >> 8);
      if (mode == 0x00) { mpsse_ = false; need_ = hdr_n_ = 0; data_left_ = 0; }
      else if (mode == 0x02) { mpsse_ = true; need_ = hdr_n_ = 0; data_left_ = 0; }
      else { error("bitmode " + hex2(mode) + " is not MPSSE"); return -1; }
      return 0;
    }
    default: error("unexpected vendor request " + hex2(request)); return -1;
  }
}

void Ft232hSim::apply_pins() {
  if (reset_pin_ >= 0) {
    const bool level = (value_ >> reset_pin_) & 1u;
    if (!((dir_ >> reset_pin_) & 1u)) return;
    if (level != reset_level_) {
      reset_level_ = level;
      panel_.reset_line(!level, now_());
    }
  }
}

void Ft232hSim::byte(uint8_t b) {
  if (data_left_ > 0) {
    chunk_.push_back(b);
    --data_left_;
    return;
  }
  if (need_ > 0) {
    hdr_[hdr_n_++] = b;
    if (--need_ > 0) return;
    switch (op_) {
      case 0x80: case 0x82: {
        const int sh = op_ == 0x82 ? 8 : 0;
        value_ = static_cast<uint16_t>((value_ & ~(0xFF << sh)) | (hdr_[0] << sh));
        dir_ = static_cast<uint16_t>((dir_ & ~(0xFF << sh)) | (hdr_[1] << sh));
        if (op_ == 0x80 && (value_ & (1u << kSck))) error("SCK idles high: not SPI mode 0");
        apply_pins();
        break;
      }
      case 0x86: divisor_ = static_cast<uint16_t>(hdr_[0] | (hdr_[1] << 8)); break;
      default:  // a data command: length n - 1
        if (op_ != 0x11) error("data opcode " + hex2(op_) + " is not mode-0 MSB-first bytes out (0x11)");
        data_left_ = static_cast<uint32_t>(hdr_[0] | (hdr_[1] << 8)) + 1u;
        break;
    }
    hdr_n_ = 0;
    return;
  }
  op_ = b;
  const int h = header_len(b);
  if (h < 0) {
    // The chip answers an unknown opcode with 0xFA and the opcode.
    reply_.push_back(0xFA);
    reply_.push_back(b);
    if (b != 0xAA && b != 0xAB) error("unknown MPSSE opcode " + hex2(b));
    return;
  }
  switch (b) {
    case 0x8A: div5_ = false; break;
    case 0x8B: div5_ = true; break;
    default: break;
  }
  need_ = static_cast<unsigned>(h);
  hdr_n_ = 0;
}

void Ft232hSim::bulk_out(const uint8_t* p, size_t n) {
  if (!mpsse_) { error("bulk data before MPSSE mode"); return; }
  for (size_t i = 0; i < n; ++i) {
    const bool was_data = data_left_ > 0;
    byte(p[i]);
    // Deliver payload bytes at command end or at the end of this transfer.
    if (was_data && (data_left_ == 0 || i + 1 == n) && !chunk_.empty()) {
      if ((value_ >> kCs) & 1u) error("SPI bytes clocked with CS high");
      if (dc_pin_ >= 0 && !((dir_ >> dc_pin_) & 1u)) error("D/C pin is not an output");
      const bool dc = dc_pin_ >= 0 && ((value_ >> dc_pin_) & 1u);
      panel_.spi_bytes(dc, chunk_.data(), chunk_.size(), now_());
      spi_bytes_ += chunk_.size();
      chunk_.clear();
    }
  }
}

size_t Ft232hSim::bulk_in(uint8_t* p, size_t n) {
  if (n < 2) return 0;
  p[0] = 0x32;  // modem status
  p[1] = 0x60;  // line status
  size_t k = 2;
  while (k < n && !reply_.empty()) {
    p[k++] = reply_.front();
    reply_.pop_front();
  }
  return k;
}

}  // namespace fixel::devsim
