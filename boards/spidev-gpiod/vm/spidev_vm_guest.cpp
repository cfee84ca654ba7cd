// fixel-spidev-vm-guest: linux_spidev.cpp + spidev_bus.cpp + gpiod_lines.cpp
// against a real kernel's spidev (run inside the driver.spidev_qemu VM:
// Debian's arm64 kernel on qemu -M virt, with a device tree that adds an
// spi-gpio controller on the PL061 and a spidev child, /dev/spidev0.0).
//
// Opens /dev/spidev0.0 and the D/C, reset and backlight lines, reads the
// spidev buffer size from sysfs, initialises the ST7789 240x240 through
// DcsPanel and sends one partial frame (spidev_vm_frame.hpp): every
// SPI_IOC_MESSAGE goes through the real spidev and spi-gpio drivers, which
// bit-bang it on the PL061 (the host side decodes the pins). Then the real
// driver's refusals: a transfer longer than bufsiz (EMSGSIZE, status
// protocol, the frame after clear_status() whole again) and an absent spidev.
// Prints "FIXEL-SPI ok|WRONG <what>", "FIXEL-SPI-COUNTS <messages> <bytes>
// <gpio writes> <largest message> <bufsiz>" and "FIXEL-SPI-DONE <wrong>".
//   usage: fixel-spidev-vm-guest <spidev> <gpiochip>
#include <cerrno>
#include <cstdio>
#include <string>
#include <vector>

#include "common/clock.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "spidev-gpiod/gpiod_lines.hpp"
#include "spidev-gpiod/linux_spidev.hpp"
#include "spidev-gpiod/spidev_bus.hpp"
#include "spidev-gpiod/vm/spidev_vm_frame.hpp"

using namespace fixel;
using namespace fixel::boards;
namespace sv = fixel::boards::spidev_vm;

namespace {
int wrong = 0;
void expect(bool ok, const std::string& what) {
  std::printf("FIXEL-SPI %s %s\n", ok ? "ok" : "WRONG", what.c_str());
  std::fflush(stdout);
  wrong += !ok;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
int done() {
  std::printf("FIXEL-SPI-DONE %d\n", wrong);
  return wrong == 0 ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::printf("FIXEL-SPI-DONE 1 usage: fixel-spidev-vm-guest <spidev> <gpiochip>\n");
    return 2;
  }
  const std::string dev = argv[1], chip = argv[2];
  int err = 0;
  std::string why;
  auto spi = open_linux_spidev(dev, &err, &why);
  expect(spi != nullptr, "open " + dev + (why.empty() ? "" : ": " + why));
  auto gpio = open_gpiod_lines(chip, {sv::kDc, sv::kReset, sv::kBacklight}, &why);
  expect(gpio != nullptr, "request D/C, reset, backlight on " + chip + (why.empty() ? "" : ": " + why));
  if (!spi || !gpio) return done();

  SpidevConfig cfg;
  cfg.device = dev;
  cfg.bufsiz = read_spidev_bufsiz();
  cfg.dc_line = sv::kDc;
  cfg.reset_line = sv::kReset;
  cfg.backlight_line = sv::kBacklight;
  expect(cfg.bufsiz == sv::kBufsiz, "bufsiz from /sys/module/spidev/parameters/bufsiz: " + std::to_string(cfg.bufsiz));
  SteadyClock clock;
  SpidevBus bus(*spi, *gpio, clock, cfg);
  expect(bus.configure() == display::BusStatus::ok, "SPI_IOC_WR_MODE / BITS_PER_WORD / MAX_SPEED_HZ " + bus.last_error());

  display::DcsPanel panel(bus, display::kSt7789_240x240, 0);
  expect(panel.init() == display::BusStatus::ok, "ST7789 init " + bus.last_error());
  const std::vector<uint8_t> frame = sv::frame_bytes();
  panel.set_dirty(sv::kDirty);
  expect(sv::push(panel, frame) && panel.last_status() == display::BusStatus::ok,
         "partial frame sent " + bus.last_error());
  const SpidevCounts c = bus.counts();
  std::printf("FIXEL-SPI-COUNTS %llu %llu %llu %llu %zu\n", static_cast<unsigned long long>(c.messages),
              static_cast<unsigned long long>(c.bytes), static_cast<unsigned long long>(c.gpio_writes),
              static_cast<unsigned long long>(c.max_message), cfg.bufsiz);
  std::fflush(stdout);

  // The real driver's refusals. A message longer than spidev's buffer: EMSGSIZE.
  std::vector<uint8_t> big(cfg.bufsiz + 1, 0);
  const int rc = spi->transfer(big.data(), big.size(), cfg.hz);
  expect(rc == -EMSGSIZE, "a " + std::to_string(big.size()) + "-byte SPI_IOC_MESSAGE is refused with EMSGSIZE (" +
                              std::to_string(rc) + ")");
  SpidevConfig over = cfg;
  over.bufsiz = cfg.bufsiz * 2;  // a transport that believes in a larger buffer
  SpidevBus bad(*spi, *gpio, clock, over);
  const std::vector<uint8_t> pixels(over.bufsiz, 0);
  bad.write(display::Dc::data, display::Rate::pixel, pixels.data(), pixels.size());
  expect(bad.status() == display::BusStatus::protocol && has(bad.last_error(), "SPI_IOC_MESSAGE") &&
             has(bad.last_error(), "Message too long"),
         "the bus reports it: " + bad.last_error());
  bad.clear_status();
  bad.write(display::Dc::data, display::Rate::pixel, pixels.data(), cfg.bufsiz);
  bad.flush();
  expect(bad.status() == display::BusStatus::ok, "after clear_status() a message that fits goes through");

  auto absent = open_linux_spidev("/dev/spidev1.0", &err, &why);
  expect(!absent && err == ENOENT && has(why, "/dev/spidev1.0") && has(why, "No such file"),
         "an absent spidev is refused: " + why);
  return done();
}
