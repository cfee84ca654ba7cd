// fixel-gpiod-vm-guest: gpiod_lines.cpp against a real kernel's GPIO
// character device (run inside the driver.gpiod_qemu VM: Debian's arm64
// kernel on qemu -M virt, whose PL061 is gpiochip0).
//
// Requests the D/C, reset and backlight lines with open_gpiod_lines(),
// drives them through SpidevBus as a panel init does (reset pulse, a command
// byte with D/C low, a parameter with D/C high, backlight off and on; the SPI
// side is a counting stub: this VM has no spidev) and reads every level back
// through the kernel: /sys/kernel/debug/gpio, where gpiolib asks the PL061
// driver for the line's value (the controller's data register). Then the
// refusals: the same line twice (busy), the power key's line (busy, held by
// gpio-keys), a chip that does not exist, an offset the chip does not have;
// each message must name the chip and the line. Lines are released on close.
// Prints "FIXEL-GPIO ok|WRONG <what>" lines and "FIXEL-GPIO-DONE <wrong>".
//   usage: fixel-gpiod-vm-guest <chip> <dc> <reset> <backlight> <busy-line>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "common/clock.hpp"
#include "spidev-gpiod/gpiod_lines.hpp"
#include "spidev-gpiod/spidev_bus.hpp"

using namespace fixel;
using namespace fixel::boards;

namespace {

int wrong = 0;
void expect(bool ok, const std::string& what) {
  std::printf("FIXEL-GPIO %s %s\n", ok ? "ok" : "WRONG", what.c_str());
  wrong += !ok;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The level debugfs shows for `offset` of `chip` ("gpiochip0"): 1 / 0, or -1
// when the line is not requested (gpiolib lists only requested lines). Format:
// "gpiochip0: GPIOs 512-519, parent: ..." then " gpio-516 (  |fixel  ) out hi".
int debugfs_level(const std::string& chip, int offset, std::string* line_out) {
  std::ifstream f("/sys/kernel/debug/gpio");
  int base = -1;
  for (std::string l; std::getline(f, l);) {
    if (l.rfind(chip + ":", 0) == 0) {
      const size_t at = l.find("GPIOs ");
      base = at == std::string::npos ? -1 : std::atoi(l.c_str() + at + 6);
      continue;
    }
    if (l.rfind("gpiochip", 0) == 0) base = -1;  // another chip
    if (base < 0) continue;
    if (l.find(" gpio-" + std::to_string(base + offset) + " ") == 0) {
      *line_out = l;
      if (has(l, " out hi")) return 1;
      if (has(l, " out lo")) return 0;
      return -2;  // requested, but not an output
    }
  }
  return -1;
}

struct CountingSpi final : SpiPort {
  int configure(uint8_t, uint32_t) override { return 0; }
  int transfer(const uint8_t*, size_t len, uint32_t) override {
    ++messages;
    return static_cast<int>(len);
  }
  int messages = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::printf("FIXEL-GPIO-DONE 1 usage: fixel-gpiod-vm-guest <chip> <dc> <reset> <backlight> <busy-line>\n");
    return 2;
  }
  const std::string chip = argv[1], dev = "/dev/" + chip;
  const int dc = std::atoi(argv[2]), rst = std::atoi(argv[3]), bl = std::atoi(argv[4]), key = std::atoi(argv[5]);
  const auto level_is = [&](int offset, int want, const std::string& step) {
    std::string l;
    const int got = debugfs_level(chip, offset, &l);
    expect(got == want && (want < 0 || has(l, "fixel")),
           step + ": line " + std::to_string(offset) + " reads back " + (want < 0 ? "released" : want ? "hi" : "lo") +
               " [" + l + "]");
  };

  std::ifstream dbg("/sys/kernel/debug/gpio");
  std::string header;
  std::getline(dbg, header);
  expect(header.rfind(chip + ":", 0) == 0 && has(header, "pl061"), chip + " is the PL061 [" + header + "]");

  std::string why;
  auto port = open_gpiod_lines(chip, {dc, rst, bl}, &why);
  expect(port != nullptr, "request D/C " + std::to_string(dc) + ", reset " + std::to_string(rst) + ", backlight " +
                              std::to_string(bl) + " on " + chip + (why.empty() ? "" : ": " + why));
  if (!port) {
    std::printf("FIXEL-GPIO-DONE %d\n", wrong);
    return 1;
  }
  for (int o : {dc, rst, bl}) level_is(o, 1, "requested as outputs, high");

  // A panel init's line traffic, through the transport.
  CountingSpi spi;
  SteadyClock clock;
  SpidevConfig cfg;
  cfg.dc_line = dc;
  cfg.reset_line = rst;
  cfg.backlight_line = bl;
  SpidevBus bus(spi, *port, clock, cfg);
  bus.set_reset(true);
  level_is(rst, 0, "reset asserted (RESX low)");
  bus.delay_us(10000);
  bus.set_reset(false);
  level_is(rst, 1, "reset released");
  const uint8_t slpout = 0x11, colmod = 0x55;
  bus.write(display::Dc::command, display::Rate::control, &slpout, 1);
  bus.flush();
  level_is(dc, 0, "command byte sent (D/C low)");
  bus.write(display::Dc::data, display::Rate::control, &colmod, 1);
  bus.flush();
  level_is(dc, 1, "parameter sent (D/C high)");
  bus.set_backlight(false);
  level_is(bl, 0, "backlight off");
  bus.set_backlight(true);
  level_is(bl, 1, "backlight on");
  expect(bus.status() == display::BusStatus::ok && spi.messages == 2,
         "bus ok after 2 transfers (" + std::to_string(spi.messages) + "), " + bus.last_error());

  // Refusals, each naming the chip and the line.
  why.clear();
  auto again = open_gpiod_lines(chip, {dc}, &why);
  expect(!again && has(why, dev + " line " + std::to_string(dc)) && has(why, "busy") && has(why, "fixel"),
         "the D/C line requested twice is refused: " + why);
  why.clear();
  again = open_gpiod_lines(chip, {key}, &why);
  expect(!again && has(why, dev + " line " + std::to_string(key)) && has(why, "busy") && has(why, "in use by"),
         "the power key's line is refused: " + why);
  why.clear();
  again = open_gpiod_lines("gpiochip7", {dc}, &why);
  expect(!again && has(why, "/dev/gpiochip7") && has(why, "No such file"), "an absent chip is refused: " + why);
  why.clear();
  again = open_gpiod_lines(chip, {dc, 8}, &why);
  expect(!again && has(why, dev) && has(why, "has 8 lines") && has(why, "no line 8"),
         "offset 8 on the 8-line PL061 is refused: " + why);
  level_is(dc, 1, "after the refusals the first request still holds D/C");

  // Closing releases the lines: they leave debugfs and can be requested again.
  port.reset();
  for (int o : {dc, rst, bl}) level_is(o, -1, "closed");
  why.clear();
  port = open_gpiod_lines(chip, {dc, rst, bl}, &why);
  expect(port != nullptr, "the released lines can be requested again" + (why.empty() ? "" : ": " + why));
  port.reset();
  std::printf("FIXEL-GPIO-DONE %d\n", wrong);
  return wrong == 0 ? 0 : 1;
}
