#include "spidev-gpiod/vm/arm64_guest.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>


namespace fs = std::filesystem;

namespace fixel::boards::arm64_guest {

namespace {
// The newest modification time of `sources` and of the headers they may
// include (fixel's boards/common, boards/spidev-gpiod, core/include, gpiod.h).
fs::file_time_type newest(const fs::path& src, const std::vector<std::string>& sources, const fs::path& gpiod_root) {
  fs::file_time_type t = fs::file_time_type::min();  // (libstdc++ counts from 2174: past times are negative)
  const auto take = [&](const fs::path& p) { t = std::max(t, fs::last_write_time(p)); };
  for (const auto& s : sources) take(src / s);
  for (const auto& d : {src / "boards/common", src / "boards/spidev-gpiod"})
    for (const auto& e : fs::directory_iterator(d))
      if (e.path().extension() == ".hpp") take(e.path());
  for (const auto& e : fs::recursive_directory_iterator(src / "core/include"))
    if (e.is_regular_file()) take(e.path());
  take(gpiod_root / "usr/include/gpiod.h");
  return t;
}
}  // namespace

std::string fetch(const fs::path& cache, Packages* p) {
  std::string why;
  const auto& a = qemu_vm::arm64();
  p->gpiod_v1 = cache / "root-v1";
  p->gpiod_v2 = cache / "root-v2";
  p->busybox = p->gpiod_v1 / "bin/busybox";
  if (!qemu_vm::packages(cache, {"busybox-static", "libgpiod-dev"}, p->gpiod_v1, &why, a))
    return "arm64 packages: " + why;
  if (!qemu_vm::packages(cache, {"libgpiod-dev/bookworm-backports"}, p->gpiod_v2, &why, a))
    return "arm64 libgpiod 2.x: " + why;
  if (!qemu_vm::statically_linked(p->busybox)) return p->busybox.string() + " is not a static busybox";
  for (const auto& r : {p->gpiod_v1, p->gpiod_v2})
    if (!fs::exists(r / "usr/lib/aarch64-linux-gnu/libgpiod.a")) return "no libgpiod.a in " + r.string();
  return "";
}

std::string prepare(const fs::path& cache, bool need_dtc, qemu_vm::Kernel* k, Packages* p) {
  const qemu_vm::Arch& arch = qemu_vm::arm64();
  std::string why = qemu_vm::missing_tools(arch);
  if (!why.empty()) return why;
  if (!qemu_vm::have(kCross)) return std::string(kCross) + " not installed (apt-get install g++-aarch64-linux-gnu)";
  if (need_dtc && !qemu_vm::have("dtc")) return "dtc not installed (apt-get install device-tree-compiler)";
  if (!qemu_vm::kernel(cache, kernel_modules(), k, &why, arch)) return "no Debian arm64 kernel: " + why;
  return fetch(cache, p);
}

std::string init_head(const std::vector<fs::path>& modules, const std::string& tag,
                      std::vector<std::pair<fs::path, std::string>>* files) {
  std::string s = "#!/bin/sh\nmount -t devtmpfs dev /dev\nmount -t proc proc /proc\nmount -t sysfs sys /sys\n"
                  "mount -t debugfs none /sys/kernel/debug\nexec > /dev/" + qemu_vm::arm64().console + " 2>&1\n";
  for (const auto& m : modules) {
    const std::string name = m.filename().string();
    files->emplace_back(m, "/modules/" + name);
    s += "insmod /modules/" + name + " || echo " + tag + " WRONG insmod " + name + "\n";
  }
  return s;
}

std::vector<std::string> trace_args(const fs::path& file) {
  return {"-trace", "pl061_set_output", "-msg", "timestamp=on", "-D", file.string()};
}

Verdicts verdicts(const std::string& log, const std::string& tag) {
  Verdicts v;
  std::stringstream in(log);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();  // the serial console's line ends
    if (l.rfind(tag, 0) != 0) continue;
    std::printf("%s\n", l.c_str());
    v.ok += l.rfind(tag + " ok ", 0) == 0;
    v.wrong += l.rfind(tag + " WRONG ", 0) == 0;
    v.done += l == tag + "-DONE 0";
  }
  return v;
}

bool build(const fs::path& src, const std::vector<std::string>& sources, const fs::path& gpiod_root, int api,
           const fs::path& out, std::string* why) {
  if (fs::exists(out) && fs::last_write_time(out) > newest(src, sources, gpiod_root)) return true;
  std::string cmd = std::string(kCross) + " -std=c++17 -O2 -static -Wall -Wextra -Werror -DFIXEL_WITH_GPIOD=1" +
                    " -DFIXEL_GPIOD_API=" + std::to_string(api) + " -I'" + (src / "boards").string() + "' -I'" +
                    (src / "core/include").string() + "' -I'" + (gpiod_root / "usr/include").string() + "'";
  for (const auto& s : sources) cmd += " '" + (src / s).string() + "'";
  cmd += " '" + (gpiod_root / "usr/lib/aarch64-linux-gnu/libgpiod.a").string() + "' -o '" + out.string() + "'";
  int rc = 0;
  const std::string log = qemu_vm::run(cmd, &rc);
  if (rc != 0) {
    fs::remove(out);
    *why = "cross build of " + out.filename().string() + " failed:\n" + log.substr(0, 3000);
    return false;
  }
  return true;
}

bool spi_gpio_dtb(const fs::path& work, int sck, int mosi, int cs, const fs::path& out, std::string* why) {
  const auto& a = qemu_vm::arm64();
  std::string cmd = a.qemu;
  for (const auto& m : a.machine) cmd += " " + m;
  const fs::path base = work / "virt.dtb", src = work / "virt-spi.dts";
  int rc = 0;
  std::string log = qemu_vm::run(cmd + " -m 256 -display none -machine dumpdtb='" + base.string() + "'", &rc);
  if (rc != 0) { *why = "qemu -machine dumpdtb: " + log.substr(0, 300); return false; }
  std::string dts = qemu_vm::run("dtc -q -I dtb -O dts '" + base.string() + "'", &rc);
  if (rc != 0) { *why = "dtc -I dtb: " + dts.substr(0, 300); return false; }
  // A second root node block: dtc merges it into the first.
  const std::string pl061 = "&{/pl061@9030000} ";
  dts += "\n/ {\n\tfixel-spi {\n\t\tcompatible = \"spi-gpio\";\n\t\t#address-cells = <1>;\n\t\t#size-cells = <0>;\n"
         "\t\tsck-gpios = <" + pl061 + std::to_string(sck) + " 0>;\n"
         "\t\tmosi-gpios = <" + pl061 + std::to_string(mosi) + " 0>;\n"
         "\t\tcs-gpios = <" + pl061 + std::to_string(cs) + " 1>;\n"  // 1 = GPIO_ACTIVE_LOW
         "\t\tnum-chipselects = <1>;\n"
         "\t\tpanel@0 {\n\t\t\tcompatible = \"rohm,dh2228fv\";\n\t\t\treg = <0>;\n"
         "\t\t\tspi-max-frequency = <32000000>;\n\t\t};\n\t};\n};\n";
  std::ofstream(src) << dts;
  log = qemu_vm::run("dtc -q -I dts -O dtb -o '" + out.string() + "' '" + src.string() + "'", &rc);
  if (rc != 0) { *why = "dtc " + src.string() + ": " + log.substr(0, 300); return false; }
  return true;
}

}  // namespace fixel::boards::arm64_guest
