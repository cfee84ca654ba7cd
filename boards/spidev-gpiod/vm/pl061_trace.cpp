#include "spidev-gpiod/vm/pl061_trace.hpp"

#include <cstdio>
#include <sstream>

namespace fixel::boards::pl061_trace {

std::vector<PinChange> pin_changes(const std::string& trace) {
  std::vector<PinChange> out;
  std::stringstream in(trace);
  for (std::string l; std::getline(in, l);) {
    const size_t ev = l.find("pl061_set_output"), at = l.find("setting output ");
    if (ev == std::string::npos || at == std::string::npos) continue;
    PinChange c{0, -1, -1};
    if (std::sscanf(l.c_str() + at, "setting output %d to %d", &c.line, &c.level) != 2) continue;
    // "<pid>@<seconds>.<microseconds>:pl061_set_output ..." with -msg timestamp=on.
    unsigned long long s = 0, us = 0;
    const size_t amp = l.find('@');
    if (amp != std::string::npos && amp < ev && std::sscanf(l.c_str() + amp, "@%llu.%llu:", &s, &us) == 2)
      c.t_us = s * 1000000ull + us;
    out.push_back(c);
  }
  return out;
}

bool decode_spi(const std::vector<PinChange>& pins, const SpiPins& p, std::vector<WireEvent>* out, std::string* why) {
  int level[32] = {};  // qemu's reset drives every output low
  bool selected = false;
  unsigned bits = 0, byte = 0;
  WireEvent msg{};
  for (const PinChange& c : pins) {
    if (c.line < 0 || c.line >= 32) continue;
    if (c.line == p.cs && c.level == 0 && level[p.cs] == 1) {  // a falling edge (qemu's reset is not one)
      selected = true;
      bits = byte = 0;
      msg = WireEvent{c.t_us, -1, level[p.dc] != 0, {}};
    } else if (c.line == p.cs && c.level == 1 && selected) {
      selected = false;
      if (bits % 8 != 0) {
        *why = "a CS period of " + std::to_string(bits) + " clocks (not whole bytes) at message " +
               std::to_string(out->size());
        return false;
      }
      out->push_back(msg);
    } else if (c.line == p.sck && c.level == 1 && selected) {
      byte = (byte << 1) | (level[p.mosi] ? 1u : 0u);  // mode 0: MOSI sampled on the rising edge
      if (++bits % 8 == 0) msg.bytes.push_back(static_cast<uint8_t>(byte & 0xFF));
    } else if (c.line == p.dc && selected && c.level != level[p.dc]) {
      *why = "D/C changed while CS was low, " + std::to_string(msg.bytes.size()) + " bytes into message " +
             std::to_string(out->size());
      return false;
    } else if (c.line == p.reset && c.level != level[p.reset]) {
      out->push_back(WireEvent{c.t_us, c.level, false, {}});
    }
    level[c.line] = c.level;
  }
  if (selected) {
    *why = "CS still low at the end of the trace";
    return false;
  }
  return true;
}

}  // namespace fixel::boards::pl061_trace
