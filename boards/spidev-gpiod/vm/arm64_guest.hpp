// boards/spidev-gpiod/vm/arm64_guest.hpp - what the arm64 real-kernel tests
// (driver.gpiod_qemu, driver.spidev_qemu) need besides qemu_vm: Debian's
// arm64 busybox-static and libgpiod-dev (1.6, v1 API; 2.x from
// bookworm-backports, v2 API), fetched into the build tree, and a guest
// program cross-built from fixel's sources with aarch64-linux-gnu-g++,
// statically linked against that libgpiod.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace fixel::boards::arm64_guest {

constexpr const char* kCross = "aarch64-linux-gnu-g++";

struct Packages {
  std::filesystem::path busybox;                 // static arm64 busybox
  std::filesystem::path gpiod_v1, gpiod_v2;       // roots holding usr/include/gpiod.h, usr/lib/aarch64-linux-gnu/libgpiod.a
};
// Empty when fetched (or cached) under `cache`, else why not (a skip).
std::string fetch(const std::filesystem::path& cache, Packages* p);

// Cross-builds `sources` (relative to `src`, the source tree) into `out` with
// libgpiod from `gpiod_root`, FIXEL_GPIOD_API = `api`. Rebuilt only when a
// source or header under `src`/boards or `src`/core is newer. False with
// *why = the compiler's output.
bool build(const std::filesystem::path& src, const std::vector<std::string>& sources,
           const std::filesystem::path& gpiod_root, int api, const std::filesystem::path& out, std::string* why);

}  // namespace fixel::boards::arm64_guest
