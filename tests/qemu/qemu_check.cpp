// fixel-qemu-check: boots one firmware ELF under qemu-system-arm (or
// qemu-system-riscv32) and checks what it shows or prints. One CTest test per
// case (tests/qemu/CMakeLists.txt):
//   qemu_check <case> --qemu <qemu-system-...> --elf <firmware.elf> [--require] [case options]
// Exit status: 0 pass, 1 fail, 77 skip (QEMU or the firmware is absent;
// CTest's SKIP_RETURN_CODE, never counted as passed). With --require (set
// when the build has the toolchain) a missing ELF is a failure. --qemu-name,
// --qemu-package and --toolchain only word the SKIP message.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cases.hpp"

namespace {
int usage() {
  std::fprintf(stderr, "usage: qemu_check <case> --qemu PATH --elf PATH [--require] [--opt VALUE...]\ncases:");
  for (const auto& c : fixel::qemu::cases()) std::fprintf(stderr, " %s", c.first.c_str());
  std::fprintf(stderr, "\n");
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace fixel::qemu;
  if (argc < 2) return usage();
  Args a;
  a.name = argv[1];
  for (int i = 2; i < argc; ++i) {
    std::string k = argv[i];
    if (k == "--require") {
      a.require = true;
    } else if (k.rfind("--", 0) == 0 && i + 1 < argc) {
      a.opt[k.substr(2)] = argv[++i];
    } else {
      return usage();
    }
  }
  const auto& all = cases();
  auto it = all.find(a.name);
  if (it == all.end()) return usage();
  a.qemu = a.get("qemu");
  a.elf = a.get("elf");
  const bool needs_qemu = a.name != "scenegen-matches-fixel-sim" && a.name != "decode-selftest" &&
                          a.name != "scene-blob-roundtrip";  // host-only cases
  if (!needs_qemu) {
  } else if (a.qemu.empty() || !std::filesystem::exists(a.qemu)) {
    const std::string q = a.get("qemu-name", "qemu-system-arm"), pkg = a.get("qemu-package", "qemu-system-arm");
    std::printf("SKIP %s: %s not found (apt-get install %s)\n", a.name.c_str(), q.c_str(), pkg.c_str());
    return kSkip;
  }
  if (needs_qemu && (a.elf.empty() || !std::filesystem::exists(a.elf))) {
    if (a.require) {
      std::printf("FAIL %s: firmware %s was not built\n", a.name.c_str(), a.elf.c_str());
      return 1;
    }
    std::printf("SKIP %s: firmware not built (FIXEL_FIRMWARE=OFF, or no toolchain: apt-get install %s)\n",
                a.name.c_str(), a.get("toolchain", "gcc-arm-none-eabi").c_str());
    return kSkip;
  }
  std::string why;
  int rc;
  try {
    rc = it->second(a, &why);
  } catch (const std::exception& e) {
    why = std::string("harness error: ") + e.what();
    rc = 1;
  }
  if (rc == 0) {
    std::printf("PASS %s%s%s\n", a.name.c_str(), why.empty() ? "" : ": ", why.c_str());
  } else if (rc == kSkip) {
    std::printf("SKIP %s: %s\n", a.name.c_str(), why.c_str());
  } else {
    std::printf("FAIL %s: %s\n", a.name.c_str(), why.c_str());
  }
  return rc;
}
