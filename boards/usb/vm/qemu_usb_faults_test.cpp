// fixel-usb-faults-qemu-test: USB faults made by a real USB stack, for the GUD
// and FT232H transports (CTest driver.usb_faults_dummy_hcd, label driver).
//
// One boot of Debian's kernel under QEMU (gadget_vm.hpp) runs ten gadget
// cases in turn: for each transport, its FunctionFS device program
// (fixel-ffs-gud-device / fixel-ffs-ft232h-device) makes one fault and the
// host program (fixel-gud-vm-host / fixel-ft232h-vm-host --fault) opens,
// inits and renders one frame through libusb and usbcore:
//   stall          the device stalls a vendor control request (GUD
//                  GET_DESCRIPTOR, FTDI SET_BITMODE)
//   halt           the device halts its bulk OUT endpoint mid-frame
//   timeout        the device stops reading bulk OUT mid-frame
//   no-bulk-out    the interface has no bulk OUT endpoint
//   interrupt-out  the OUT endpoint is an interrupt endpoint
// For FT232H a second frame follows (after clear_status(): the MPSSE
// resync): whole after the halt (the libusb port cleared it), timing out
// again while the device still does not read.
// (the unplug is in driver.gud_dummy_hcd and driver.ft232h_dummy_hcd). Each
// must fail at the stage and with the status and error text below, within
// its time bound: no hang, no misleading error.
// Exit 0 = every case as expected, 1 = not, 77 = not run.
//   usage: fixel-usb-faults-qemu-test <ffs-gud-device> <gud-vm-host> <ffs-ft232h-device> <ft232h-vm-host> <work-dir>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/qemu_vm.hpp"
#include "fixel/display/bus.hpp"
#include "usb/vm/gadget_vm.hpp"

namespace fs = std::filesystem;
using namespace fixel;
using namespace fixel::boards::qemu_vm;
using display::BusStatus;

namespace {

struct Expect {
  const char* transport;  // gud, ft232h
  const char* name;
  const char* device_fault;
  const char* stage;
  BusStatus status;
  const char* text;       // in the error text
  long long max_ms;       // of the failing stage
  const char* next;       // FT232H: how the frame after clear_status() ends ("" = not checked)
};

// GUD and FT232H transfer timeouts are 1000 ms (GudConfig, Ft232hConfig): a
// timeout case takes that, the others about 100 ms on an idle machine; the
// bounds leave room for a loaded one (up to 600 ms seen) and still catch a hang.
const Expect kCases[] = {
    {"gud", "stall", "stall-request=1", "init", BusStatus::protocol, "GET_DESCRIPTOR: pipe error", 2000, ""},
    {"gud", "halt", "halt=200000", "frame", BusStatus::protocol, "pipe error", 2000, ""},
    {"gud", "timeout", "stop=200000", "frame", BusStatus::timeout, "timed out", 3000, ""},
    {"gud", "nobulkout", "no-bulk-out", "init", BusStatus::protocol, "no bulk OUT endpoint (its endpoints: none)", 2000, ""},
    {"gud", "intout", "interrupt-out", "init", BusStatus::protocol, "interrupt OUT", 2000, ""},
    {"ft232h", "stall", "stall-request=11", "open", BusStatus::protocol, "bitmode reset: pipe error", 2000, ""},
    {"ft232h", "halt", "halt=60000", "frame", BusStatus::protocol, "bulk write: pipe error", 2000, "ok"},
    {"ft232h", "timeout", "stop=60000", "frame", BusStatus::timeout, "bulk write: operation timed out", 3000, "timeout"},
    {"ft232h", "nobulkout", "no-bulk-out", "open", BusStatus::protocol, "no bulk OUT endpoint (its endpoints: 0x81 bulk IN)", 2000, ""},
    {"ft232h", "intout", "interrupt-out", "open", BusStatus::protocol, "interrupt OUT", 2000, ""},
};

boards::vm::GadgetCase gadget(const Expect& e) {
  const bool gud = std::string(e.transport) == "gud";
  boards::vm::GadgetCase c;
  c.name = std::string(e.transport) + e.name;
  c.vid = gud ? 0x1d50 : 0x0403;
  c.pid = gud ? 0x614d : 0x6014;
  c.bcd_device = gud ? 0x0100 : 0x0900;
  c.product = std::string("fixel ") + e.transport + " fault " + e.name;
  c.device_cmd = std::string("/fixel-ffs-") + e.transport + "-device $FFS /tmp/frame-" + c.name + " $READY " +
                 e.device_fault + " $UDC";
  c.host_cmd = std::string("/fixel-") + e.transport + "-vm-host /tmp/frame-" + c.name + " --fault " + e.name;
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6)
    return fail("usage: fixel-usb-faults-qemu-test <ffs-gud-device> <gud-vm-host> <ffs-ft232h-device> "
                "<ft232h-vm-host> <work-dir>");
  const fs::path work = argv[5];
  std::vector<boards::vm::GadgetCase> cases;
  for (const Expect& e : kCases) cases.push_back(gadget(e));
  std::string vmlinuz;
  const int rc = boards::vm::prepare_guest(work, {{argv[1], argv[3]}, {argv[2], argv[4]}}, cases, &vmlinuz);
  if (rc >= 0) return rc;

  Vm vm(work, vmlinuz, work / "initrd.cpio", "console=ttyS0 panic=-1 quiet", {});
  const std::string seen = vm.wait_for({"FIXEL-INIT-END"}, 150);
  const double secs = vm.seconds();
  vm.stop();
  if (seen.empty()) return fail("guest did not finish the cases in 150 s (hung?); serial log:\n" + vm.log_tail());
  std::printf("%zu fault cases in one boot, done %.1f s after the boot started\n", cases.size(), secs);

  const auto reports = boards::vm::lines(vm.log(), "FIXEL-USB-FAULT");
  int failed = 0;
  for (const Expect& e : kCases) {
    const std::string id = std::string(e.transport) + ":" + e.name;
    std::string got;
    for (const auto& r : reports)
      if (r.rfind(id + " ", 0) == 0) got = r;
    long long ms = -1;
    const bool parsed = std::sscanf(got.c_str() + (got.empty() ? 0 : id.size()), " ms=%lld;", &ms) == 1;
    const std::string want_stage = std::string("stage=") + e.stage + "; status=" + display::bus_status_name(e.status) + ";";
    std::string why;
    if (!parsed) why = "no report (hung or crashed?)";
    else if (got.find(want_stage) == std::string::npos) why = "expected " + want_stage;
    else if (got.find(e.text) == std::string::npos) why = std::string("expected the error to say '") + e.text + "'";
    else if (ms > e.max_ms) why = "took longer than " + std::to_string(e.max_ms) + " ms";
    else if (*e.next && got.find(std::string("next=") + e.next + ";") == std::string::npos)
      why = std::string("expected the next frame to end ") + e.next;
    std::printf("%-8s %-16s %s%s%s\n", why.empty() ? "ok" : "WRONG", id.c_str(), got.empty() ? "-" : got.c_str() + id.size() + 1,
                why.empty() ? "" : "  <- ", why.c_str());
    failed += !why.empty();
  }
  if (failed != 0) return fail(std::to_string(failed) + " fault case(s) not as expected; serial log:\n" + vm.log_tail(6000));
  return 0;
}
