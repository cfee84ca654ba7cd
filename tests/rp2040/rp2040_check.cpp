// rp2040_check: the host side of the rp2040 test. Replays the SPI log that run.mjs wrote
// (every byte the emulated Pico shifted out on SPI0, with its D/C level and time, the reset
// pin's edges, the frame ends) into fixel's ST7789 simulator (host_sim/devsim), and
// requires, for every frame, the glass to equal the host's own render of the same baked
// scene and model matrix (examples/pico/src/spin.hpp), bit for bit; the firmware's stats
// (UART lines) to equal the host's; no protocol error; the spin's rotations to be within
// the core's bound of double.
//
//   rp2040_check --log spi.log --uart uart.txt --frames 3
// Exit: 0 all equal, 1 a mismatch, 2 unreadable or incomplete input (named on stderr).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "devsim/dcs_panel_sim.hpp"
#include "fixel/renderer.hpp"
#include "spin.hpp"

namespace {

using fixel::devsim::DcsPanelSim;
using fixel::devsim::Rgb666;

struct Args {
  std::string log, uart;
  int frames = 0;
};

bool parse_args(int argc, char** argv, Args& a) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--log") a.log = v;
    else if (k == "--uart") a.uart = v;
    else if (k == "--frames") a.frames = std::atoi(v.c_str());
    else return false;
  }
  return !a.log.empty() && !a.uart.empty() && a.frames > 0 && argc % 2 == 1;
}

uint32_t le32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

// Replays the log (format in run.mjs); the glass is kept at every frame end.
bool replay(const std::string& path, DcsPanelSim& sim, std::vector<std::vector<Rgb666>>& frames) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    std::fprintf(stderr, "rp2040_check: %s: cannot read\n", path.c_str());
    return false;
  }
  size_t at = 0;
  while (at < log.size()) {
    if (log.size() - at < 9) {
      std::fprintf(stderr, "rp2040_check: %s: offset %zu: truncated record header\n", path.c_str(), at);
      return false;
    }
    const uint8_t kind = log[at];
    const uint32_t t_us = le32(&log[at + 1]), n = le32(&log[at + 5]);
    at += 9;
    if (n > log.size() - at || (kind > 1 && n != 0) || kind > 4) {
      std::fprintf(stderr, "rp2040_check: %s: offset %zu: bad record (kind %u, %u bytes)\n", path.c_str(), at - 9,
                   kind, n);
      return false;
    }
    if (kind <= 1) sim.spi_bytes(kind == 1, &log[at], n, t_us);
    else if (kind == 2) sim.reset_line(true, t_us);
    else if (kind == 3) sim.reset_line(false, t_us);
    else frames.push_back(sim.visible());
    at += n;
  }
  return true;
}

// The firmware's "FIXEL PICO frame=k ok=.. covered=.. shaded=.. drawn=.. dropped=.." lines.
struct DeviceStats {
  unsigned long frame = 0, ok = 0, covered = 0, shaded = 0, drawn = 0, dropped = 0;
};
std::vector<DeviceStats> read_stats(const std::string& path) {
  std::vector<DeviceStats> v;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    DeviceStats s;
    if (std::sscanf(line.c_str(), "FIXEL PICO frame=%lu ok=%lu covered=%lu shaded=%lu drawn=%lu dropped=%lu",
                    &s.frame, &s.ok, &s.covered, &s.shaded, &s.drawn, &s.dropped) == 6)
      v.push_back(s);
  }
  return v;
}

// The spin's rotations (the core's table sine, spin.hpp) against double: every entry of
// rotation_x / rotation_y at each of the 12 steps within transform.hpp's 2^-16.
int check_rotations() {
  int bad = 0;
  for (uint32_t k = 0; k < spin::kSteps; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / spin::kSteps, c = std::cos(a), s = std::sin(a);
    const auto rx = fixel::rotation_x(spin::angle(k)), ry = fixel::rotation_y(spin::angle(k));
    const double want_x[3][3] = {{1, 0, 0}, {0, c, -s}, {0, s, c}}, want_y[3][3] = {{c, 0, s}, {0, 1, 0}, {-s, 0, c}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double ex = std::fabs(rx.m[i][j].raw / 65536.0 - want_x[i][j]);
        const double ey = std::fabs(ry.m[i][j].raw / 65536.0 - want_y[i][j]);
        if (ex > 1.0 / 65536 || ey > 1.0 / 65536) {
          std::printf("FAIL rotation step %u entry (%d, %d): errors %.3g, %.3g, bound 2^-16\n", k, i, j, ex, ey);
          ++bad;
        }
      }
  }
  return bad;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse_args(argc, argv, a)) {
    std::fprintf(stderr, "usage: rp2040_check --log SPI_LOG --uart UART_TEXT --frames N\n");
    return 2;
  }
  DcsPanelSim sim(fixel::devsim::glass_st7789_240x240());
  std::vector<std::vector<Rgb666>> glass;
  if (!replay(a.log, sim, glass)) return 2;
  const auto dev = read_stats(a.uart);
  if (glass.size() < static_cast<size_t>(a.frames) || dev.size() < static_cast<size_t>(a.frames)) {
    std::fprintf(stderr, "rp2040_check: %zu frame ends in %s, %zu frame reports in %s, expected %d\n", glass.size(),
                 a.log.c_str(), dev.size(), a.uart.c_str(), a.frames);
    return 2;
  }

  int failures = check_rotations();
  for (const auto& e : sim.errors()) {
    std::printf("FAIL ST7789 protocol: %s\n", e.c_str());
    ++failures;
  }
  if (!sim.display_problem().empty()) {
    std::printf("FAIL ST7789 shows nothing: %s\n", sim.display_problem().c_str());
    ++failures;
  }

  const auto limits = spin::limits();
  std::vector<uint8_t> arena(fixel::Renderer::arena_bytes(limits));
  fixel::Renderer renderer(limits, arena.data(), arena.size());
  const auto target = spin::target();
  std::vector<uint8_t> pixels(size_t{target.width} * target.height * 2);
  fixel::FramebufferSink fb(pixels.data(), target.width, target.height, target.format, size_t{target.width} * 2);
  spin::Frame frame;
  for (int k = 0; k < a.frames; ++k) {
    const fixel::Scene& scene = frame.turn(spin::S::kScene, spin::turn(static_cast<uint32_t>(k)));
    fixel::RenderStats st;
    if (!renderer.render(scene, target, fb, &st)) {
      std::printf("FAIL frame %d: the host render failed\n", k);
      return 1;
    }
    size_t bad = 0, first = 0;
    for (size_t i = 0; i < size_t{target.width} * target.height; ++i) {
      const Rgb666 want = fixel::devsim::rgb565_to_666(static_cast<uint16_t>(pixels[2 * i] << 8 | pixels[2 * i + 1]));
      if (glass[static_cast<size_t>(k)][i] != want && bad++ == 0) first = i;
    }
    const DeviceStats& d = dev[static_cast<size_t>(k)];
    const bool stats_ok = d.frame == static_cast<unsigned long>(k) && d.ok == 1 && d.dropped == 0 &&
                          d.covered == st.pixels_covered && d.shaded == st.pixels_shaded &&
                          d.drawn == st.triangles_drawn && st.capacity_dropped == 0 && st.pixels_covered > 0;
    std::printf("%s frame %d: glass %s (%zu of %u pixels differ%s), covered %lu / host %u, drawn %lu / host %u\n",
                bad == 0 && stats_ok ? "PASS" : "FAIL", k, bad == 0 ? "== host render" : "!= host render", bad,
                target.width * target.height,
                bad ? (", first at (" + std::to_string(first % target.width) + "," +
                       std::to_string(first / target.width) + ")").c_str()
                    : "",
                d.covered, st.pixels_covered, d.drawn, st.triangles_drawn);
    if (bad != 0 || !stats_ok) ++failures;
  }
  std::printf("%s: %d frames, %llu RAMWR, %d failures\n", failures ? "FAIL" : "PASS", a.frames,
              static_cast<unsigned long long>(sim.ramwr_count()), failures);
  return failures ? 1 : 0;
}
