// fixel-spidev-qemu-test: the spidev transport's real ioctl path against a
// real kernel, with the bytes checked at the far end (CTest
// driver.spidev_qemu, label driver).
//
// Boots Debian's linux-image-6.1.0-*-arm64 under qemu-system-aarch64 -M virt
// with qemu's own device tree plus an spi-gpio controller on the PL061
// (arm64_guest::spi_gpio_dtb; spi-gpio and spi-bitbang are modules of the
// kernel package, spidev is built in) and spidev.bufsiz=1024. The guest
// (boards/spidev-gpiod/vm/spidev_vm_guest.cpp, cross-built, static) runs
// linux_spidev + spidev_bus + gpiod_lines: ST7789 init and one partial frame
// through /dev/spidev0.0, then the real driver's refusals. qemu traces every
// PL061 pin change; this side decodes the bit-banged SPI from the trace
// (pl061_trace.hpp) and checks that
//   - the messages on the wire, with their D/C levels, are exactly those the
//     same panel code sends through a recording port on the host (same
//     SpidevConfig), followed by the guest's one extra bufsiz-long message;
//   - replayed into the DCS panel simulator (with the trace's timestamps for
//     the reset and sleep-out delays) they raise no protocol error, leave the
//     panel showing its RAM, and the dirty rectangle shows the frame's pixels.
// Exit 0 = as expected, 1 = not, 77 = not run (no qemu-system-aarch64, cross
// compiler, dtc, arm64 package or kernel).
//   usage: fixel-spidev-qemu-test <source-dir> <cache-dir> <work-dir> <guest-sources>
// <guest-sources>: what the build wrote (tests/driver/vm/CMakeLists.txt), one absolute path
// a line: the guest's sources (its main, the clock, fixel_board_spidev's sources), then the
// core's aarch64 archive (absent when the build found no aarch64-linux-gnu-g++).
// (the cache holds the kernel and packages both arm64 tests share, kernel_modules())
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/clock.hpp"
#include "common/qemu_vm.hpp"
#include "devsim/dcs_panel_sim.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "spidev-gpiod/spidev_bus.hpp"
#include "spidev-gpiod/vm/arm64_guest.hpp"
#include "spidev-gpiod/vm/pl061_trace.hpp"
#include "spidev-gpiod/vm/spidev_vm_frame.hpp"

namespace fs = std::filesystem;
using namespace fixel;
using namespace fixel::boards;
using namespace fixel::boards::qemu_vm;
namespace sv = fixel::boards::spidev_vm;
using pl061_trace::WireEvent;

namespace {

// The host's run of the guest's panel code: each transfer with its D/C level.
struct Recorder final : SpiPort, GpioPort {
  int configure(uint8_t, uint32_t) override { return 0; }
  int transfer(const uint8_t* tx, size_t len, uint32_t) override {
    sent.push_back(WireEvent{0, -1, dc, std::vector<uint8_t>(tx, tx + len)});
    return static_cast<int>(len);
  }
  int set(int line, bool v) override {
    if (line == sv::kDc) dc = v;
    return 0;
  }
  bool dc = false;
  std::vector<WireEvent> sent;
};

std::vector<WireEvent> host_messages(SpidevCounts* counts) {
  Recorder rec;
  VirtualClock clock;
  SpidevConfig cfg;
  cfg.bufsiz = sv::kBufsiz;
  cfg.dc_line = sv::kDc;
  cfg.reset_line = sv::kReset;
  cfg.backlight_line = sv::kBacklight;
  SpidevBus bus(rec, rec, clock, cfg);
  display::DcsPanel panel(bus, display::kSt7789_240x240, 0);
  panel.init();
  panel.set_dirty(sv::kDirty);
  sv::push(panel, sv::frame_bytes());
  *counts = bus.counts();
  return rec.sent;
}

std::string last_line(const std::string& log, const std::string& key) {
  const size_t at = log.rfind(key + " ");
  if (at == std::string::npos) return "";
  const size_t b = at + key.size() + 1;
  std::string s = log.substr(b, log.find('\n', b) - b);
  if (!s.empty() && s.back() == '\r') s.pop_back();
  return s;
}

// The guest's sources and the core archive, as the build listed them; empty when unreadable.
std::vector<std::string> guest_sources(const fs::path& list) {
  std::vector<std::string> v;
  std::ifstream in(list);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) v.push_back(line);
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5)
    return fail("usage: fixel-spidev-qemu-test <source-dir> <cache-dir> <work-dir> <guest-sources>");
  const fs::path src = argv[1], cache = fs::absolute(argv[2]), work = fs::absolute(argv[3]);
  fs::create_directories(work);
  const Arch& arch = arm64();
  Kernel k;
  arm64_guest::Packages pk;
  std::string why = arm64_guest::prepare(cache, true, &k, &pk);
  if (!why.empty()) return skip(why);

  const fs::path dtb = work / "virt-spi.dtb";
  if (!arm64_guest::spi_gpio_dtb(work, sv::kSck, sv::kMosi, sv::kCs, dtb, &why)) return fail(why);
  const fs::path guest = work / "fixel-spidev-vm-guest";
  const std::vector<std::string> sources = guest_sources(argv[4]);
  if (sources.empty()) return fail(std::string(argv[4]) + ": no guest sources listed");
  if (sources.back().size() < 2 || sources.back().compare(sources.back().size() - 2, 2, ".a") != 0)
    return skip("no aarch64 core archive: the build found no aarch64-linux-gnu-g++ (configure again)");
  for (const auto& s : sources)
    if (!fs::exists(s)) return fail(s + " (listed in " + argv[4] + ") does not exist: build the test's target");
  if (!arm64_guest::build(src, sources, pk.gpiod_v1, 1, guest, &why)) return fail(why);

  std::vector<std::pair<fs::path, std::string>> files = {{guest, "/fixel-spidev-vm-guest"}};
  std::string init = arm64_guest::init_head(k.modules, "FIXEL-SPI", &files);
  init += "for i in $(seq 50); do [ -e /dev/spidev0.0 ] && break; sleep 0.1; done\n"
          "/fixel-spidev-vm-guest /dev/spidev0.0 gpiochip0\necho FIXEL-INIT-END\nwhile true; do sleep 60; done\n";
  const fs::path initrd = work / "initrd.cpio";
  if (!initramfs(work / "initramfs", pk.busybox.string(), files, {"sh", "mount", "sleep", "echo", "insmod", "seq"},
                 init, initrd, &why))
    return fail(why);

  const fs::path trace = work / "qemu-trace.log";
  fs::remove(trace);
  std::vector<std::string> qemu_args = arm64_guest::trace_args(trace);
  qemu_args.insert(qemu_args.end(), {"-dtb", dtb.string()});
  Vm vm(work, k.vmlinuz, initrd,
        "console=" + arch.console + " panic=-1 quiet spidev.bufsiz=" + std::to_string(sv::kBufsiz),
        qemu_args, arch);
  const std::string seen = vm.wait_for({"FIXEL-INIT-END"}, 100);
  const double secs = vm.seconds();
  vm.stop();
  const std::string& log = vm.log();
  if (seen.empty()) return fail("guest did not finish in 100 s (or qemu exited); serial log:\n" + vm.log_tail());
  const auto v = arm64_guest::verdicts(log, "FIXEL-SPI");
  std::printf("guest: %d checks ok, %d wrong; done %.1f s after boot started\n", v.ok, v.wrong, secs);
  if (v.wrong != 0 || v.done != 1 || v.ok == 0) return fail("a guest check failed or the guest did not finish");

  // The wire against the host's run of the same code.
  SpidevCounts want_counts{};
  const std::vector<WireEvent> want = host_messages(&want_counts);
  unsigned long long messages = 0, bytes = 0, gpio_writes = 0, largest = 0, bufsiz = 0;
  if (std::sscanf(last_line(log, "FIXEL-SPI-COUNTS").c_str(), "%llu %llu %llu %llu %llu", &messages, &bytes,
                  &gpio_writes, &largest, &bufsiz) != 5)
    return fail("no FIXEL-SPI-COUNTS line");
  if (messages != want_counts.messages || bytes != want_counts.bytes || gpio_writes != want_counts.gpio_writes)
    return fail("the guest's counts differ from the host's run of the same code");
  const auto pins = pl061_trace::pin_changes(slurp(trace));
  std::vector<WireEvent> wire;
  if (!pl061_trace::decode_spi(pins, {sv::kSck, sv::kMosi, sv::kCs, sv::kDc, sv::kReset}, &wire, &why))
    return fail("the pins break SPI: " + why);
  std::vector<WireEvent> msgs;
  for (const auto& e : wire)
    if (e.reset < 0) msgs.push_back(e);
  unsigned long long wire_bytes = 0;
  for (const auto& m : msgs) wire_bytes += m.bytes.size();
  std::printf("wire: %zu pin changes, %zu SPI messages, %llu bytes (guest: %llu messages, %llu bytes, largest %llu, "
              "bufsiz %llu, %llu GPIO writes)\n",
              pins.size(), msgs.size(), wire_bytes, messages, bytes, largest, bufsiz, gpio_writes);
  if (msgs.size() != want.size() + 1) return fail("expected " + std::to_string(want.size() + 1) + " messages on the wire");
  for (size_t i = 0; i < want.size(); ++i)
    if (msgs[i].dc != want[i].dc || msgs[i].bytes != want[i].bytes)
      return fail("message " + std::to_string(i) + " on the wire differs from the host's (D/C " +
                  std::to_string(msgs[i].dc) + " vs " + std::to_string(want[i].dc) + ", " +
                  std::to_string(msgs[i].bytes.size()) + " vs " + std::to_string(want[i].bytes.size()) + " bytes)");
  if (msgs.back().bytes != std::vector<uint8_t>(sv::kBufsiz, 0) || !msgs.back().dc)
    return fail("the last message is not the guest's bufsiz-long data message");

  // The wire into the panel simulator, in time order.
  devsim::DcsPanelSim sim(devsim::glass_st7789_240x240());
  const uint64_t t0 = pins.empty() ? 0 : pins.front().t_us;
  for (size_t i = 0; i + 1 < wire.size(); ++i) {  // the extra message is not panel traffic
    const WireEvent& e = wire[i];
    if (e.reset >= 0) sim.reset_line(e.reset == 0, e.t_us - t0);
    else sim.spi_bytes(e.dc, e.bytes.data(), e.bytes.size(), e.t_us - t0);
  }
  for (const auto& e : sim.errors()) std::printf("panel simulator: %s\n", e.c_str());
  if (!sim.errors().empty()) return fail("the panel simulator flagged the wire");
  if (!sim.display_problem().empty()) return fail("the panel does not show its RAM: " + sim.display_problem());
  const std::vector<devsim::Rgb666> glass = sim.visible();
  size_t bad = 0;
  for (uint32_t y = sv::kDirty.y; y < uint32_t{sv::kDirty.y} + sv::kDirty.h; ++y)
    for (uint32_t x = sv::kDirty.x; x < uint32_t{sv::kDirty.x} + sv::kDirty.w; ++x)
      bad += glass[y * sv::kSize + x] != devsim::rgb565_to_666(sv::pixel565(x, y));
  std::printf("panel simulator: %llu pixels written, %llu RAMWRs; %zu of %u pixels of the dirty rectangle differ\n",
              static_cast<unsigned long long>(sim.pixels_written()), static_cast<unsigned long long>(sim.ramwr_count()),
              bad, unsigned{sv::kDirty.w} * sv::kDirty.h);
  if (sim.pixels_written() != uint64_t{sv::kDirty.w} * sv::kDirty.h) return fail("pixels written != the rectangle");
  return bad == 0 ? 0 : 1;
}
