// boards/usb/vm/gadget_vm.hpp - one VM boot that runs USB gadget cases.
//
// Owns: what the real-kernel USB tests (driver.gud_dummy_hcd,
// driver.ft232h_dummy_hcd, driver.usb_faults_dummy_hcd) share around
// boards/common/qemu_vm: the checks that give "not run" (tools, the static
// device program, the kernel with dummy_hcd and usb_f_fs), the initramfs with
// the device programs (static) and host programs (dynamic, with their
// libraries), and the guest's init script: for each case in turn a configfs
// gadget (VID:PID, one FunctionFS function) is created, its device program
// started and the UDC bound; the host program runs; then the device program
// is stopped and the UDC unbound, so many cases share one boot. Each case
// ends with "FIXEL-CASE-END <name>", the script with "FIXEL-INIT-END".
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/qemu_vm.hpp"

namespace fixel::boards::vm {

struct GadgetCase {
  std::string name;            // unique, [a-z0-9]
  uint16_t vid = 0, pid = 0, bcd_device = 0x0100;
  std::string product;
  // Shell commands; $FFS is the FunctionFS mount, $READY the file the device
  // writes when it is ready, $UDC the gadget's configfs UDC file.
  std::string device_cmd;      // run in the background
  std::string host_cmd;
};

struct GuestPrograms {
  std::vector<std::filesystem::path> devices;  // statically linked, as /<file name>
  std::vector<std::filesystem::path> hosts;    // dynamic, with what ldd lists
};

// Builds `work`/initrd.cpio for the cases (the kernel is cached in
// `work`/../usb-qemu-kernel, shared by the USB tests); returns -1 when ready, else the
// test's exit code (qemu_vm::skip or fail, with the reason printed).
int prepare_guest(const std::filesystem::path& work, const GuestPrograms& progs, const std::vector<GadgetCase>& cases,
                  std::string* vmlinuz);

// The frame-compare cases (<tag> FIXEL-GUD or FIXEL-FT232H): boots the guest,
// waits up to 150 s for "<tag>-COMPARE" (or "<tag>-HOST-ERROR", or the case's
// end), then up to 30 s for the unplug's "<tag>-FAULT". Returns "" when the
// compare line came and says the device's frame is the guest's render, else
// why not (with the console's tail).
struct CompareRun {
  std::string log, tail, fault_seen;
  double seconds = 0;     // from the boot to the compare line
  std::string vm_hash;    // of the guest's memory render, from the compare line
};
std::string run_compare_case(const std::filesystem::path& work, const std::string& vmlinuz, const std::string& tag,
                             CompareRun* out);
// The unplug verdict from "<tag>-FAULT ms=<ms>; frame=<status>; <retry>=<status>; <text>":
// "" when the frame ended disconnected within 2 s and the retry (re-init,
// reopen) did not succeed, else why not. Prints the line.
std::string unplug_verdict(const CompareRun& run, const std::string& tag, const std::string& retry);
// A frame's FNV-1a 64 as the guest programs print it (16 hex digits).
std::string hash_text(const std::vector<uint8_t>& frame);

// The last "KEY ..." line of the log, without the key; empty if none.
std::string last_line(const std::string& log, const std::string& key);
// Every "KEY ..." line of the log, without the key.
std::vector<std::string> lines(const std::string& log, const std::string& key);

}  // namespace fixel::boards::vm
