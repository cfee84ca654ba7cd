// boards/ft232h/ft232h_bus.hpp - display::Bus over an FT232H in MPSSE mode.
//
// Owns: the check that the interface has a bulk endpoint each way (used as
// the descriptor gives them; 0x81 / 0x02 when the port cannot say), bring-up
// of the MPSSE (reset, bitmode, latency, purge, bad-command sync, clock
// divisor, pin directions), the encoding of the panel's D/C +
// byte stream into MPSSE commands (D/C, reset and backlight as GPIO writes,
// data as mode-0 "bytes out" commands, consecutive data merged into one
// command of up to 64 KiB), batching into large bulk writes, and recovery:
// after a failed transfer the stream may have stopped inside a command, so
// the next clear_status() resets and re-syncs the MPSSE (and reopens the
// device after a disconnect) before anything else is sent.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fixel/display/bus.hpp"
#include "common/clock.hpp"
#include "usb/usb_port.hpp"

namespace fixel::boards {

struct Ft232hConfig {
  UsbMatch usb{0x0403, 0x6014, "", 0};
  uint32_t hz = 30000000;
  int dc_pin = 4;        // ADBUS4 (GPIOL0)
  int reset_pin = 5;     // ADBUS5; -1 = none
  int backlight_pin = -1;
  size_t batch_bytes = 256 * 1024;  // bulk write size
  unsigned timeout_ms = 1000;
};

struct Ft232hCounts {
  uint64_t usb_bytes = 0;      // MPSSE stream bytes sent over USB
  uint64_t spi_bytes = 0;      // bytes shifted out on MOSI
  uint64_t bulk_writes = 0;
  uint64_t resyncs = 0;
  uint64_t reconnects = 0;
};

class Ft232hBus final : public display::Bus {
 public:
  // `opener` is used for the first open and for reconnects.
  Ft232hBus(UsbOpener& opener, Clock& clock, Ft232hConfig cfg);
  // Opens the device and brings up the MPSSE; the status says why not.
  display::BusStatus open();
  std::string last_error() const { return error_text_; }

  void write(display::Dc dc, display::Rate rate, const uint8_t* p, size_t n) override;
  void set_reset(bool asserted) override;
  void set_backlight(bool on) override;
  void delay_us(uint32_t us) override;
  void flush() override;
  display::BusStatus status() const override { return status_; }
  void clear_status() override;
  // True once after a reconnect: the panel behind the bridge lost power, init it again.
  bool take_reconnected() { bool r = reconnected_; reconnected_ = false; return r; }

  const Ft232hCounts& counts() const { return counts_; }
  uint32_t actual_hz() const;

 private:
  bool setup_mpsse();
  void set_pin(int pin, bool level);
  void emit_gpio(bool high_byte);
  void fail(display::BusStatus s, const std::string& why);
  bool send(const uint8_t* p, size_t n);

  UsbOpener& opener_;
  Clock& clock_;
  Ft232hConfig cfg_;
  std::unique_ptr<UsbPort> port_;
  std::vector<uint8_t> buf_;
  size_t open_cmd_ = SIZE_MAX;  // offset of the 0x11 command still being extended
  uint8_t ep_out_ = 0, ep_in_ = 0;  // the interface's bulk endpoints
  uint16_t value_ = 0, dir_ = 0;
  display::BusStatus status_ = display::BusStatus::absent;
  bool needs_resync_ = false, reconnected_ = false;
  std::string error_text_;
  Ft232hCounts counts_;
};

}  // namespace fixel::boards
