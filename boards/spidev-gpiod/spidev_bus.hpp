// boards/spidev-gpiod/spidev_bus.hpp - display::Bus over Linux spidev with GPIO
// lines for D/C, reset and backlight.
//
// Owns: how the panel's byte stream becomes SPI_IOC_MESSAGE transfers: bytes
// with the same D/C level and speed class are gathered and sent in transfers
// of at most the spidev buffer size (/sys/module/spidev/parameters/bufsiz,
// 4096 by default: larger messages fail with EMSGSIZE); D/C is set on its GPIO
// line before each transfer; command bytes and parameters go at the command
// speed (<= 10 MHz, as Linux's mipi-dbi does), pixel data at the full speed.
// SpiPort and GpioPort are the seams (linux_spidev.hpp, gpiod_lines.hpp are
// the real ones); tests put a panel simulator behind them.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fixel/display/bus.hpp"
#include "common/clock.hpp"

namespace fixel::boards {

class SpiPort {
 public:
  virtual ~SpiPort() = default;
  // SPI mode (0..3), 8 bits per word, the device's max speed. 0 or -errno.
  virtual int configure(uint8_t mode, uint32_t max_hz) = 0;
  // One SPI_IOC_MESSAGE with one transfer; returns bytes transferred or -errno.
  virtual int transfer(const uint8_t* tx, size_t len, uint32_t speed_hz) = 0;
};

class GpioPort {
 public:
  virtual ~GpioPort() = default;
  // Drives an output line (requested beforehand); 0 or -errno.
  virtual int set(int line, bool value) = 0;
};

struct SpidevConfig {
  std::string device = "/dev/spidev0.0";
  uint8_t mode = 0;
  uint32_t hz = 32000000;
  uint32_t command_hz = 10000000;
  size_t bufsiz = 4096;
  int dc_line = 25, reset_line = 27, backlight_line = 24;  // BCM numbers of the common Pi HATs; -1 = none
};

// Reads /sys/module/spidev/parameters/bufsiz (or `path`); 4096 when absent.
size_t read_spidev_bufsiz(const std::string& path = "/sys/module/spidev/parameters/bufsiz");

struct SpidevCounts {
  uint64_t messages = 0, bytes = 0, gpio_writes = 0, max_message = 0;
};

class SpidevBus final : public display::Bus {
 public:
  SpidevBus(SpiPort& spi, GpioPort& gpio, Clock& clock, SpidevConfig cfg);
  display::BusStatus configure();  // mode + speed on the port
  std::string last_error() const { return error_text_; }

  void write(display::Dc dc, display::Rate rate, const uint8_t* p, size_t n) override;
  void set_reset(bool asserted) override;
  void set_backlight(bool on) override;
  void delay_us(uint32_t us) override;
  void flush() override;
  display::BusStatus status() const override { return status_; }
  void clear_status() override;
  const SpidevCounts& counts() const { return counts_; }

 private:
  void fail_errno(int neg_errno, const char* what);
  void set_line(int line, bool v, int* cache);
  SpiPort& spi_;
  GpioPort& gpio_;
  Clock& clock_;
  SpidevConfig cfg_;
  std::vector<uint8_t> buf_;
  display::Dc buf_dc_ = display::Dc::command;
  display::Rate buf_rate_ = display::Rate::control;
  int dc_state_ = -1, reset_state_ = -1, bl_state_ = -1;
  display::BusStatus status_ = display::BusStatus::ok;
  std::string error_text_;
  SpidevCounts counts_;
};

display::BusStatus errno_status(int err);

}  // namespace fixel::boards
