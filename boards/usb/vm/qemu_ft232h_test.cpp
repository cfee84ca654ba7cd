// fixel-ft232h-qemu-test: the real FT232H transport against a real USB stack
// (CTest driver.ft232h_dummy_hcd, label driver).
//
// Boots Debian's kernel under QEMU as driver.gud_dummy_hcd does (gadget_vm.hpp)
// with one gadget case: 0403:6014 served by fixel-ffs-ft232h-device (devsim's
// FT232H MPSSE decoder and ST7789 240x240 panel simulator behind FunctionFS),
// and fixel-ft232h-vm-host (Ft232hBus + libusb_port.cpp + DcsPanel) rendering
// the demo scene at 240x240 into it, then comparing the panel's glass with a
// memory render. This side checks the verdicts, that the device decoded
// exactly the SPI bytes the host sent with no bridge or panel protocol error
// and the display on, and that the glass's fingerprint equals that of its own
// render of the scene. Then the unplug: the device unbinds from the UDC
// 60,000 bytes into the second frame; that frame must end "disconnected"
// within 2 s and the reconnect must find no device.
// Exit 0 = identical, 1 = different or broken, 77 = not run.
//   usage: fixel-ft232h-qemu-test <ffs-ft232h-device> <ft232h-vm-host> <work-dir>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/qemu_vm.hpp"
#include "fbdev/fb_scene.hpp"
#include "fixel/display/bus.hpp"
#include "usb/vm/gadget_vm.hpp"

namespace fs = std::filesystem;
using namespace fixel;
using namespace fixel::boards::qemu_vm;
using fixel::boards::vm::last_line;

namespace {

// One 240x240 RGB565 frame is 115,200 SPI bytes (plus ~0.1 % MPSSE and window
// commands): the unbind lands about 60,000 bytes into the second frame.
constexpr unsigned long long kUnbindAt = 240ull * 240 * 2 + 60000;

boards::vm::GadgetCase ft232h_case() {
  boards::vm::GadgetCase c;
  c.name = "ft232h";
  c.vid = 0x0403;
  c.pid = 0x6014;
  c.bcd_device = 0x0900;  // the FT232H's device release
  c.product = "fixel FT232H (FunctionFS)";
  c.device_cmd = "/fixel-ffs-ft232h-device $FFS /tmp/glass.bin $READY unbind=" + std::to_string(kUnbindAt) + " $UDC";
  c.host_cmd = "/fixel-ft232h-vm-host /tmp/glass.bin --then-unplugged";
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) return fail("usage: fixel-ft232h-qemu-test <ffs-ft232h-device> <ft232h-vm-host> <work-dir>");
  const fs::path device = argv[1], host = argv[2], work = argv[3];
  std::string vmlinuz;
  const int rc = boards::vm::prepare_guest(work, {{device}, {host}}, {ft232h_case()}, &vmlinuz);
  if (rc >= 0) return rc;

  boards::vm::CompareRun run;
  const std::string broken = boards::vm::run_compare_case(work, vmlinuz, "FIXEL-FT232H", &run);
  if (!broken.empty()) return fail(broken);
  const std::string& log = run.log;

  unsigned long long spi = 0, usb = 0, writes = 0, sck = 0, covered = 0, drawn = 0, ms = 0;
  if (std::sscanf(last_line(log, "FIXEL-FT232H-HOST").c_str(), "%llu %llu %llu %llu %llu %llu %llu", &spi, &usb,
                  &writes, &sck, &covered, &drawn, &ms) != 7)
    return fail("no FIXEL-FT232H-HOST line:\n" + run.tail);
  // The first whole frame the device reported (the second frame never completes).
  const auto frames = boards::vm::lines(log, "FIXEL-FT232H-FRAME");
  if (frames.empty()) return fail("the device reported no frame:\n" + run.tail);
  unsigned long long dev_frames = 0, dev_spi = 0, dev_usb = 0, dev_sck = 0, dev_errors = 0;
  char dev_hash[32] = {};
  if (std::sscanf(frames.front().c_str(), "%llu %llu %llu %31s sck %llu errors %llu", &dev_frames, &dev_spi, &dev_usb,
                  dev_hash, &dev_sck, &dev_errors) != 6)
    return fail("malformed FIXEL-FT232H-FRAME line: " + frames.front());
  const std::string shown = frames.front().substr(frames.front().find("; display: ") + 11);
  std::printf("VM: FT232H gadget on dummy_hcd: %llu SPI bytes in %llu USB bytes, %llu bulk writes, SCK %llu Hz; render "
              "+ transfer %llu ms in the guest; %llu pixels covered, %llu triangles; compare done %.1f s after boot\n",
              spi, usb, writes, sck, ms, covered, drawn, run.seconds);
  std::printf("device: frame %llu, %llu SPI bytes, %llu USB bytes, SCK %llu Hz, protocol errors %llu, display %s, glass "
              "fnv1a64 %s\n",
              dev_frames, dev_spi, dev_usb, dev_sck, dev_errors, shown.c_str(), dev_hash);
  if (dev_errors != 0) return fail("the bridge or panel simulator flagged protocol errors: " + frames.front());
  if (shown != "ok") return fail("the panel does not show its RAM: " + shown);
  if (dev_spi != spi || dev_usb != usb) return fail("device and host disagree on SPI or USB bytes");
  if (dev_sck != sck) return fail("the device's SCK is not the host's");

  std::vector<uint8_t> want;
  RenderStats st{};
  if (!boards::fbscene::render_to_memory(PixelFormat::rgb565_be, &want, &st)) return fail("the host render failed");
  const std::string host_hash = boards::vm::hash_text(want);
  std::printf("host render: %u pixels covered, %u triangles, %zu bytes, fnv1a64 %s\n", unsigned{st.pixels_covered},
              unsigned{st.triangles_drawn}, want.size(), host_hash.c_str());
  if (st.pixels_covered != covered || st.triangles_drawn != drawn) return fail("guest and host render stats differ");
  if (host_hash != dev_hash || host_hash != run.vm_hash)
    return fail("the panel's glass is not the host's render of the scene");

  // The unplug: a clear "disconnected" for the frame, within the transfer timeout, and no device to reopen.
  const std::string unplug = boards::vm::unplug_verdict(run, "FIXEL-FT232H", "reopen");
  if (!unplug.empty()) return fail(unplug);
  return 0;
}
