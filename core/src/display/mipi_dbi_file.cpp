#include "fixel/display/mipi_dbi_file.hpp"

namespace fixel::display {

namespace {
constexpr uint8_t kMagic[15] = {'M', 'I', 'P', 'I', ' ', 'D', 'B', 'I', 0, 0, 0, 0, 0, 0, 0};
}

const char* mipi_dbi_error_text(MipiDbiError e) {
  switch (e) {
    case MipiDbiError::none: return "ok";
    case MipiDbiError::too_short: return "file too short for the 16-byte header";
    case MipiDbiError::bad_magic: return "bad magic (expected \"MIPI DBI\" and seven zero bytes)";
    case MipiDbiError::bad_version: return "unsupported file format version (expected 1)";
    case MipiDbiError::no_commands: return "no command records after the header";
    case MipiDbiError::truncated_header: return "record truncated: command byte without its parameter count";
    case MipiDbiError::truncated_params: return "record truncated: fewer parameter bytes than declared";
  }
  return "unknown error";
}

MipiDbiFile parse_mipi_dbi_file(const uint8_t* bytes, size_t size) {
  MipiDbiFile f;
  const size_t magic_len = sizeof(kMagic);
  for (size_t i = 0; i < magic_len && i < size; ++i) {
    if (bytes[i] != kMagic[i]) {
      f.error = MipiDbiError::bad_magic;
      f.at = i;
      f.value = bytes[i];
      return f;
    }
  }
  if (size < kMipiDbiHeaderSize) {
    f.error = MipiDbiError::too_short;
    f.at = size;
    return f;
  }
  if (bytes[15] != kMipiDbiVersion) {
    f.error = MipiDbiError::bad_version;
    f.at = 15;
    f.value = bytes[15];
    return f;
  }
  const InitSeq body{bytes + kMipiDbiHeaderSize, size - kMipiDbiHeaderSize};
  if (body.empty()) {
    f.error = MipiDbiError::no_commands;
    f.at = kMipiDbiHeaderSize;
    return f;
  }
  const InitSeqCheck c = check_init_seq(body);
  if (!c.ok()) {
    f.error = c.error == InitSeqError::truncated_header ? MipiDbiError::truncated_header
                                                        : MipiDbiError::truncated_params;
    f.at = kMipiDbiHeaderSize + c.at;
    f.value = c.cmd;
    f.nparams = c.nparams;
    return f;
  }
  f.commands = body;
  f.records = c.records;
  return f;
}

}  // namespace fixel::display
