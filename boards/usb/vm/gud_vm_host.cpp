// fixel-gud-vm-host: the host side of driver.gud_dummy_hcd, inside the VM.
//
// fixel's real libusb transport (libusb_port.cpp) opens the FunctionFS GUD
// gadget (1d50:614d) through dummy_hcd and usbcore's usbfs, GudDisplay brings
// it up, and the demo scene (fb_scene: default.json at 800x600) is rendered
// by the fixed-point core straight into it. Then the frame the device
// assembled (<frame-file>, written by fixel-ffs-gud-device once it counts as
// many completed buffers as this side sent) is compared byte for byte with
// the same scene rendered into memory. Console lines (vm_host.hpp):
//   FIXEL-GUD-HOST <set_buffers> <bulk_bytes> <control_bytes> <status_polls> <covered> <drawn> <ms>
//   FIXEL-GUD-COMPARE <differing bytes> <first differing byte or -1> <fnv1a64 of the host render>
//   FIXEL-GUD-HOST-ERROR <why>
// With --then-unplugged it renders a second frame, during which the device
// unbinds from the UDC, and reports how that frame and a re-init ended:
//   FIXEL-GUD-FAULT ms=<ms>; frame=<status>; reinit=<status>; <error text>
// With --fault <case> (driver.usb_faults_dummy_hcd: the device makes a fault)
// it inits and renders one frame and reports where and how that failed:
//   FIXEL-USB-FAULT gud:<case> ms=<ms of the failing stage>; stage=...; status=...; <error text>
//   usage: fixel-gud-vm-host <frame-file> [--then-unplugged | --fault <case>]
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "fbdev/fb_scene.hpp"
#include "gud/gud_display.hpp"
#include "usb/usb_port.hpp"
#include "usb/vm/vm_host.hpp"

using namespace fixel;
using boards::vm::ms_since;
using display::BusStatus;

namespace {

constexpr const char* kTag = "FIXEL-GUD-HOST";

int fault_case(boards::GudDisplay& gud, const std::string& name) {
  auto t0 = std::chrono::steady_clock::now();
  const BusStatus st = boards::vm::when_enumerated([&] {
    t0 = std::chrono::steady_clock::now();
    return gud.init();
  });
  if (st != BusStatus::ok) {
    boards::vm::report_fault("gud:" + name, ms_since(t0), "init", st, gud.last_error());
    return 0;
  }
  t0 = std::chrono::steady_clock::now();
  const bool ok = boards::fbscene::render(gud, gud.format(), nullptr);
  const BusStatus fs = ok ? gud.last_status() : (gud.last_status() == BusStatus::ok ? BusStatus::protocol : gud.last_status());
  boards::vm::report_fault("gud:" + name, ms_since(t0), fs == BusStatus::ok ? "none" : "frame", fs, gud.last_error());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const boards::vm::HostMode mode = boards::vm::host_mode(argc, argv);
  if (mode == boards::vm::HostMode::bad)
    return boards::vm::host_error(kTag, "usage: fixel-gud-vm-host <frame-file> [--then-unplugged | --fault <case>]");
  const std::string frame_file = argv[1];
  auto opener = boards::make_libusb_opener();
  boards::GudDisplay gud(*opener, boards::GudConfig{});
  if (mode == boards::vm::HostMode::fault) return fault_case(gud, argv[3]);
  const BusStatus st = boards::vm::when_enumerated([&] { return gud.init(); });
  if (st != BusStatus::ok) return boards::vm::host_error(kTag, "init: " + gud.last_error());
  if (gud.width() != boards::fbscene::width() || gud.height() != boards::fbscene::height())
    return boards::vm::host_error(kTag, "device mode " + std::to_string(gud.width()) + "x" +
                                            std::to_string(gud.height()) + " is not the scene's size");
  const auto t0 = std::chrono::steady_clock::now();
  RenderStats rs{};
  const bool ok = boards::fbscene::render(gud, gud.format(), &rs);
  const long long ms = ms_since(t0);
  if (!ok || gud.last_status() != BusStatus::ok) return boards::vm::host_error(kTag, "render: " + gud.last_error());
  const auto& c = gud.counts();
  std::printf("FIXEL-GUD-HOST %llu %llu %llu %llu %u %u %lld\n", static_cast<unsigned long long>(c.set_buffers),
              static_cast<unsigned long long>(c.bulk_bytes), static_cast<unsigned long long>(c.control_bytes),
              static_cast<unsigned long long>(c.status_polls), unsigned{rs.pixels_covered},
              unsigned{rs.triangles_drawn}, ms);
  std::fflush(stdout);

  // The device's frame once it completed every buffer, against the memory render.
  std::vector<uint8_t> want;
  if (!boards::fbscene::render_to_memory(gud.format(), &want, nullptr))
    return boards::vm::host_error(kTag, "memory render failed");
  const int verdict = boards::vm::check_device_frame("FIXEL-GUD", frame_file, c.set_buffers, "buffers", want);
  if (verdict != 0 || mode != boards::vm::HostMode::then_unplugged) return verdict;

  // The fault: the device goes away in the middle of this frame's bulk data.
  const auto t1 = std::chrono::steady_clock::now();
  const bool second = boards::fbscene::render(gud, gud.format(), &rs);
  const long long fault_ms = ms_since(t1);
  const BusStatus frame_status = second ? BusStatus::ok : gud.last_status();
  const std::string why = gud.last_error();
  const BusStatus reinit = gud.init();
  std::printf("FIXEL-GUD-FAULT ms=%lld; frame=%s; reinit=%s; %s\n", fault_ms, display::bus_status_name(frame_status),
              display::bus_status_name(reinit), why.c_str());
  std::fflush(stdout);
  return 0;
}
