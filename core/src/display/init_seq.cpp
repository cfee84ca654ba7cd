#include "fixel/display/init_seq.hpp"

namespace fixel::display {

const char* bus_status_name(BusStatus s) {
  switch (s) {
    case BusStatus::ok: return "ok";
    case BusStatus::absent: return "device absent";
    case BusStatus::permission: return "permission denied";
    case BusStatus::disconnected: return "device disconnected";
    case BusStatus::short_write: return "short write";
    case BusStatus::timeout: return "timeout";
    case BusStatus::protocol: return "protocol error";
    case BusStatus::io: return "I/O error";
  }
  return "unknown";
}

InitSeqCheck check_init_seq(InitSeq s) {
  InitSeqCheck r;
  size_t i = 0;
  while (i < s.size) {
    if (i + 2 > s.size) {
      r.error = InitSeqError::truncated_header;
      r.at = i;
      r.cmd = s.bytes[i];
      return r;
    }
    const uint8_t cmd = s.bytes[i];
    const uint8_t n = s.bytes[i + 1];
    if (i + 2 + n > s.size) {
      r.error = InitSeqError::truncated_params;
      r.at = i;
      r.cmd = cmd;
      r.nparams = n;
      return r;
    }
    i += 2u + n;
    ++r.records;
  }
  return r;
}

void send_command(Bus& bus, uint8_t cmd, const uint8_t* params, size_t n, Dc param_dc) {
  bus.write(Dc::command, Rate::control, &cmd, 1);
  if (n != 0) bus.write(param_dc, Rate::control, params, n);
}

bool run_init_seq(Bus& bus, InitSeq s, Dc param_dc) {
  if (!check_init_seq(s).ok()) return false;
  size_t i = 0;
  while (i < s.size) {
    const uint8_t cmd = s.bytes[i];
    const uint8_t n = s.bytes[i + 1];
    const uint8_t* p = s.bytes + i + 2;
    if (cmd == 0x00 && n == 1) {
      bus.delay_ms(p[0]);
    } else {
      send_command(bus, cmd, p, n, param_dc);
    }
    i += 2u + n;
  }
  return true;
}

}  // namespace fixel::display
