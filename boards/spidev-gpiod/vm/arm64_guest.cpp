#include "spidev-gpiod/vm/arm64_guest.hpp"

#include <algorithm>

#include "common/qemu_vm.hpp"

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

}  // namespace fixel::boards::arm64_guest
