// fixel-ffs-ft232h-device: an FT232H with an ST7789 240x240 panel behind it,
// as a real USB device in user space on Linux's FunctionFS (the gadget side
// of driver.ft232h_dummy_hcd and of the FT232H cases of
// driver.usb_faults_dummy_hcd; static, for the test VM's initramfs).
//
// The interface is the chip's (vendor class, bulk IN then bulk OUT, which
// dummy_hcd numbers 0x81 and 0x02 as on the chip); the gadget's 0403:6014 is
// set in configfs. The FTDI vendor requests arrive as FunctionFS SETUP events
// (device recipient, wIndex = interface A = 1, so the function asks for every
// recipient: FUNCTIONFS_ALL_CTRL_RECIP) and go to host_sim/devsim's FT232H
// simulator, the same MPSSE decoder the in-process tests use: reset, purge,
// latency timer, bitmode; GET_MODEM_STATUS and GET_LATENCY_TIMER are
// answered here, anything else stalls. Bulk OUT is the MPSSE stream, decoded
// into SPI bytes with the D/C level for devsim's DCS panel simulator (virtual
// time = the guest's monotonic clock, so the panel checks the real reset and
// sleep-out delays). Bulk IN sends what the chip sends: a packet that starts
// with the two modem status bytes, carrying the MPSSE replies (0xFA <op> for
// a bad opcode), at the latest after the latency timer.
// After every bulk read that changed pixels, the glass (what a viewer sees,
// 240x240 RGB565 big-endian) goes to <glass-file> and the SPI byte count to
// <glass-file>.count; when a whole glass of pixels has been written the
// console gets "FIXEL-FT232H-FRAME <frames> <spi bytes> <usb bytes> <fnv1a64>
// sck <hz> errors <n>[: first]; display: <problem or ok>".
// Faults as ffs_gadget.hpp (unbind, halt, stop: of bulk OUT; stall-request;
// no-bulk-out; interrupt-out).
//   usage: fixel-ffs-ft232h-device <functionfs-mount> <glass-file> <ready-file>
//                                  [<fault> <gadget-UDC-file>]
#include <linux/usb/ch9.h>
#include <linux/usb/functionfs.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "devsim/dcs_panel_sim.hpp"
#include "devsim/ft232h_sim.hpp"
#include "show/ffs_gadget.hpp"
#include "usb/vm/frame_hash.hpp"

using namespace fixel;

namespace {

constexpr const char* kTag = "FIXEL-FT232H-DEV";
constexpr int kDcPin = 4, kResetPin = 5;  // boards.json ft232h-st7789-240x240: ADBUS4, ADBUS5
constexpr uint8_t kGetModemStatus = 0x05, kGetLatencyTimer = 0x0A, kSetLatencyTimer = 0x09;

uint64_t monotonic_us() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

class Device {
 public:
  Device(int ep0, int ep_in, int ep_out, std::string glass_file, ffs::Fault fault)
      : ep0_(ep0), ep_in_(ep_in), ep_out_(ep_out), glass_file_(std::move(glass_file)), fault_(std::move(fault)),
        panel_(devsim::glass_st7789_240x240()), bridge_(panel_, kDcPin, kResetPin, monotonic_us) {}

  void serve_ep0() {
    ffs::serve_events(ep0_, kTag, [this](const usb_functionfs_event& e) {
      if (e.type == FUNCTIONFS_SETUP) setup(e.u.setup);
      if (e.type == FUNCTIONFS_ENABLE) ffs::note(kTag, "ENABLE");
      if (e.type == FUNCTIONFS_DISABLE) ffs::note(kTag, "DISABLE");
    });
  }

  void serve_bulk_out() {
    std::vector<uint8_t> buf(16384);
    bool stopped = false;
    for (;;) {
      while (stopped) std::this_thread::sleep_for(std::chrono::seconds(60));  // the host's writes time out
      const ssize_t n = ::read(ep_out_, buf.data(), buf.size());
      if (n < 0) {
        ffs::note(kTag, std::string("bulk OUT read: ") + std::strerror(errno));
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
      std::lock_guard<std::mutex> l(mu_);
      bytes_ += static_cast<uint64_t>(n);
      stopped = ffs::bulk_fault(fault_, bytes_, ep_out_, kTag, std::to_string(bridge_.spi_bytes()) + " SPI bytes");
      const uint64_t pixels = panel_.pixels_written();
      bridge_.bulk_out(buf.data(), static_cast<size_t>(n));
      if (panel_.pixels_written() != pixels) glass_changed();
      cv_.notify_all();  // a reply may be queued
    }
  }

  // One IN packet at a time, as the chip: status bytes + replies, sent when
  // there are replies or the latency timer ran out; write() returns once the host took it.
  void serve_bulk_in() {
    uint8_t pkt[512];
    for (;;) {
      size_t n = 0;
      {
        std::unique_lock<std::mutex> l(mu_);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(latency_ms_);
        for (;;) {
          n = bridge_.bulk_in(pkt, sizeof pkt);
          if (n > 2 || cv_.wait_until(l, deadline) == std::cv_status::timeout) break;
        }
      }
      if (::write(ep_in_, pkt, n) < 0) {
        ffs::note(kTag, std::string("bulk IN write: ") + std::strerror(errno));
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
  }

 private:
  void setup(const usb_ctrlrequest& r) {
    const bool in = (r.bRequestType & USB_DIR_IN) != 0;
    const uint16_t len = le16toh(r.wLength), value = le16toh(r.wValue), index = le16toh(r.wIndex);
    if ((r.bRequestType & USB_TYPE_MASK) != USB_TYPE_VENDOR ||
        (fault_.kind == ffs::Fault::stall_request && r.bRequest == fault_.at))
      return ffs::stall(ep0_, in);
    std::unique_lock<std::mutex> l(mu_);
    if (in) {
      uint8_t data[2] = {0x32, 0x60};  // modem status, line status: as bulk IN packets start
      size_t n = 0;
      if (r.bRequest == kGetModemStatus) n = 2;
      if (r.bRequest == kGetLatencyTimer) { data[0] = static_cast<uint8_t>(latency_ms_); n = 1; }
      l.unlock();
      if (n == 0 || len < n) return ffs::stall(ep0_, true);
      if (::write(ep0_, data, n) < 0) ffs::note(kTag, std::string("ep0 write: ") + std::strerror(errno));
      return;
    }
    if (len != 0 || bridge_.control_out(r.bRequest, value, index) < 0) {
      l.unlock();
      return ffs::stall(ep0_, false);
    }
    if (r.bRequest == kSetLatencyTimer) latency_ms_ = value == 0 ? 1 : value;
    l.unlock();
    uint8_t none = 0;
    if (::read(ep0_, &none, 0) < 0) ffs::note(kTag, std::string("ep0 status stage: ") + std::strerror(errno));
  }

  // Caller holds mu_.
  void glass_changed() {
    const auto vis = panel_.visible();
    std::vector<uint8_t> out;
    out.reserve(vis.size() * 2);
    for (const devsim::Rgb666& c : vis) {  // the exact inverse of the controller's 565 -> 666
      const uint16_t v = static_cast<uint16_t>((c.r >> 1) << 11 | c.g << 5 | (c.b >> 1));
      out.push_back(static_cast<uint8_t>(v >> 8));
      out.push_back(static_cast<uint8_t>(v));
    }
    const std::string count = std::to_string(bridge_.spi_bytes()) + "\n";
    if (!ffs::write_file(glass_file_, out.data(), out.size()) ||
        !ffs::write_file(glass_file_ + ".count", count.data(), count.size()))
      std::printf("%s-ERROR cannot write %s\n", kTag, glass_file_.c_str());
    if (panel_.pixels_written() % vis.size() != 0) return;
    auto errors = panel_.errors();
    errors.insert(errors.end(), bridge_.errors().begin(), bridge_.errors().end());
    const std::string problem = panel_.display_problem();
    std::printf("FIXEL-FT232H-FRAME %llu %llu %llu %016llx sck %u errors %zu%s%s; display: %s\n",
                static_cast<unsigned long long>(panel_.pixels_written() / vis.size()),
                static_cast<unsigned long long>(bridge_.spi_bytes()), static_cast<unsigned long long>(bytes_),
                static_cast<unsigned long long>(boards::vm::fnv1a64(out.data(), out.size())), bridge_.sck_hz(),
                errors.size(), errors.empty() ? "" : ": ", errors.empty() ? "" : errors.front().c_str(),
                problem.empty() ? "ok" : problem.c_str());
    std::fflush(stdout);
  }

  int ep0_, ep_in_, ep_out_;
  std::string glass_file_;
  ffs::Fault fault_;
  std::mutex mu_;
  std::condition_variable cv_;
  devsim::DcsPanelSim panel_;
  devsim::Ft232hSim bridge_;
  unsigned latency_ms_ = 16;  // the chip's default
  uint64_t bytes_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ffs::Fault fault;
  if (!ffs::parse_args(argc, argv, kTag, "fixel-ffs-ft232h-device", "glass-file", &fault)) return 2;
  const auto eps = ffs::endpoints_for(fault, true);  // IN first: ep1 = 0x81, ep2 = 0x02
  int ep0 = -1;
  std::vector<int> fds;
  if (!ffs::open_function(argv[1], ffs::descriptors(eps, FUNCTIONFS_ALL_CTRL_RECIP), ffs::strings("fixel FT232H"),
                          eps.size(), kTag, &ep0, &fds))
    return 1;
  Device dev(ep0, fds[0], fds.size() > 1 ? fds[1] : -1, argv[2], fault);
  std::thread([&] { dev.serve_bulk_in(); }).detach();
  if (fds.size() > 1) std::thread([&] { dev.serve_bulk_out(); }).detach();
  if (!ffs::announce_ready(argv[3], kTag)) return 1;
  dev.serve_ep0();
  return 1;
}
