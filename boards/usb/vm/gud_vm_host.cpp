// fixel-gud-vm-host: the host side of driver.gud_dummy_hcd, inside the VM.
//
// fixel's real libusb transport (libusb_port.cpp) opens the FunctionFS GUD
// gadget (1d50:614d) through dummy_hcd and usbcore's usbfs, GudDisplay brings
// it up, and the demo scene (fb_scene: default.json at 800x600) is rendered
// by the fixed-point core straight into it. Then the frame the device
// assembled (<frame-file>, written by fixel-ffs-gud-device once it counts as
// many completed buffers as this side sent) is compared byte for byte with
// the same scene rendered into memory. Console lines:
//   FIXEL-GUD-HOST <set_buffers> <bulk_bytes> <control_bytes> <status_polls> <covered> <drawn> <ms>
//   FIXEL-GUD-COMPARE <differing bytes> <first differing byte or -1> <fnv1a64 of the host render>
//   FIXEL-GUD-HOST-ERROR <why>
// With --then-unplugged it renders a second frame, during which the device
// unbinds from the UDC, and reports how that frame and a re-init ended:
//   FIXEL-GUD-FAULT ms=<ms>; frame=<status>; reinit=<status>; <error text>
//   usage: fixel-gud-vm-host <frame-file> [--then-unplugged]
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fbdev/fb_scene.hpp"
#include "gud/gud_display.hpp"
#include "usb/usb_port.hpp"
#include "usb/vm/frame_hash.hpp"

using namespace fixel;

namespace {

int error(const std::string& why) {
  std::printf("FIXEL-GUD-HOST-ERROR %s\n", why.c_str());
  std::fflush(stdout);
  return 1;
}
std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  const bool unplug = argc == 3 && std::string(argv[2]) == "--then-unplugged";
  if (argc != 2 && !unplug) return error("usage: fixel-gud-vm-host <frame-file> [--then-unplugged]");
  const std::string frame_file = argv[1];
  auto opener = boards::make_libusb_opener();
  boards::GudDisplay gud(*opener, boards::GudConfig{});
  // The gadget enumerates a moment after the UDC is bound.
  display::BusStatus st = display::BusStatus::absent;
  for (int i = 0; i < 100; ++i) {
    st = gud.init();
    if (st == display::BusStatus::ok || (st != display::BusStatus::absent && st != display::BusStatus::disconnected)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (st != display::BusStatus::ok) return error("init: " + gud.last_error());
  if (gud.width() != boards::fbscene::width() || gud.height() != boards::fbscene::height())
    return error("device mode " + std::to_string(gud.width()) + "x" + std::to_string(gud.height()) +
                 " is not the scene's size");
  const auto t0 = std::chrono::steady_clock::now();
  RenderStats rs{};
  const bool ok = boards::fbscene::render(gud, gud.format(), &rs);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count();
  if (!ok || gud.last_status() != display::BusStatus::ok) return error("render: " + gud.last_error());
  const auto& c = gud.counts();
  std::printf("FIXEL-GUD-HOST %llu %llu %llu %llu %u %u %lld\n", static_cast<unsigned long long>(c.set_buffers),
              static_cast<unsigned long long>(c.bulk_bytes), static_cast<unsigned long long>(c.control_bytes),
              static_cast<unsigned long long>(c.status_polls), unsigned{rs.pixels_covered},
              unsigned{rs.triangles_drawn}, static_cast<long long>(ms));
  std::fflush(stdout);

  // Wait for the device to have every buffer, then compare.
  const std::string want_count = std::to_string(c.set_buffers) + "\n";
  for (int i = 0; i < 50 && slurp(frame_file + ".count") != want_count; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (slurp(frame_file + ".count") != want_count)
    return error("the device did not complete " + std::to_string(c.set_buffers) + " buffers (it reports '" +
                 slurp(frame_file + ".count") + "')");
  const std::string got = slurp(frame_file);
  std::vector<uint8_t> want;
  RenderStats ms_stats{};
  if (!boards::fbscene::render_to_memory(gud.format(), &want, &ms_stats)) return error("memory render failed");
  if (got.size() != want.size())
    return error("device frame is " + std::to_string(got.size()) + " bytes, the render " + std::to_string(want.size()));
  size_t bad = 0;
  long long first = -1;
  for (size_t i = 0; i < want.size(); ++i) {
    if (static_cast<uint8_t>(got[i]) != want[i] && bad++ == 0) first = static_cast<long long>(i);
  }
  std::printf("FIXEL-GUD-COMPARE %zu %lld %016llx\n", bad, first,
              static_cast<unsigned long long>(boards::vm::fnv1a64(want.data(), want.size())));
  std::fflush(stdout);
  if (bad != 0 || !unplug) return bad == 0 ? 0 : 1;

  // The fault: the device goes away in the middle of this frame's bulk data.
  const auto t1 = std::chrono::steady_clock::now();
  const bool second = boards::fbscene::render(gud, gud.format(), &rs);
  const auto fault_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t1).count();
  const display::BusStatus frame_status = second ? display::BusStatus::ok : gud.last_status();
  const std::string why = gud.last_error();
  const display::BusStatus reinit = gud.init();
  std::printf("FIXEL-GUD-FAULT ms=%lld; frame=%s; reinit=%s; %s\n", static_cast<long long>(fault_ms),
              display::bus_status_name(frame_status), display::bus_status_name(reinit), why.c_str());
  std::fflush(stdout);
  return 0;
}
