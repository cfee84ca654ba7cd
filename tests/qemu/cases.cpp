// The case table, and the cases that need no renderer: display test patterns
// (pixel-exact against firmware/common/test_pattern.hpp), the HardFault path,
// and the SysTick instruction-count validation.
#include "cases.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "blob_cases.hpp"
#include "case_util.hpp"
#include "decode.hpp"
#include "dual_cases.hpp"
#include "src/qemu_process.hpp"
#include "scene_cases.hpp"
#include "selftest_cases.hpp"
#include "test_pattern.hpp"

namespace fixel::qemu {
namespace {

int oled_pattern(const Args& a, std::string* why) {
  std::vector<uint8_t> grey;
  if (!oled_screen(a, &grey, why)) return 1;
  std::vector<uint8_t> want(grey.size());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 128; ++x) want[static_cast<size_t>(y * 128 + x)] = fw::pattern::grey4(x, y);
  return compare_exact(grey, want, 128, why) ? 0 : 1;
}

int lcd_pattern(const Args& a, std::string* why) {
  std::vector<uint16_t> px;
  if (!lcd_screen(a, 320, 240, &px, why)) return 1;
  std::vector<uint16_t> want(px.size());
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) want[static_cast<size_t>(y * 320 + x)] = fw::pattern::rgb565(x, y, 320, 240);
  return compare_exact(px, want, 320, why) ? 0 : 1;
}

int lines_pattern(const Args& a, std::string* why) {
  std::string out;
  if (!run_to_exit(a, a.get("machine", "microbit"), {}, 0, &out, why)) return 1;
  std::vector<uint8_t> bytes;
  if (!frame_from_lines(out, "pattern", 240, 240, 2, &bytes, why)) return 1;
  std::vector<uint16_t> got(240 * 240), want(240 * 240);
  for (size_t i = 0; i < got.size(); ++i) got[i] = static_cast<uint16_t>((bytes[2 * i] << 8) | bytes[2 * i + 1]);
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 240; ++x) want[static_cast<size_t>(y * 240 + x)] = fw::pattern::rgb565(x, y, 240, 240);
  if (!compare_exact(got, want, 240, why)) return 1;
  return check_memory(out, why) ? 0 : 1;
}

int fault(const Args& a, std::string* why) {
  std::string out;
  const std::string machine = a.get("machine", "microbit");
  std::vector<std::string> extra;
  if (machine == "versatilepb") extra = {"-m", "64"};
  if (!run_to_exit(a, machine, extra, 3, &out, why)) return 1;
  if (out.find("FIXEL HARDFAULT ") == std::string::npos) {
    *why = "exit status 3 but no HardFault report: " + tail(out);
    return 1;
  }
  const size_t p = out.find("FIXEL HARDFAULT ");
  *why = "exit status 3 after: " + out.substr(p, out.find('\n', p) - p);
  return 0;
}

// Each "FIXEL ICOUNT n=.. expected=.. ticks=.. wrapped=.." must satisfy
// expected <= ticks*K + K (truncation of the last tick) and
// ticks*K <= expected + 200 (the call, the counter read: a few dozen
// instructions), for loops from 2,000 to 8,000,000 instructions. K, the
// instructions per tick, is --per-tick: 40 for SysTick on mps2 (default), 1
// for RISC-V's instret.
int icount(const Args& a, std::string* why) {
  std::string out;
  const long per_tick = std::stol(a.get("per-tick", "40"));
  if (!run_to_exit(a, a.get("machine", "mps2-an385"), {"-icount", "shift=0"}, 0, &out, why)) return 1;
  std::istringstream in(out);
  std::string l;
  int n_lines = 0;
  std::ostringstream summary;
  while (std::getline(in, l)) {
    if (l.rfind("FIXEL ICOUNT ", 0) != 0) continue;
    long n, expected, ticks, wrapped;
    if (!line_value(l, "n", &n) || !line_value(l, "expected", &expected) || !line_value(l, "ticks", &ticks) ||
        !line_value(l, "wrapped", &wrapped)) {
      *why = "bad line: " + l;
      return 1;
    }
    const long measured = ticks * per_tick;
    if (wrapped || expected > measured + per_tick || measured > expected + 200) {
      *why = "n=" + std::to_string(n) + ": " + std::to_string(expected) + " instructions expected, the counter says " +
             std::to_string(measured) + (wrapped ? " (wrapped)" : "");
      return 1;
    }
    summary << " " << expected << "->" << measured;
    ++n_lines;
  }
  if (n_lines < 5) {
    *why = "expected 5 ICOUNT lines, got " + std::to_string(n_lines);
    return 1;
  }
  *why = "instructions expected->measured (" + std::to_string(per_tick) + " per counter tick):" + summary.str();
  return 0;
}

// Harness self-test: a guest that never exits must be stopped at the deadline
// (1.5 s here), and its QEMU process must not exist afterwards.
int timeout_kills(const Args& a, std::string* why) {
  Options o;
  o.qemu = a.qemu;
  o.machine = "microbit";
  o.kernel = a.elf;
  o.timeout_s = 1.5;
  pid_t pid;
  int st;
  {
    Process p(o);
    pid = p.pid();
    if (!p.wait_for_line("FIXEL hanging", nullptr)) {
      *why = "guest did not start: " + tail(p.output());
      return 1;
    }
    st = p.wait_exit();
  }
  if (st != -1) {
    *why = "wait_exit returned " + std::to_string(st) + " for a hung guest, want -1 (timeout)";
    return 1;
  }
  if (::kill(pid, 0) == 0 || errno != ESRCH) {
    *why = "QEMU process " + std::to_string(pid) + " still exists after the timeout";
    return 1;
  }
  *why = "hung guest stopped at its deadline, QEMU process gone";
  return 0;
}

}  // namespace

const std::map<std::string, Case>& cases() {
  static const std::map<std::string, Case> all = [] {
    std::map<std::string, Case> m = {
      {"oled-pattern", oled_pattern}, {"lcd-pattern", lcd_pattern}, {"lines-pattern", lines_pattern},
      {"fault", fault},               {"icount", icount},               {"timeout-kills", timeout_kills},
    };
    add_scene_cases(&m);
    add_selftest_cases(&m);
    add_blob_cases(&m);
    add_dual_cases(&m);
    return m;
  }();
  return all;
}

}  // namespace fixel::qemu
