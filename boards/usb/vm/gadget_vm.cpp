#include "usb/vm/gadget_vm.hpp"

#include <cinttypes>
#include <cstdio>

#include "fixel/display/bus.hpp"
#include "usb/vm/frame_hash.hpp"

namespace fs = std::filesystem;

namespace fixel::boards::vm {

namespace {

std::string hex4(uint16_t v) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%04x", v);
  return b;
}

// One case: gadget, FunctionFS, device program, UDC bound, host program, teardown.
std::string case_script(const GadgetCase& c) {
  const std::string g = "/sys/kernel/config/usb_gadget/" + c.name;
  std::string s = "echo FIXEL-CASE-BEGIN " + c.name + "\n";
  s += "G=" + g + "; FFS=/dev/ffs-" + c.name + "; READY=/tmp/ready-" + c.name + "; UDC=$G/UDC\n";
  s += "mkdir $G && echo " + hex4(c.vid) + " > $G/idVendor && echo " + hex4(c.pid) + " > $G/idProduct && echo " +
       hex4(c.bcd_device) + " > $G/bcdDevice\n";
  s += "mkdir $G/strings/0x409 && echo fixel > $G/strings/0x409/manufacturer && echo '" + c.product +
       "' > $G/strings/0x409/product\n";
  s += "mkdir $G/configs/c.1 $G/functions/ffs." + c.name + " && ln -s $G/functions/ffs." + c.name + " $G/configs/c.1/\n";
  s += "mkdir -p $FFS && mount -t functionfs " + c.name + " $FFS || echo FIXEL-VM-ERROR mount functionfs\n";
  // The device writes its descriptors before the UDC is bound (FunctionFS refuses to bind earlier).
  s += c.device_cmd + " &\nDEV=$!\n";
  s += "for i in $(seq 100); do [ -e $READY ] && break; sleep 0.1; done\n";
  s += "ls /sys/class/udc > $UDC || echo FIXEL-VM-ERROR bind UDC\n";
  s += c.host_cmd + "\n";
  s += "kill -9 $DEV; sleep 0.2; echo > $UDC 2>/dev/null; umount $FFS\n";
  s += "echo FIXEL-CASE-END " + c.name + "\n";
  return s;
}

std::string init_script(const std::vector<fs::path>& modules, const std::vector<GadgetCase>& cases) {
  std::string s =
      "#!/bin/sh\n"
      "mount -t devtmpfs dev /dev\nmount -t proc proc /proc\nmount -t sysfs sys /sys\n"
      "exec > /dev/ttyS0 2>&1\n";
  for (const auto& m : modules)
    s += "insmod /modules/" + m.filename().string() + " || echo FIXEL-VM-ERROR insmod " + m.filename().string() + "\n";
  s += "mount -t configfs none /sys/kernel/config\n";
  for (const auto& c : cases) s += case_script(c);
  s += "echo FIXEL-INIT-END\nwhile true; do sleep 60; done\n";
  return s;
}

}  // namespace

int prepare_guest(const fs::path& work, const GuestPrograms& progs, const std::vector<GadgetCase>& cases,
                  std::string* vmlinuz) {
  using namespace qemu_vm;
  const std::string tools = missing_tools();
  if (!tools.empty()) return skip(tools);
  for (const auto& d : progs.devices) {
    if (!statically_linked(d))
      return skip(d.filename().string() + " is not statically linked (sanitizer builds cannot link it static)");
  }
  std::string why;
  Kernel k;
  fs::create_directories(work);
  // One kernel cache beside the work directories serves every USB test
  // (CTest's RESOURCE_LOCK usb_qemu_kernel keeps them from fetching at once).
  if (!kernel(work.parent_path() / "usb-qemu-kernel", {"dummy_hcd", "usb_f_fs"}, &k, &why))
    return skip("no Debian kernel: " + why);
  // libusb-1.0.a needs libudev, which Debian ships only shared: the host
  // programs are dynamic and take their libraries and loader along.
  std::vector<std::pair<fs::path, std::string>> files;
  for (const auto& d : progs.devices) files.emplace_back(d, "/" + d.filename().string());
  for (const auto& h : progs.hosts) {
    files.emplace_back(h, "/" + h.filename().string());
    if (!shared_libraries(h, &files, &why)) return fail(why);
  }
  for (const auto& m : k.modules) files.emplace_back(m, "/modules/" + m.filename().string());
  if (!initramfs(work / "initramfs", static_busybox(), files,
                 {"sh", "mount", "umount", "mkdir", "ln", "ls", "sleep", "seq", "insmod", "cat", "echo", "kill"},
                 init_script(k.modules, cases), work / "initrd.cpio", &why))
    return fail(why);
  *vmlinuz = k.vmlinuz;
  return -1;
}

namespace {
// The rest of the line from b, without the serial console's carriage return.
std::string rest_of_line(const std::string& log, size_t b) {
  std::string l = log.substr(b, log.find('\n', b) - b);
  if (!l.empty() && l.back() == '\r') l.pop_back();
  return l;
}
}  // namespace

std::string run_compare_case(const fs::path& work, const std::string& vmlinuz, const std::string& tag, CompareRun* out) {
  qemu_vm::Vm vm(work, vmlinuz, work / "initrd.cpio", "console=ttyS0 panic=-1 quiet", {});
  const std::string seen = vm.wait_for({tag + "-COMPARE", tag + "-HOST-ERROR", "FIXEL-CASE-END"}, 150);
  out->seconds = vm.seconds();
  out->fault_seen = vm.wait_for({tag + "-FAULT", "FIXEL-CASE-END"}, 30);
  vm.stop();
  out->log = vm.log();
  out->tail = vm.log_tail();
  if (seen.empty()) return "guest did not finish in 150 s (or qemu exited); serial log:\n" + out->tail;
  if (seen != tag + "-COMPARE") return "guest reported:\n" + out->tail;
  unsigned long long bad = 0;
  long long first = 0;
  char hash[32] = {};
  if (std::sscanf(last_line(out->log, tag + "-COMPARE").c_str(), "%llu %lld %31s", &bad, &first, hash) != 3)
    return "malformed " + tag + "-COMPARE line";
  out->vm_hash = hash;
  if (bad != 0)
    return "the device's frame differs from the guest's render in " + std::to_string(bad) + " bytes, first at byte " +
           std::to_string(first);
  return "";
}

std::string unplug_verdict(const CompareRun& run, const std::string& tag, const std::string& retry) {
  using display::BusStatus;
  const std::string fault = last_line(run.log, tag + "-FAULT");
  long long ms = -1;
  if (run.fault_seen != tag + "-FAULT" || std::sscanf(fault.c_str(), "ms=%lld;", &ms) != 1)
    return "the host side did not report the unplugged frame (hung?):\n" + run.tail;
  std::printf("unbind mid-frame (%s): %s\n", last_line(run.log, tag + "-DEV-FAULT").c_str(), fault.c_str());
  const std::string frame = std::string("frame=") + display::bus_status_name(BusStatus::disconnected) + ";";
  if (fault.find(frame) == std::string::npos) return "the unplugged frame did not end " + frame;
  if (ms > 2000) return "the unplugged frame took " + std::to_string(ms) + " ms to fail";
  if (fault.find(retry + "=" + display::bus_status_name(BusStatus::ok) + ";") != std::string::npos)
    return retry + " succeeded without a device";
  return "";
}

std::string hash_text(const std::vector<uint8_t>& frame) {
  char h[32];
  std::snprintf(h, sizeof h, "%016" PRIx64, fnv1a64(frame.data(), frame.size()));
  return h;
}

std::string last_line(const std::string& log, const std::string& key) {
  const size_t at = log.rfind(key + " ");
  return at == std::string::npos ? "" : rest_of_line(log, at + key.size() + 1);
}

std::vector<std::string> lines(const std::string& log, const std::string& key) {
  std::vector<std::string> out;
  for (size_t at = log.find(key + " "); at != std::string::npos; at = log.find(key + " ", at + 1)) {
    if (at != 0 && log[at - 1] != '\n') continue;
    out.push_back(rest_of_line(log, at + key.size() + 1));
  }
  return out;
}

}  // namespace fixel::boards::vm
