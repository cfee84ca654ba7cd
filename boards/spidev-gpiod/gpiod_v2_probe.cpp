// gpiod-v2-probe: gpiod_lines.cpp's libgpiod v2 path, linked against a real
// libgpiod 2.x (Debian's libgpiod-dev from bookworm-backports, fetched by
// gpiod-v2-check.cmake into the build tree) and run. This machine has no GPIO
// chip (and the kernel no gpio-sim), so it checks what can be checked without
// one: a missing chip and a character device that is not a GPIO chip are
// refused with the reason, and the v2 library really is the one linked.
// Built and run only by the driver.gpiod_v2 test; exit 0 = as expected.
#include <gpiod.h>

#include <cstdio>
#include <string>

#include "spidev-gpiod/gpiod_lines.hpp"

#if FIXEL_GPIOD_API != 2
#error "the probe is for the v2 path (FIXEL_GPIOD_API=2)"
#endif

int main() {
  int bad = 0;
  auto expect = [&](bool ok, const std::string& what) {
    std::printf("%s: %s\n", ok ? "ok" : "WRONG", what.c_str());
    bad += !ok;
  };
  const std::string version = gpiod_api_version();  // v2-only symbol
  expect(!version.empty() && version[0] == '2', "libgpiod version " + version);

  std::string why;
  auto p = fixel::boards::open_gpiod_lines("gpiochip-fixel-absent", {25, 27, 24}, &why);
  expect(!p && why.find("/dev/gpiochip-fixel-absent") != std::string::npos &&
             why.find("No such file") != std::string::npos,
         "absent chip refused: " + why);

  why.clear();
  p = fixel::boards::open_gpiod_lines("/dev/null", {25}, &why);
  expect(!p && !why.empty(), "/dev/null (not a GPIO chip) refused: " + why);
  return bad == 0 ? 0 : 1;
}
