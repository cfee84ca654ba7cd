// fixel/display/bus.hpp - the seam between a panel driver and its transport.
//
// Owns: the Bus interface (bytes with a D/C level, reset and backlight lines,
// delays), the status codes a transport reports, and Rect (a dirty rectangle).
// A Bus is implemented by MCU glue (SPI peripheral + GPIO), by the Linux
// transports in boards/ (spidev+libgpiod, FT232H over libusb) and by the
// device simulators in host_sim/devsim/. Freestanding: no OS calls here.
//
// Asynchronous writes (DMA): start_write(dc, rate, bytes, n) begins a write and returns its
// ticket at once; the bytes must stay unchanged until that write has completed. The
// transport reports each completion, in start order, by calling write_done() (from its DMA
// interrupt, or from poll()); a write that fails still completes, with the error in
// status(). done(ticket) / busy() ask, wait(ticket) / wait_all() block (calling poll()
// meanwhile). A plain write() is sent after every write started before it. A transport
// without DMA implements write() only: the default begin_write() sends through write() and
// completes at once, so every bus takes both forms.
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

  // Starts n bytes with D/C at `dc`; returns the write's ticket (see the top of this file).
  uint32_t start_write(Dc dc, Rate rate, const uint8_t* bytes, size_t n) {
    const uint32_t ticket = started_ + 1u;
    started_ = ticket;  // before begin_write: a write may complete inside it
    begin_write(dc, rate, bytes, n);
    return ticket;
  }
  // Has the write with this ticket completed? (Ticket 0, or any older one: yes.)
  bool done(uint32_t ticket) const { return static_cast<int32_t>(completed_ - ticket) >= 0; }
  bool busy() const { return !done(started_); }
  uint32_t writes_started() const { return started_; }
  // Blocks until the write with this ticket has completed. The default calls poll() in a
  // loop; a transport may override it (to sleep, or to measure the wait).
  virtual void wait(uint32_t ticket) {
    while (!done(ticket)) poll();
  }
  void wait_all() { wait(started_); }

 protected:
  // The transport's half of start_write. Default: write() now, then completed.
  virtual void begin_write(Dc dc, Rate rate, const uint8_t* bytes, size_t n) {
    write(dc, rate, bytes, n);
    write_done();
  }
  // Called while waiting: a transport that has no completion interrupt checks its hardware
  // here and calls write_done() for each finished write.
  virtual void poll() {}
  // The oldest started write has completed (safe from an interrupt handler: the only writer).
  void write_done() { completed_ = completed_ + 1u; }

  Bus() = default;
  ~Bus() = default;
  Bus(const Bus&) = default;
  Bus& operator=(const Bus&) = default;

 private:
  volatile uint32_t started_ = 0;    // tickets handed out (only start_write writes it)
  volatile uint32_t completed_ = 0;  // writes completed (only write_done writes it)
};

// A rectangle in panel (rotated, visible) coordinates, pixels.
struct Rect {
  uint16_t x = 0, y = 0, w = 0, h = 0;
  bool empty() const { return w == 0 || h == 0; }
};

}  // namespace fixel::display
