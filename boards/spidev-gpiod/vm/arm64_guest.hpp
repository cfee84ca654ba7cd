// boards/spidev-gpiod/vm/arm64_guest.hpp - what the arm64 real-kernel tests
// (driver.gpiod_qemu, driver.spidev_qemu) need besides qemu_vm: Debian's
// arm64 busybox-static and libgpiod-dev (1.6, v1 API; 2.x from
// bookworm-backports, v2 API), fetched into the build tree, and a guest
// program cross-built from fixel's sources with aarch64-linux-gnu-g++,
// statically linked against that libgpiod.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/qemu_vm.hpp"

namespace fixel::boards::arm64_guest {

constexpr const char* kCross = "aarch64-linux-gnu-g++";

// The kernel modules both tests load (one kernel cache): gpio-keys (it holds
// the power key's PL061 line), spi-gpio (with spi-bitbang).
inline std::vector<std::string> kernel_modules() { return {"gpio_keys", "spi_gpio"}; }

struct Packages {
  std::filesystem::path busybox;                 // static arm64 busybox
  std::filesystem::path gpiod_v1, gpiod_v2;       // roots holding usr/include/gpiod.h, usr/lib/aarch64-linux-gnu/libgpiod.a
};
// Empty when fetched (or cached) under `cache`, else why not (a skip).
std::string fetch(const std::filesystem::path& cache, Packages* p);

// What both tests need before they build a guest: the tools (qemu, cpio,
// the cross compiler, dtc when `need_dtc`), the kernel with kernel_modules()
// and the packages, all cached in `cache`. Empty, or why not (a skip).
std::string prepare(const std::filesystem::path& cache, bool need_dtc, qemu_vm::Kernel* k, Packages* p);

// The init script's start: mounts (debugfs too), output to the console and an
// insmod of each module (added to `files`); a failed insmod prints
// "<tag> WRONG insmod <file>".
std::string init_head(const std::vector<std::filesystem::path>& modules, const std::string& tag,
                      std::vector<std::pair<std::filesystem::path, std::string>>* files);

// qemu's arguments for the PL061 pin trace into `file` (pl061_trace.hpp reads it).
std::vector<std::string> trace_args(const std::filesystem::path& file);

// Prints the serial log's lines that start with `tag` and counts the guests'
// "<tag> ok ..." / "<tag> WRONG ..." verdicts and "<tag>-DONE 0" ends among them.
struct Verdicts {
  int ok = 0, wrong = 0, done = 0;
};
Verdicts verdicts(const std::string& log, const std::string& tag);

// Cross-builds `sources` (relative to `src`, the source tree) into `out` with
// libgpiod from `gpiod_root`, FIXEL_GPIOD_API = `api`. Rebuilt only when a
// source or header under `src`/boards or `src`/core is newer. False with
// *why = the compiler's output.
bool build(const std::filesystem::path& src, const std::vector<std::string>& sources,
           const std::filesystem::path& gpiod_root, int api, const std::filesystem::path& out, std::string* why);

// The device tree of qemu -M virt (as qemu_vm::Vm boots it, dumped with
// -machine dumpdtb) plus an spi-gpio controller on the PL061 (SCK, MOSI and an
// active-low CS on lines `sck`, `mosi`, `cs`; no MISO) with one spidev child
// (compatible "rohm,dh2228fv", one of spidev's own), compiled with dtc to `out`.
bool spi_gpio_dtb(const std::filesystem::path& work, int sck, int mosi, int cs, const std::filesystem::path& out,
                  std::string* why);

}  // namespace fixel::boards::arm64_guest
