// fixel-gpiod-qemu-test: gpiod_lines.cpp (libgpiod v1 and v2) against a real
// kernel's GPIO character device (CTest driver.gpiod_qemu, label driver).
//
// Boots Debian's linux-image-6.1.0-*-arm64 (fetched and cached in the build
// tree) under qemu-system-aarch64 -M virt, whose PL061 GPIO controller the
// kernel drives (CONFIG_GPIO_PL061=y; its line 3 is the power key, held by
// gpio-keys). The initramfs holds Debian's arm64 busybox-static and
// fixel-gpiod-vm-guest cross-built twice (arm64_guest.hpp): against
// libgpiod 1.6 (v1 API, the kernel's v1 uAPI) and 2.x (v2 API and uAPI).
// Each guest drives D/C, reset and backlight as a panel init does, reads the
// levels back through the kernel, and checks the refusals (see the guest).
// This side checks both guests' verdicts and, at the far end, the pins
// themselves: qemu's pl061_set_output trace events must show exactly the
// expected level changes on the three lines, in order, once per guest.
// Exit 0 = as expected, 1 = not, 77 = not run (no qemu-system-aarch64,
// cross compiler, arm64 package or kernel).
//   usage: fixel-gpiod-qemu-test <source-dir> <cache-dir> <work-dir>
// (the cache holds the kernel and packages both arm64 tests share, kernel_modules())
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/qemu_vm.hpp"
#include "spidev-gpiod/vm/arm64_guest.hpp"
#include "spidev-gpiod/vm/pl061_trace.hpp"

namespace fs = std::filesystem;
using namespace fixel::boards;
using namespace fixel::boards::qemu_vm;

namespace {

constexpr int kDc = 4, kReset = 5, kBacklight = 6, kPowerKey = 3;

// The (line, level) changes qemu's PL061 drove on `lines`, in order.
std::vector<std::pair<int, int>> pin_changes(const std::string& trace, const std::vector<int>& lines) {
  std::vector<std::pair<int, int>> out;
  for (const auto& c : pl061_trace::pin_changes(trace))
    for (int w : lines)
      if (w == c.line) out.emplace_back(c.line, c.level);
  return out;
}

std::string show(const std::vector<std::pair<int, int>>& v) {
  std::string s;
  for (const auto& [line, level] : v) s += " " + std::to_string(line) + (level ? "^" : "v");
  return s.empty() ? " (none)" : s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) return fail("usage: fixel-gpiod-qemu-test <source-dir> <cache-dir> <work-dir>");
  const fs::path src = argv[1], cache = fs::absolute(argv[2]), work = fs::absolute(argv[3]);
  fs::create_directories(work);
  const Arch& arch = arm64();
  Kernel k;
  arm64_guest::Packages pk;
  std::string why = arm64_guest::prepare(cache, false, &k, &pk);
  if (!why.empty()) return skip(why);

  const std::vector<std::string> sources = {"boards/spidev-gpiod/vm/gpiod_vm_guest.cpp",
                                            "boards/spidev-gpiod/gpiod_lines.cpp", "boards/spidev-gpiod/spidev_bus.cpp",
                                            "boards/common/clock.cpp"};
  std::vector<std::pair<fs::path, std::string>> files;
  // gpio-keys takes the power key's line (3); spi-gpio finds no device here.
  std::string init = arm64_guest::init_head(k.modules, "FIXEL-GPIO", &files);
  for (int api : {1, 2}) {
    const fs::path guest = work / ("fixel-gpiod-vm-guest-v" + std::to_string(api));
    if (!arm64_guest::build(src, sources, api == 1 ? pk.gpiod_v1 : pk.gpiod_v2, api, guest, &why)) return fail(why);
    files.emplace_back(guest, "/" + guest.filename().string());
  }
  const std::string args = " gpiochip0 " + std::to_string(kDc) + " " + std::to_string(kReset) + " " +
                           std::to_string(kBacklight) + " " + std::to_string(kPowerKey) + "\n";
  init += "echo FIXEL-GPIO-API 1\n/fixel-gpiod-vm-guest-v1" + args + "echo FIXEL-GPIO-API 2\n/fixel-gpiod-vm-guest-v2" +
          args + "echo FIXEL-INIT-END\nwhile true; do sleep 60; done\n";
  const fs::path initrd = work / "initrd.cpio";
  if (!initramfs(work / "initramfs", pk.busybox.string(), files, {"sh", "mount", "sleep", "echo", "insmod"}, init,
                 initrd, &why))
    return fail(why);

  const fs::path trace = work / "qemu-trace.log";
  fs::remove(trace);
  Vm vm(work, k.vmlinuz, initrd, "console=" + arch.console + " panic=-1 quiet", arm64_guest::trace_args(trace), arch);
  const std::string seen = vm.wait_for({"FIXEL-INIT-END"}, 100);
  const double secs = vm.seconds();
  vm.stop();
  const std::string& log = vm.log();
  if (seen.empty()) return fail("guest did not finish in 100 s (or qemu exited); serial log:\n" + vm.log_tail());

  // The guests' own checks.
  const auto v = arm64_guest::verdicts(log, "FIXEL-GPIO");
  std::printf("guests: %d checks ok, %d wrong; both done %.1f s after boot started\n", v.ok, v.wrong, secs);
  if (v.wrong != 0 || v.done != 2 || v.ok == 0) return fail("a guest check failed or a guest did not finish");

  // The far end: what the emulated PL061 drove on the pins: low from qemu's
  // reset, high when the first guest requests them, then each guest's panel
  // init (the second finds them high: released lines keep their level).
  std::vector<std::pair<int, int>> want = {{kDc, 0}, {kReset, 0}, {kBacklight, 0}, {kDc, 1}, {kReset, 1}, {kBacklight, 1}};
  for (int api = 1; api <= 2; ++api)
    want.insert(want.end(), {{kReset, 0}, {kReset, 1}, {kDc, 0}, {kDc, 1}, {kBacklight, 0}, {kBacklight, 1}});
  const auto got = pin_changes(slurp(trace), {kDc, kReset, kBacklight});
  std::printf("PL061 pin changes (line + ^ high / v low):%s\n", show(got).c_str());
  if (got != want) return fail("the pins did not change as the two guests drove them; expected" + show(want));
  return 0;
}
