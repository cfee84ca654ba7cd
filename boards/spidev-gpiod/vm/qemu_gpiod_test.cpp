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
//   usage: fixel-gpiod-qemu-test <source-dir> <work-dir>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/qemu_vm.hpp"
#include "spidev-gpiod/vm/arm64_guest.hpp"

namespace fs = std::filesystem;
using namespace fixel::boards;
using namespace fixel::boards::qemu_vm;

namespace {

constexpr int kDc = 4, kReset = 5, kBacklight = 6, kPowerKey = 3;

// The (line, level) changes qemu's PL061 reports on `lines`, in order. Trace
// lines read "...pl061_set_output <device path> setting output <line> to <level>".
std::vector<std::pair<int, int>> pin_changes(const std::string& trace, const std::vector<int>& lines) {
  std::vector<std::pair<int, int>> out;
  std::stringstream in(trace);
  for (std::string l; std::getline(in, l);) {
    const size_t at = l.find("setting output ");
    if (l.find("pl061_set_output") == std::string::npos || at == std::string::npos) continue;
    int line = -1, level = -1;
    if (std::sscanf(l.c_str() + at, "setting output %d to %d", &line, &level) != 2) continue;
    for (int w : lines)
      if (w == line) out.emplace_back(line, level);
  }
  return out;
}

std::string show(const std::vector<std::pair<int, int>>& v) {
  std::string s;
  for (const auto& [line, level] : v) s += " " + std::to_string(line) + (level ? "^" : "v");
  return s.empty() ? " (none)" : s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return fail("usage: fixel-gpiod-qemu-test <source-dir> <work-dir>");
  const fs::path src = argv[1], work = fs::absolute(argv[2]);
  const Arch& arch = arm64();
  const std::string tools = missing_tools(arch);
  if (!tools.empty()) return skip(tools);
  if (!have(arm64_guest::kCross))
    return skip(std::string(arm64_guest::kCross) + " not installed (apt-get install g++-aarch64-linux-gnu)");
  std::string why;
  Kernel k;
  if (!kernel(work / "arm64", {"gpio_keys"}, &k, &why, arch)) return skip("no Debian arm64 kernel: " + why);
  arm64_guest::Packages pk;
  why = arm64_guest::fetch(work / "arm64", &pk);
  if (!why.empty()) return skip(why);

  const std::vector<std::string> sources = {"boards/spidev-gpiod/vm/gpiod_vm_guest.cpp",
                                            "boards/spidev-gpiod/gpiod_lines.cpp", "boards/spidev-gpiod/spidev_bus.cpp",
                                            "boards/common/clock.cpp"};
  std::vector<std::pair<fs::path, std::string>> files;
  std::string insmod;  // gpio-keys takes the power key's line (3) as the DT says
  for (const auto& m : k.modules) {
    files.emplace_back(m, "/modules/" + m.filename().string());
    insmod += "insmod /modules/" + m.filename().string() + " || echo FIXEL-GPIO WRONG insmod " + m.filename().string() + "\n";
  }
  for (int api : {1, 2}) {
    const fs::path guest = work / ("fixel-gpiod-vm-guest-v" + std::to_string(api));
    if (!arm64_guest::build(src, sources, api == 1 ? pk.gpiod_v1 : pk.gpiod_v2, api, guest, &why)) return fail(why);
    files.emplace_back(guest, "/" + guest.filename().string());
  }
  const std::string args = " gpiochip0 " + std::to_string(kDc) + " " + std::to_string(kReset) + " " +
                           std::to_string(kBacklight) + " " + std::to_string(kPowerKey) + "\n";
  const std::string init = "#!/bin/sh\nmount -t devtmpfs dev /dev\nmount -t proc proc /proc\nmount -t sysfs sys /sys\n"
                           "mount -t debugfs none /sys/kernel/debug\nexec > /dev/" + arch.console + " 2>&1\n" + insmod +
                           "echo FIXEL-GPIO-API 1\n/fixel-gpiod-vm-guest-v1" + args +
                           "echo FIXEL-GPIO-API 2\n/fixel-gpiod-vm-guest-v2" + args +
                           "echo FIXEL-INIT-END\nwhile true; do sleep 60; done\n";
  const fs::path initrd = work / "initrd.cpio";
  if (!initramfs(work / "initramfs", pk.busybox.string(), files, {"sh", "mount", "sleep", "echo", "insmod"}, init, initrd, &why))
    return fail(why);

  const fs::path trace = work / "qemu-trace.log";
  fs::remove(trace);
  Vm vm(work, k.vmlinuz, initrd, "console=" + arch.console + " panic=-1 quiet",
        {"-trace", "pl061_set_output", "-D", trace.string()}, arch);
  const std::string seen = vm.wait_for({"FIXEL-INIT-END"}, 100);
  const double secs = vm.seconds();
  vm.stop();
  const std::string& log = vm.log();
  if (seen.empty()) return fail("guest did not finish in 100 s (or qemu exited); serial log:\n" + vm.log_tail());

  // The guests' own checks.
  int ok = 0, wrong = 0, done = 0;
  std::stringstream in(log);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();  // the serial console's line ends
    if (l.rfind("FIXEL-GPIO", 0) != 0) continue;
    std::printf("%s\n", l.c_str());
    ok += l.rfind("FIXEL-GPIO ok ", 0) == 0;
    wrong += l.rfind("FIXEL-GPIO WRONG ", 0) == 0;
    done += l == "FIXEL-GPIO-DONE 0";
  }
  std::printf("guests: %d checks ok, %d wrong; both done %.1f s after boot started\n", ok, wrong, secs);
  if (wrong != 0 || done != 2 || ok == 0) return fail("a guest check failed or a guest did not finish");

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
