// The Linux panel-mipi-dbi init file loader: a valid file drives a panel to
// the same image as the built-in sequence; every malformed file is rejected
// with the kind of error and the byte offset where it is.
#include <cstring>
#include <fstream>
#include <vector>

#include "devsim/dcs_panel_sim.hpp"
#include "devsim/spi_device.hpp"
#include "driver_support.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel/display/mipi_dbi_file.hpp"
#include "fixel_catch.hpp"

using namespace fixel;
using namespace fixel::display;
using namespace fixel::devsim;

namespace {
std::vector<uint8_t> header(uint8_t version = 1) {
  std::vector<uint8_t> f = {'M', 'I', 'P', 'I', ' ', 'D', 'B', 'I', 0, 0, 0, 0, 0, 0, 0, version};
  return f;
}
std::vector<uint8_t> st7789_file() {
  std::vector<uint8_t> f = header();
  const uint8_t recs[] = {0x01, 0, 0x00, 1, 150, 0x11, 0, 0x00, 1, 120, 0x3A, 1, 0x55, 0x36, 1, 0x00,
                          0x21, 0, 0x13, 0, 0x29, 0, 0x00, 1, 10};
  f.insert(f.end(), recs, recs + sizeof recs);
  return f;
}
}  // namespace

TEST_CASE("a panel-mipi-dbi file parses and drives the panel", "[mipi-dbi]") {
  const auto f = st7789_file();
  const MipiDbiFile m = parse_mipi_dbi_file(f.data(), f.size());
  REQUIRE(m.ok());
  CHECK(m.records == 10);
  CHECK(m.commands.size == f.size() - 16);
  for (uint8_t rot = 0; rot < 4; ++rot) {
    DcsPanelSim sim(glass_st7789_240x240());
    SimBus bus(sim);
    DcsPanel panel(bus, kSt7789_240x240, rot, PixelFormat::rgb565_be, m.commands);
    REQUIRE(panel.init() == BusStatus::ok);
    const auto t = fixel::testing::gradient_frame(240, 240, PixelFormat::rgb565_be, 4);
    REQUIRE(fixel::testing::push_frame(panel, t, 16));
    CHECK(sim.errors().empty());
    CHECK(sim.display_problem() == "");
    const auto vis = sim.visible();
    size_t bad = 0;
    for (uint32_t y = 0; y < 240; ++y)
      for (uint32_t x = 0; x < 240; ++x) {
        const auto p = fixel::testing::rotate_to_glass(x, y, rot, 240, 240);
        bad += vis[p.v * 240 + p.u] != rgb565_to_666(static_cast<uint16_t>((t.line(y)[2 * x] << 8) | t.line(y)[2 * x + 1]));
      }
    CHECK(bad == 0);
  }
}

TEST_CASE("malformed panel-mipi-dbi files are rejected with what and where", "[mipi-dbi]") {
  SECTION("too short") {
    auto f = header();
    f.resize(12);
    const auto m = parse_mipi_dbi_file(f.data(), f.size());
    CHECK(m.error == MipiDbiError::too_short);
    CHECK(m.at == 12);
  }
  SECTION("bad magic names the first wrong byte") {
    auto f = st7789_file();
    f[5] = 'd';
    const auto m = parse_mipi_dbi_file(f.data(), f.size());
    CHECK(m.error == MipiDbiError::bad_magic);
    CHECK(m.at == 5);
    CHECK(m.value == 'd');
    auto g = st7789_file();
    g[11] = 1;  // padding must be zero
    CHECK(parse_mipi_dbi_file(g.data(), g.size()).at == 11);
  }
  SECTION("unsupported version") {
    auto f = st7789_file();
    f[15] = 2;
    const auto m = parse_mipi_dbi_file(f.data(), f.size());
    CHECK(m.error == MipiDbiError::bad_version);
    CHECK(m.at == 15);
    CHECK(m.value == 2);
  }
  SECTION("header only") {
    auto f = header();
    CHECK(parse_mipi_dbi_file(f.data(), f.size()).error == MipiDbiError::no_commands);
  }
  SECTION("record cut after its command byte") {
    auto f = st7789_file();
    f.push_back(0x2A);
    const auto m = parse_mipi_dbi_file(f.data(), f.size());
    CHECK(m.error == MipiDbiError::truncated_header);
    CHECK(m.at == f.size() - 1);
    CHECK(m.value == 0x2A);
  }
  SECTION("record declares more parameters than the file holds") {
    auto f = st7789_file();
    const size_t at = f.size();
    const uint8_t rec[] = {0x2A, 4, 0, 0};
    f.insert(f.end(), rec, rec + 4);
    const auto m = parse_mipi_dbi_file(f.data(), f.size());
    CHECK(m.error == MipiDbiError::truncated_params);
    CHECK(m.at == at);
    CHECK(m.value == 0x2A);
    CHECK(m.nparams == 4);
    CHECK(std::strlen(mipi_dbi_error_text(m.error)) > 10);
  }
  SECTION("every prefix of a valid file is either valid or rejected, never read past its end") {
    const auto f = st7789_file();
    for (size_t n = 0; n < f.size(); ++n) {
      std::vector<uint8_t> p(f.begin(), f.begin() + static_cast<long>(n));  // exact-size heap copy: ASan sees overreads
      const auto m = parse_mipi_dbi_file(p.data(), p.size());
      if (m.ok()) CHECK(m.commands.size == n - 16);
    }
  }
}
