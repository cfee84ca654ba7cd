// devsim/spi_device.hpp - what a simulated SPI panel looks like from the link,
// and SimBus, the Bus that feeds one directly (the "perfect wire").
//
// Owns: the SpiDevice interface (reset line, SPI bytes with the D/C level,
// virtual time in microseconds) and SimBus with its byte counters, which the
// bytes-on-the-wire report reads. Transports that go through more layers
// (FT232H MPSSE, spidev) end in the same SpiDevice.
#pragma once
#include <cstddef>
#include <cstdint>

#include "fixel/display/bus.hpp"

namespace fixel::devsim {

class SpiDevice {
 public:
  virtual ~SpiDevice() = default;
  virtual void reset_line(bool asserted, uint64_t t_us) = 0;
  virtual void spi_bytes(bool dc_data, const uint8_t* p, size_t n, uint64_t t_us) = 0;
};

struct WireCounts {
  uint64_t command_bytes = 0;  // D/C low
  uint64_t data_bytes = 0;     // D/C high, control rate (parameters)
  uint64_t pixel_bytes = 0;    // D/C high or low, pixel rate
  uint64_t writes = 0;
  uint64_t total() const { return command_bytes + data_bytes + pixel_bytes; }
};

class SimBus final : public display::Bus {
 public:
  // hz > 0 advances virtual time by the bytes' transfer time.
  explicit SimBus(SpiDevice& dev, uint32_t hz = 0) : dev_(dev), hz_(hz) {}
  void write(display::Dc dc, display::Rate rate, const uint8_t* p, size_t n) override;
  void set_reset(bool asserted) override { dev_.reset_line(asserted, now_us_); }
  void set_backlight(bool on) override { backlight_ = on; }
  void delay_us(uint32_t us) override { now_us_ += us; }
  display::BusStatus status() const override { return status_; }
  void clear_status() override { status_ = display::BusStatus::ok; }

  // Test hook: after `bytes` more bytes, every write fails with `s`.
  void fail_after(uint64_t bytes, display::BusStatus s) { fail_at_ = counts_.total() + bytes; fail_status_ = s; }
  void heal() { fail_at_ = UINT64_MAX; }

  uint64_t now_us() const { return now_us_; }
  bool backlight() const { return backlight_; }
  const WireCounts& counts() const { return counts_; }
  void reset_counts() { counts_ = WireCounts{}; }

 private:
  SpiDevice& dev_;
  uint32_t hz_;
  uint64_t now_us_ = 0;
  uint64_t frac_ = 0;  // bit-times not yet a whole microsecond, in 1/hz us
  bool backlight_ = false;
  WireCounts counts_;
  display::BusStatus status_ = display::BusStatus::ok;
  uint64_t fail_at_ = UINT64_MAX;
  display::BusStatus fail_status_ = display::BusStatus::ok;
};

}  // namespace fixel::devsim
