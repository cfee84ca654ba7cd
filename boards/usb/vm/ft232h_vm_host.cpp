// fixel-ft232h-vm-host: the host side of driver.ft232h_dummy_hcd, inside the VM.
//
// fixel's real FT232H transport (Ft232hBus over libusb_port.cpp) opens the
// FunctionFS FT232H gadget (0403:6014) through dummy_hcd and usbcore's usbfs,
// brings up the MPSSE (reset, latency, bitmode, purge, the bad-command sync
// read on bulk IN, divisor, pins), DcsPanel initialises the ST7789 240x240
// behind it with the board's pins (boards.json ft232h-st7789-240x240), and the
// demo scene (default.json converted at 240x240, see boards/usb/CMakeLists.txt)
// is rendered by the fixed-point core into the panel. Then the glass the
// device's panel simulator shows (<glass-file>, once its count equals the SPI
// bytes sent) is compared byte for byte with the same scene rendered into
// memory. Console lines (vm_host.hpp):
//   FIXEL-FT232H-HOST <spi bytes> <usb bytes> <bulk writes> <sck hz> <covered> <drawn> <ms>
//   FIXEL-FT232H-COMPARE <differing bytes> <first differing byte or -1> <fnv1a64 of the host render>
//   FIXEL-FT232H-HOST-ERROR <why>
// With --then-unplugged it renders a second frame, during which the device
// unbinds from the UDC, and reports how that frame and the reconnect ended:
//   FIXEL-FT232H-FAULT ms=<ms>; frame=<status>; reopen=<status>; <error text>
// With --fault <case> (driver.usb_faults_dummy_hcd) it opens, inits the panel
// and renders one frame and reports where and how that failed:
//   FIXEL-USB-FAULT ft232h:<case> ms=<ms of the failing stage>; stage=...; status=...; next=<status>; <error text>
// where next is how a second frame after clear_status() ended.
//   usage: fixel-ft232h-vm-host <glass-file> [--then-unplugged | --fault <case>]
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "common/clock.hpp"
#include "fbdev/fb_scene.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "ft232h/ft232h_bus.hpp"
#include "usb/usb_port.hpp"
#include "usb/vm/vm_host.hpp"

using namespace fixel;
using boards::vm::ms_since;
using display::BusStatus;

namespace {

constexpr const char* kTag = "FIXEL-FT232H-HOST";

boards::Ft232hConfig board_config() {
  boards::Ft232hConfig c;  // 0403:6014, 30 MHz, D/C ADBUS4, reset ADBUS5
  c.backlight_pin = 6;     // ADBUS6
  return c;
}

BusStatus frame_status(bool ok, const display::Panel& p) {
  if (!ok && p.last_status() == BusStatus::ok) return BusStatus::protocol;
  return p.last_status();
}

int fault_case(boards::Ft232hBus& bus, display::DcsPanel& panel, const std::string& name) {
  const std::string id = "ft232h:" + name;
  auto t0 = std::chrono::steady_clock::now();
  BusStatus st = boards::vm::when_enumerated([&] {
    t0 = std::chrono::steady_clock::now();
    return bus.open();
  });
  if (st != BusStatus::ok) return boards::vm::report_fault(id, ms_since(t0), "open", st, bus.last_error()), 0;
  t0 = std::chrono::steady_clock::now();
  st = panel.init();
  if (st != BusStatus::ok) return boards::vm::report_fault(id, ms_since(t0), "init", st, bus.last_error()), 0;
  t0 = std::chrono::steady_clock::now();
  st = frame_status(boards::fbscene::render(panel, panel.format(), nullptr), panel);
  const long long ms = ms_since(t0);
  const std::string why = bus.last_error();
  // The transport's recovery: the next frame after clear_status() (a resync) must be whole,
  // unless the device keeps the fault up.
  bus.clear_status();
  const BusStatus next = frame_status(boards::fbscene::render(panel, panel.format(), nullptr), panel);
  boards::vm::report_fault(id, ms, st == BusStatus::ok ? "none" : "frame", st,
                           std::string("next=") + display::bus_status_name(next) + "; " + why);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const boards::vm::HostMode mode = boards::vm::host_mode(argc, argv);
  if (mode == boards::vm::HostMode::bad)
    return boards::vm::host_error(kTag, "usage: fixel-ft232h-vm-host <glass-file> [--then-unplugged | --fault <case>]");
  const std::string glass_file = argv[1];
  auto opener = boards::make_libusb_opener();
  boards::SteadyClock clock;
  boards::Ft232hBus bus(*opener, clock, board_config());
  display::DcsPanel panel(bus, display::kSt7789_240x240, 0, PixelFormat::rgb565_be);
  if (mode == boards::vm::HostMode::fault) return fault_case(bus, panel, argv[3]);
  if (boards::vm::when_enumerated([&] { return bus.open(); }) != BusStatus::ok)
    return boards::vm::host_error(kTag, "open: " + bus.last_error());
  if (panel.init() != BusStatus::ok) return boards::vm::host_error(kTag, "panel init: " + bus.last_error());
  if (panel.width() != boards::fbscene::width() || panel.height() != boards::fbscene::height())
    return boards::vm::host_error(kTag, "the panel is not the scene's size");
  const auto t0 = std::chrono::steady_clock::now();
  RenderStats rs{};
  const bool ok = boards::fbscene::render(panel, panel.format(), &rs);
  const long long ms = ms_since(t0);
  if (!ok || panel.last_status() != BusStatus::ok) return boards::vm::host_error(kTag, "render: " + bus.last_error());
  const auto& c = bus.counts();
  std::printf("FIXEL-FT232H-HOST %llu %llu %llu %u %u %u %lld\n", static_cast<unsigned long long>(c.spi_bytes),
              static_cast<unsigned long long>(c.usb_bytes), static_cast<unsigned long long>(c.bulk_writes),
              bus.actual_hz(), unsigned{rs.pixels_covered}, unsigned{rs.triangles_drawn}, ms);
  std::fflush(stdout);

  // The panel's glass once the device decoded every SPI byte, against the memory render.
  std::vector<uint8_t> want;
  if (!boards::fbscene::render_to_memory(panel.format(), &want, nullptr))
    return boards::vm::host_error(kTag, "memory render failed");
  const int verdict = boards::vm::check_device_frame("FIXEL-FT232H", glass_file, c.spi_bytes, "SPI bytes", want);
  if (verdict != 0 || mode != boards::vm::HostMode::then_unplugged) return verdict;

  // The fault: the device goes away in the middle of this frame's bulk data.
  const auto t1 = std::chrono::steady_clock::now();
  const BusStatus second = frame_status(boards::fbscene::render(panel, panel.format(), &rs), panel);
  const long long fault_ms = ms_since(t1);
  const std::string why = bus.last_error();
  bus.clear_status();  // reconnects: there is nothing to reconnect to
  std::printf("FIXEL-FT232H-FAULT ms=%lld; frame=%s; reopen=%s; %s\n", fault_ms, display::bus_status_name(second),
              display::bus_status_name(bus.status()), why.c_str());
  std::fflush(stdout);
  return 0;
}
