// fixel/display/init_seq.hpp - panel init sequences as data.
//
// Owns: the record format every built-in sequence and every Linux
// panel-mipi-dbi file uses (cmd, nparams, params...; cmd 0x00 with one
// parameter = sleep that many ms), its validation and its execution on a Bus.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/display/bus.hpp"

namespace fixel::display {

// A view of a record stream; does not own the bytes (flash or a loaded file).
struct InitSeq {
  const uint8_t* bytes = nullptr;
  size_t size = 0;
  bool empty() const { return size == 0; }
};

template <size_t N>
constexpr InitSeq init_seq(const uint8_t (&a)[N]) { return InitSeq{a, N}; }

// Why a record stream is malformed; `at` is the byte offset of the record.
enum class InitSeqError : uint8_t { none = 0, truncated_header, truncated_params };
struct InitSeqCheck {
  InitSeqError error = InitSeqError::none;
  size_t at = 0;          // offset of the offending record
  uint8_t cmd = 0;        // its command byte
  uint8_t nparams = 0;    // its declared parameter count
  size_t records = 0;     // records seen before the error (or in total)
  bool ok() const { return error == InitSeqError::none; }
};
InitSeqCheck check_init_seq(InitSeq s);

// Sends every record: the command byte with D/C low, its parameters with D/C
// at `param_dc` (data for MIPI DCS / SSD1351, command for SSD0323 / SSD1306),
// and performs the delays. A malformed stream is not sent at all.
bool run_init_seq(Bus& bus, InitSeq s, Dc param_dc);

// One command with its parameters, as run_init_seq sends it.
void send_command(Bus& bus, uint8_t cmd, const uint8_t* params, size_t n, Dc param_dc);

}  // namespace fixel::display
