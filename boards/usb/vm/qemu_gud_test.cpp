// fixel-gud-qemu-test: the real libusb transport against a real USB stack
// (CTest driver.gud_dummy_hcd, label driver).
//
// Boots Debian's own kernel (the fbdev test's linux-image-6.1.0-*-amd64,
// fetched and cached in the build tree with the modules below and their
// dependencies) under qemu-system-x86_64. The initramfs's init loads
// dummy_hcd (a software USB host + device controller pair) and usb_f_fs,
// builds a configfs gadget 1d50:614d with one FunctionFS function, starts
// fixel-ffs-gud-device on it (the GUD device: gud_sim behind FunctionFS),
// binds the UDC, and runs fixel-gud-vm-host: libusb_port.cpp + GudDisplay
// enumerate the gadget through usbcore, render the demo scene into it, and
// compare what the device assembled with a memory render of the same scene,
// byte for byte. This side checks the verdicts and that the device's frame
// fingerprint equals that of its own render of the scene (the same
// fbscene::render_to_memory call), so the VM's render is also the host's.
// Exit 0 = identical, 1 = different or broken, 77 = not run (no qemu, cpio,
// static busybox, kernel package or module).
//   usage: fixel-gud-qemu-test <ffs-gud-device> <gud-vm-host> <work-dir>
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

// The fault: the device unbinds from the UDC once this many bulk bytes have
// arrived: one whole 800x600 RGB565 frame, then 5 of the second frame's 64000-byte
// buffers and the first 16 KiB read of the 6th (a bulk transfer in flight).
constexpr unsigned long long kFrameBytes = 800ull * 600 * 2, kUnbindAt = kFrameBytes + 5 * 64000 + 16384;

boards::vm::GadgetCase gud_case() {
  boards::vm::GadgetCase c;
  c.name = "gud";
  c.vid = 0x1d50;
  c.pid = 0x614d;
  c.product = "fixel GUD (FunctionFS)";
  c.device_cmd = "/fixel-ffs-gud-device $FFS /tmp/gud-frame.bin $READY unbind=" + std::to_string(kUnbindAt) + " $UDC";
  c.host_cmd = "/fixel-gud-vm-host /tmp/gud-frame.bin --then-unplugged";
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) return fail("usage: fixel-gud-qemu-test <ffs-gud-device> <gud-vm-host> <work-dir>");
  const fs::path device = argv[1], host = argv[2], work = argv[3];
  std::string vmlinuz;
  const int rc = boards::vm::prepare_guest(work, {{device}, {host}}, {gud_case()}, &vmlinuz);
  if (rc >= 0) return rc;

  boards::vm::CompareRun run;
  const std::string broken = boards::vm::run_compare_case(work, vmlinuz, "FIXEL-GUD", &run);
  if (!broken.empty()) return fail(broken);
  const std::string& log = run.log;

  unsigned long long sets = 0, bulk = 0, ctrl = 0, polls = 0, covered = 0, drawn = 0, ms = 0;
  if (std::sscanf(last_line(log, "FIXEL-GUD-HOST").c_str(), "%llu %llu %llu %llu %llu %llu %llu", &sets, &bulk, &ctrl,
                  &polls, &covered, &drawn, &ms) != 7)
    return fail("no FIXEL-GUD-HOST line:\n" + run.tail);
  unsigned long long dev_buffers = 0, dev_bytes = 0, dev_errors = 0;
  char dev_hash[32] = {};
  if (std::sscanf(last_line(log, "FIXEL-GUD-FRAME").c_str(), "%llu %llu %31s errors %llu", &dev_buffers, &dev_bytes,
                  dev_hash, &dev_errors) != 4)
    return fail("the device reported no frame:\n" + run.tail);
  std::printf("VM: GUD gadget on dummy_hcd: %llu SET_BUFFERs, %llu bulk bytes, %llu control bytes, %llu GET_STATUS "
              "polls; render + transfer %llu ms in the guest; %llu pixels covered, %llu triangles; compare done %.1f s "
              "after boot started\n",
              sets, bulk, ctrl, polls, ms, covered, drawn, run.seconds);
  std::printf("device: %llu buffers, %llu bulk bytes, protocol errors %llu, frame fnv1a64 %s\n",
              dev_buffers, dev_bytes, dev_errors, dev_hash);
  if (dev_errors != 0) return fail("the GUD device flagged protocol errors: " + last_line(log, "FIXEL-GUD-FRAME"));
  if (dev_buffers != sets || dev_bytes != bulk) return fail("device and host disagree on buffers or bulk bytes");

  std::vector<uint8_t> want;
  RenderStats st{};
  if (!boards::fbscene::render_to_memory(PixelFormat::rgb565_le, &want, &st)) return fail("the host render failed");
  const std::string host_hash = boards::vm::hash_text(want);
  std::printf("host render: %u pixels covered, %u triangles, %zu bytes, fnv1a64 %s\n", unsigned{st.pixels_covered},
              unsigned{st.triangles_drawn}, want.size(), host_hash.c_str());
  if (want.size() != bulk) return fail("bulk bytes are not one full RGB565 frame");
  if (st.pixels_covered != covered || st.triangles_drawn != drawn) return fail("guest and host render stats differ");
  if (host_hash != dev_hash || host_hash != run.vm_hash)
    return fail("the device's frame is not the host's render of the scene");

  // The unplug: a clear "disconnected" for the frame, within the transfer timeout, and no device to re-init.
  const std::string unplug = boards::vm::unplug_verdict(run, "FIXEL-GUD", "reinit");
  if (!unplug.empty()) return fail(unplug);
  return 0;
}
