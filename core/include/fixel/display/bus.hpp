// fixel/display/bus.hpp - the seam between a panel driver and its transport.
//
// Owns: the Bus interface (bytes with a D/C level, reset and backlight lines,
// delays), the status codes a transport reports, and Rect (a dirty rectangle).
// A Bus is implemented by MCU glue (SPI peripheral + GPIO), by the Linux
// transports in boards/ (spidev+libgpiod, FT232H over libusb) and by the
// device simulators in host_sim/devsim/. Freestanding: no OS calls here.
#pragma once
#include <stddef.h>
#include <stdint.h>

namespace fixel::display {

// Level of the D/C (data/command) line for a write. MIPI DCS and SSD1351 send
// parameters with D/C high; SSD0323/SSD1306 send them with D/C low.
enum class Dc : uint8_t { command = 0, data = 1 };

// Speed class of a write. Linux sends command bytes and short parameter
// writes at <= 10 MHz and pixel data at the full link speed; a transport that
// cannot change speed ignores it.
enum class Rate : uint8_t { control = 0, pixel = 1 };

// What went wrong on the link. A driver checks status() at the end of a frame
// and returns it; the next frame starts from a fresh window, so a failed frame
// never corrupts the next one.
enum class BusStatus : uint8_t {
  ok = 0,
  absent,        // device not found
  permission,    // found but cannot be opened
  disconnected,  // vanished mid-transfer
  short_write,   // fewer bytes accepted than sent
  timeout,       // no progress within the transport's deadline
  protocol,      // device answered something the protocol does not allow
  io,            // any other OS / USB error
};

const char* bus_status_name(BusStatus s);

class Bus {
 public:
  // n bytes with D/C at `dc`. Consecutive writes with the same dc may be
  // merged by the transport; a change of dc is always honoured in order.
  virtual void write(Dc dc, Rate rate, const uint8_t* bytes, size_t n) = 0;
  // Drives the panel's reset line; asserted = held in reset (RESX low).
  virtual void set_reset(bool asserted) = 0;
  virtual void set_backlight(bool on) { (void)on; }
  // Busy-waits or sleeps; simulators advance their virtual clock.
  virtual void delay_us(uint32_t us) = 0;
  // Pushes out anything buffered (end of frame).
  virtual void flush() {}
  // First error since the last clear_status(); ok when none.
  virtual BusStatus status() const { return BusStatus::ok; }
  virtual void clear_status() {}

  void delay_ms(uint32_t ms) { delay_us(ms * 1000u); }

 protected:
  Bus() = default;
  ~Bus() = default;
  Bus(const Bus&) = default;
  Bus& operator=(const Bus&) = default;
};

// A rectangle in panel (rotated, visible) coordinates, pixels.
struct Rect {
  uint16_t x = 0, y = 0, w = 0, h = 0;
  bool empty() const { return w == 0 || h == 0; }
};

}  // namespace fixel::display
