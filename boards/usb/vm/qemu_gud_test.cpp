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
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/qemu_vm.hpp"
#include "fbdev/fb_scene.hpp"
#include "fixel/display/bus.hpp"
#include "usb/vm/frame_hash.hpp"

namespace fs = std::filesystem;
using namespace fixel;
using namespace fixel::boards::qemu_vm;

namespace {

// The fault: the device unbinds from the UDC once this many bulk bytes have
// arrived: one whole 800x600 RGB565 frame, then 5 of the second frame's 64000-byte
// buffers and the first 16 KiB read of the 6th (a bulk transfer in flight).
constexpr unsigned long long kFrameBytes = 800ull * 600 * 2, kUnbindAt = kFrameBytes + 5 * 64000 + 16384;

// configfs gadget with one FunctionFS function; the device program writes its
// descriptors before the UDC is bound (FunctionFS refuses to bind earlier).
std::string init_script(const std::vector<fs::path>& modules) {
  std::string s =
      "#!/bin/sh\n"
      "mount -t devtmpfs dev /dev\nmount -t proc proc /proc\nmount -t sysfs sys /sys\n"
      "exec > /dev/ttyS0 2>&1\n";
  for (const auto& m : modules) s += "insmod /modules/" + m.filename().string() + " || echo FIXEL-GUD-VM-ERROR insmod " + m.filename().string() + "\n";
  s += "mount -t configfs none /sys/kernel/config\n"
       "G=/sys/kernel/config/usb_gadget/fixel\n"
       "mkdir $G && echo 0x1d50 > $G/idVendor && echo 0x614d > $G/idProduct\n"
       "mkdir $G/strings/0x409 && echo fixel > $G/strings/0x409/manufacturer && echo 'fixel GUD (FunctionFS)' > $G/strings/0x409/product\n"
       "mkdir $G/configs/c.1 $G/functions/ffs.gud && ln -s $G/functions/ffs.gud $G/configs/c.1/\n"
       "mkdir -p /dev/ffs-gud && mount -t functionfs gud /dev/ffs-gud || echo FIXEL-GUD-VM-ERROR mount functionfs\n"
       "/fixel-ffs-gud-device /dev/ffs-gud /tmp/gud-frame.bin /tmp/gud-ready " + std::to_string(kUnbindAt) +
       " $G/UDC &\n"
       "for i in $(seq 100); do [ -e /tmp/gud-ready ] && break; sleep 0.1; done\n"
       "ls /sys/class/udc > $G/UDC || echo FIXEL-GUD-VM-ERROR bind UDC\n"
       "/fixel-gud-vm-host /tmp/gud-frame.bin --then-unplugged\n"
       "echo FIXEL-INIT-END\nwhile true; do sleep 60; done\n";
  return s;
}

// The last "KEY ..." line of the log, without the key; empty if none.
std::string last_line(const std::string& log, const std::string& key) {
  const size_t at = log.rfind(key + " ");
  if (at == std::string::npos) return "";
  const size_t b = at + key.size() + 1;
  return log.substr(b, log.find('\n', b) - b);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) return fail("usage: fixel-gud-qemu-test <ffs-gud-device> <gud-vm-host> <work-dir>");
  const fs::path device = argv[1], host = argv[2], work = argv[3];
  const std::string tools = missing_tools();
  if (!tools.empty()) return skip(tools);
  if (!statically_linked(device))
    return skip("fixel-ffs-gud-device is not statically linked (sanitizer builds cannot link it static)");
  std::string why;
  Kernel k;
  if (!kernel(work / "kernel", {"dummy_hcd", "usb_f_fs"}, &k, &why)) return skip("no Debian kernel: " + why);

  // libusb-1.0.a needs libudev, which Debian ships only shared: the host
  // program is dynamic and takes its libraries and loader along.
  std::vector<std::pair<fs::path, std::string>> files = {{device, "/fixel-ffs-gud-device"},
                                                         {host, "/fixel-gud-vm-host"}};
  if (!shared_libraries(host, &files, &why)) return fail(why);
  for (const auto& m : k.modules) files.emplace_back(m, "/modules/" + m.filename().string());
  const fs::path initrd = work / "initrd.cpio";
  if (!initramfs(work / "initramfs", static_busybox(), files,
                 {"sh", "mount", "mkdir", "ln", "ls", "sleep", "seq", "insmod", "cat", "echo"},
                 init_script(k.modules), initrd, &why))
    return fail(why);

  Vm vm(work, k.vmlinuz, initrd, "console=ttyS0 panic=-1 quiet", {});
  const std::string seen = vm.wait_for({"FIXEL-GUD-COMPARE", "FIXEL-GUD-HOST-ERROR", "FIXEL-INIT-END"}, 150);
  const double secs = vm.seconds();
  const std::string fault_seen = vm.wait_for({"FIXEL-GUD-FAULT", "FIXEL-INIT-END"}, 30);
  vm.stop();
  const std::string& log = vm.log();
  if (seen.empty()) return fail("guest did not finish in 150 s (or qemu exited); serial log:\n" + vm.log_tail());
  if (seen != "FIXEL-GUD-COMPARE") return fail("guest reported:\n" + vm.log_tail());

  unsigned long long sets = 0, bulk = 0, ctrl = 0, polls = 0, covered = 0, drawn = 0, ms = 0;
  if (std::sscanf(last_line(log, "FIXEL-GUD-HOST").c_str(), "%llu %llu %llu %llu %llu %llu %llu", &sets, &bulk, &ctrl,
                  &polls, &covered, &drawn, &ms) != 7)
    return fail("no FIXEL-GUD-HOST line:\n" + vm.log_tail());
  unsigned long long bad = 0;
  long long first = 0;
  char vm_hash[32] = {};
  if (std::sscanf(last_line(log, "FIXEL-GUD-COMPARE").c_str(), "%llu %lld %31s", &bad, &first, vm_hash) != 3)
    return fail("malformed FIXEL-GUD-COMPARE line");
  unsigned long long dev_buffers = 0, dev_bytes = 0, dev_errors = 0;
  char dev_hash[32] = {};
  if (std::sscanf(last_line(log, "FIXEL-GUD-FRAME").c_str(), "%llu %llu %31s errors %llu", &dev_buffers, &dev_bytes,
                  dev_hash, &dev_errors) != 4)
    return fail("the device reported no frame:\n" + vm.log_tail());
  std::printf("VM: GUD gadget on dummy_hcd: %llu SET_BUFFERs, %llu bulk bytes, %llu control bytes, %llu GET_STATUS "
              "polls; render + transfer %llu ms in the guest; %llu pixels covered, %llu triangles; compare done %.1f s "
              "after boot started\n",
              sets, bulk, ctrl, polls, ms, covered, drawn, secs);
  std::printf("device: %llu buffers, %llu bulk bytes, protocol errors %llu, frame fnv1a64 %s; %llu bytes differ\n",
              dev_buffers, dev_bytes, dev_errors, dev_hash, bad);
  if (dev_errors != 0) return fail("the GUD device flagged protocol errors: " + last_line(log, "FIXEL-GUD-FRAME"));
  if (dev_buffers != sets || dev_bytes != bulk) return fail("device and host disagree on buffers or bulk bytes");
  if (bad != 0) return fail("the device's frame differs from the render in " + std::to_string(bad) +
                            " bytes, first at byte " + std::to_string(first));

  std::vector<uint8_t> want;
  RenderStats st{};
  if (!boards::fbscene::render_to_memory(PixelFormat::rgb565_le, &want, &st)) return fail("the host render failed");
  char host_hash[32];
  std::snprintf(host_hash, sizeof host_hash, "%016" PRIx64, boards::vm::fnv1a64(want.data(), want.size()));
  std::printf("host render: %u pixels covered, %u triangles, %zu bytes, fnv1a64 %s\n", unsigned{st.pixels_covered},
              unsigned{st.triangles_drawn}, want.size(), host_hash);
  if (want.size() != bulk) return fail("bulk bytes are not one full RGB565 frame");
  if (st.pixels_covered != covered || st.triangles_drawn != drawn) return fail("guest and host render stats differ");
  if (std::string(host_hash) != dev_hash || std::string(host_hash) != vm_hash)
    return fail("the device's frame is not the host's render of the scene");

  // The fault: a clear "disconnected" for the frame, within the transfer timeout, and no device to re-init.
  const std::string fault = last_line(log, "FIXEL-GUD-FAULT");
  long long fault_ms = -1;
  if (fault_seen != "FIXEL-GUD-FAULT" || std::sscanf(fault.c_str(), "ms=%lld;", &fault_ms) != 1)
    return fail("the host side did not report the unplugged frame (hung?):\n" + vm.log_tail());
  std::printf("unbind mid-frame (%s): %s\n", last_line(log, "FIXEL-GUD-DEV-UNBIND").c_str(), fault.c_str());
  const std::string want_frame = std::string("frame=") + display::bus_status_name(display::BusStatus::disconnected) + ";";
  if (fault.find(want_frame) == std::string::npos) return fail("the unplugged frame did not end " + want_frame);
  if (fault_ms > 2000) return fail("the unplugged frame took " + std::to_string(fault_ms) + " ms to fail");
  if (fault.find(std::string("reinit=") + display::bus_status_name(display::BusStatus::ok) + ";") != std::string::npos)
    return fail("re-init succeeded without a device");
  return 0;
}
