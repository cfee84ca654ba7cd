// boards/spidev-gpiod/vm/pl061_trace.hpp - the far end of the arm64 VM tests:
// what qemu's PL061 model drove on its pins, from its pl061_set_output trace
// events (-trace pl061_set_output -msg timestamp=on -D <file>), and the
// bit-banged SPI messages (mode 0, MSB first, active-low CS, no MISO) those
// pins carry, each with the D/C level it was sent under.
#pragma once
#include <stdint.h>

#include <string>
#include <vector>

namespace fixel::boards::pl061_trace {

struct PinChange {
  uint64_t t_us;  // host time of the event (0 when the trace has no timestamps)
  int line, level;
};
// Every "pl061_set_output ... setting output <line> to <level>" line, in order.
std::vector<PinChange> pin_changes(const std::string& trace);

struct WireEvent {
  uint64_t t_us;
  int reset = -1;              // a reset-line change: its new level; -1: an SPI message
  bool dc = false;             // the D/C level while the message was sent
  std::vector<uint8_t> bytes;  // the message
};
struct SpiPins {
  int sck, mosi, cs, dc, reset;
};
// The messages (one per CS-low period) and reset-line changes, in order.
// False with *why set when the pins break the protocol: a CS period that is
// not whole bytes, D/C changing while CS is low.
bool decode_spi(const std::vector<PinChange>& pins, const SpiPins& p, std::vector<WireEvent>* out, std::string* why);

}  // namespace fixel::boards::pl061_trace
