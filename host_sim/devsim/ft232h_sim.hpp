// devsim/ft232h_sim.hpp - an FT232H in MPSSE mode, at the USB request level.
//
// Owns: the FTDI vendor requests (reset, purge, latency, bitmode), the MPSSE
// command decoder over the bulk OUT stream (commands may straddle bulk
// transfers), the bulk IN replies (two modem status bytes per packet, then
// data, e.g. 0xFA 0xAA for a bad opcode), and the pins: GPIO writes (0x80,
// 0x82) become the panel's D/C and reset levels, "bytes out" become SPI
// bytes to the attached SpiDevice while CS is low. It flags what a real
// bridge would get wrong: data opcodes other than mode-0 MSB-first bytes out,
// data before MPSSE mode, SCK not idling low, clocking with CS high,
// D/C or reset pins not configured as outputs.
#pragma once
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "devsim/spi_device.hpp"

namespace fixel::devsim {

class Ft232hSim {
 public:
  // `now_us` gives the virtual time the panel sees.
  Ft232hSim(SpiDevice& panel, int dc_pin, int reset_pin, std::function<uint64_t()> now_us);

  // Vendor OUT request to the device (FTDI SIO requests). Returns 0 or -1 (stall).
  int control_out(uint8_t request, uint16_t value, uint16_t index);
  void bulk_out(const uint8_t* p, size_t n);
  // Fills up to n bytes of one IN packet; returns the count (>= 2 status bytes).
  size_t bulk_in(uint8_t* p, size_t n);
  // The chip lost power (USB replug): MPSSE state gone, the panel keeps its own.
  void power_cycle();

  const std::vector<std::string>& errors() const { return errors_; }
  uint32_t sck_hz() const;
  uint64_t spi_bytes() const { return spi_bytes_; }
  bool mpsse_mode() const { return mpsse_; }

 private:
  void byte(uint8_t b);
  void apply_pins();
  void error(const std::string& s) { if (errors_.size() < 64) errors_.push_back(s); }

  SpiDevice& panel_;
  int dc_pin_, reset_pin_;
  std::function<uint64_t()> now_;
  std::vector<std::string> errors_;
  bool mpsse_ = false;
  uint16_t value_ = 0, dir_ = 0;
  bool reset_level_ = true;
  bool div5_ = true;
  uint16_t divisor_ = 0;
  // Decoder state.
  uint8_t op_ = 0;
  unsigned need_ = 0;          // header bytes still expected for op_
  uint8_t hdr_[2] = {0, 0};
  unsigned hdr_n_ = 0;
  uint32_t data_left_ = 0;     // payload bytes of a "bytes out" command still expected
  std::vector<uint8_t> chunk_; // payload collected in this bulk transfer
  std::deque<uint8_t> reply_;
  uint64_t spi_bytes_ = 0;
};

}  // namespace fixel::devsim
