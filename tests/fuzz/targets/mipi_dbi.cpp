// Fuzz target mipi_dbi: the Linux panel-mipi-dbi init-file parser
// (fixel/display/mipi_dbi_file.hpp), then the accepted command stream run through the
// DCS controller simulator (devsim/dcs_panel_sim.hpp) as a panel would receive it.
// Oracles: the parser agrees with an independent walk of the record format (same verdict,
// same offset, same record count), and the bytes on the wire are exactly the file's
// non-sleep records.
#include "devsim/dcs_panel_sim.hpp"
#include "devsim/spi_device.hpp"
#include "fixel/display/init_seq.hpp"
#include "fixel/display/mipi_dbi_file.hpp"
#include "fuzz_target.hpp"

namespace {

using fixel::display::MipiDbiError;

struct Walk {
  MipiDbiError error = MipiDbiError::none;
  size_t at = 0, records = 0, commands = 0, param_bytes = 0;
};

// The format, restated from the Linux driver's documentation (independently of the parser).
Walk walk(const std::uint8_t* d, size_t n) {
  static const std::uint8_t magic[15] = {'M', 'I', 'P', 'I', ' ', 'D', 'B', 'I', 0, 0, 0, 0, 0, 0, 0};
  Walk w;
  for (size_t i = 0; i < 15 && i < n; ++i)
    if (d[i] != magic[i]) return {MipiDbiError::bad_magic, i, 0, 0, 0};
  if (n < 16) return {MipiDbiError::too_short, n, 0, 0, 0};
  if (d[15] != 1) return {MipiDbiError::bad_version, 15, 0, 0, 0};
  if (n == 16) return {MipiDbiError::no_commands, 16, 0, 0, 0};
  size_t i = 16;
  while (i < n) {
    if (n - i < 2) return {MipiDbiError::truncated_header, i, 0, 0, 0};
    const size_t count = d[i + 1];
    if (n - i - 2 < count) return {MipiDbiError::truncated_params, i, 0, 0, 0};
    const bool sleep = d[i] == 0x00 && count == 1;
    if (!sleep) {
      ++w.commands;
      w.param_bytes += count;
    }
    ++w.records;
    i += 2 + count;
  }
  return w;
}

}  // namespace

FIXEL_FUZZ_TARGET(mipi_dbi) {
  const auto f = fixel::display::parse_mipi_dbi_file(data, size);
  const Walk w = walk(data, size);
  FUZZ_CHECK(f.error == w.error, "parser verdict differs from the record walk");
  if (!f.ok()) {
    FUZZ_CHECK(f.at == w.at, "error offset differs from the record walk");
    FUZZ_CHECK(f.at <= size, "error offset beyond the file");
    FUZZ_CHECK(fixel::display::mipi_dbi_error_text(f.error) != nullptr, "no error text");
    return;
  }
  FUZZ_CHECK(f.records == w.records, "record count differs from the record walk");
  FUZZ_CHECK(f.commands.bytes == data + 16 && f.commands.size == size - 16, "commands view is not the file body");

  // The smallest glass (ST7735, 132 x 162 GRAM) keeps the simulator's per-input set-up cheap.
  const fixel::devsim::DcsGlass glass = fixel::devsim::glass_st7735_128x160();
  fixel::devsim::DcsPanelSim panel(glass);
  fixel::devsim::SimBus bus(panel);
  bus.set_reset(true);
  bus.delay_ms(1);
  bus.set_reset(false);
  bus.delay_ms(150);
  bus.reset_counts();
  FUZZ_CHECK(fixel::display::run_init_seq(bus, f.commands, fixel::display::Dc::data), "valid file not sent");
  FUZZ_CHECK(bus.counts().command_bytes == w.commands, "command bytes on the wire != non-sleep records");
  FUZZ_CHECK(bus.counts().data_bytes + bus.counts().pixel_bytes == w.param_bytes,
             "parameter bytes on the wire != the records' parameters");
  const auto shown = panel.visible();
  FUZZ_CHECK(shown.size() == size_t{glass.w} * glass.h, "visible area is not the glass size");
}
