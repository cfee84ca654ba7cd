// fixel/display/mipi_dbi_file.hpp - the Linux panel-mipi-dbi init file format.
//
// Owns: parsing of the firmware files Linux's drivers/gpu/drm/tiny/panel-mipi-dbi
// loads (lib/firmware/<compatible>.bin), so users can reuse the files they
// already have for their panel:
//   bytes 0..14  magic "MIPI DBI" followed by seven zero bytes
//   byte  15     file format version, 1
//   bytes 16..   records: cmd, nparams, params...; cmd 0x00 with one
//                parameter = sleep that many milliseconds
// The parse does not copy: the result is a view into the caller's buffer.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/display/init_seq.hpp"

namespace fixel::display {

enum class MipiDbiError : uint8_t {
  none = 0,
  too_short,         // fewer than 16 bytes: no room for magic + version
  bad_magic,         // `at` = first byte that differs from the magic
  bad_version,       // `at` = 15, `value` = the version found
  no_commands,       // header only
  truncated_header,  // a record's cmd byte without its count byte
  truncated_params,  // a record declares more parameters than the file holds
};

struct MipiDbiFile {
  MipiDbiError error = MipiDbiError::none;
  size_t at = 0;        // byte offset in the file of the problem
  uint8_t value = 0;    // offending byte (version, or the record's command)
  uint8_t nparams = 0;  // for truncated_params: the declared count
  InitSeq commands;     // valid only when ok()
  size_t records = 0;
  bool ok() const { return error == MipiDbiError::none; }
};

constexpr size_t kMipiDbiHeaderSize = 16;
constexpr uint8_t kMipiDbiVersion = 1;

MipiDbiFile parse_mipi_dbi_file(const uint8_t* bytes, size_t size);

// A short English description of the error kind (no formatting: core has no
// stdio; host code adds the offset and values).
const char* mipi_dbi_error_text(MipiDbiError e);

}  // namespace fixel::display
