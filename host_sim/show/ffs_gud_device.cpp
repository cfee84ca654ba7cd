// fixel-ffs-gud-device: a GUD display as a real USB device, in user space on
// Linux's FunctionFS (the gadget side of driver.gud_dummy_hcd; static, for
// the test VM's initramfs).
//
// It writes the interface (vendor class, one bulk OUT endpoint; full and high
// speed) and its string to ep0, then serves the GUD vendor control requests
// that arrive as FunctionFS SETUP events and the bulk OUT frames with the
// request-level GUD device of host_sim/devsim/gud_sim (the one protocol
// implementation the in-process tests use too): IN requests are answered from
// GudSim::control_in, OUT data is read and passed to GudSim::control_out,
// unknown or refused requests stall. A second thread reads exactly the bytes
// the pending SET_BUFFER announced from the bulk endpoint. When a buffer that
// reaches the last row completes, the assembled frame goes to <frame-file>
// (and the number of completed buffers to <frame-file>.count) and the console
// gets "FIXEL-GUD-FRAME <buffers> <bytes> <fnv1a64>".
// A fault (ffs_gadget.hpp) is made through the stack: e.g. with unbind=<n>
// and the gadget's configfs UDC file the device unbinds itself from the UDC
// (the USB cable pulled, as the host sees it) once n bulk bytes arrived, in
// the middle of a bulk transfer; halt, stop, stall-request, no-bulk-out and
// interrupt-out as ffs_gadget.hpp says.
//   usage: fixel-ffs-gud-device <functionfs-mount> <frame-file> <ready-file>
//                               [<fault> <gadget-UDC-file>]
#include <linux/usb/ch9.h>
#include <linux/usb/functionfs.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "devsim/gud_sim.hpp"
#include "gud/gud_protocol.hpp"
#include "show/ffs_gadget.hpp"
#include "usb/vm/frame_hash.hpp"

using namespace fixel;

namespace {

constexpr uint16_t kWidth = 800, kHeight = 600;  // fb_scene's size: the host renders that scene
constexpr uint32_t kMaxBuffer = 64000;           // 40 lines of RGB565: several SET_BUFFERs a frame
constexpr const char* kTag = "FIXEL-GUD-DEV";

class Device {
 public:
  Device(int ep0, int ep1, std::string frame_file, ffs::Fault fault)
      : ep0_(ep0), ep1_(ep1), frame_file_(std::move(frame_file)), sim_(config()), fault_(std::move(fault)) {}

  static devsim::GudSimConfig config() {
    devsim::GudSimConfig c;
    c.width = kWidth;
    c.height = kHeight;
    c.formats = {gud::FORMAT_RGB565, gud::FORMAT_XRGB8888};
    c.flags = gud::FLAG_STATUS_ON_SET;
    c.max_buffer_size = kMaxBuffer;
    return c;
  }

  void serve_ep0() {
    ffs::serve_events(ep0_, kTag, [this](const usb_functionfs_event& e) { event(e); });
  }

  void serve_bulk() {
    std::vector<uint8_t> buf(16384);
    for (;;) {
      while (stopped_) std::this_thread::sleep_for(std::chrono::seconds(60));  // the host's transfers time out
      size_t want = 0;
      {
        std::unique_lock<std::mutex> l(mu_);
        cv_.wait(l, [&] { return sim_.bulk_expected() > 0; });
        want = std::min(sim_.bulk_expected(), buf.size());
      }
      const ssize_t n = ::read(ep1_, buf.data(), want);
      if (n < 0) {
        std::printf("FIXEL-GUD-DEV-EVENT bulk read: %s\n", std::strerror(errno));
        std::fflush(stdout);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
      std::lock_guard<std::mutex> l(mu_);
      bytes_ += static_cast<uint64_t>(n);
      if (ffs::bulk_fault(fault_, bytes_, ep1_, kTag, std::to_string(sim_.bulk_expected() - static_cast<size_t>(n)) +
                          " of the buffer still to come"))
        stopped_ = true;
      sim_.bulk_out(buf.data(), static_cast<size_t>(n));
      if (sim_.bulk_expected() == 0) {
        if (last_.y + last_.height == kHeight) frame_done();
        cv_.notify_all();
      }
    }
  }

 private:
  void event(const usb_functionfs_event& e) {
    switch (e.type) {
      case FUNCTIONFS_SETUP: setup(e.u.setup); break;
      case FUNCTIONFS_ENABLE: note("ENABLE"); break;
      case FUNCTIONFS_DISABLE: note("DISABLE"); break;
      case FUNCTIONFS_BIND: note("BIND"); break;
      case FUNCTIONFS_UNBIND: note("UNBIND"); break;
      default: break;
    }
  }
  static void note(const char* what) { ffs::note(kTag, what); }
  void stall(bool in) {
    ffs::stall(ep0_, in);
    ++stalls_;
  }
  void setup(const usb_ctrlrequest& r) {
    const bool in = (r.bRequestType & USB_DIR_IN) != 0;
    const uint16_t len = le16toh(r.wLength), value = le16toh(r.wValue);
    if ((r.bRequestType & USB_TYPE_MASK) != USB_TYPE_VENDOR) return stall(in);
    if (fault_.kind == ffs::Fault::stall_request && r.bRequest == fault_.at) return stall(in);
    std::vector<uint8_t> data(len);
    if (in) {
      int n;
      {
        std::lock_guard<std::mutex> l(mu_);
        n = sim_.control_in(r.bRequest, value, data.data(), len);
      }
      if (n < 0) return stall(true);
      if (::write(ep0_, data.data(), static_cast<size_t>(n)) < 0) std::printf("FIXEL-GUD-DEV-EVENT ep0 write: %s\n", std::strerror(errno));
      return;
    }
    if (r.bRequest < gud::REQ_SET_BUFFER || r.bRequest > gud::REQ_SET_DISPLAY_ENABLE) return stall(false);
    if (::read(ep0_, data.data(), len) != static_cast<ssize_t>(len)) {
      std::printf("FIXEL-GUD-DEV-EVENT ep0 data read: %s\n", std::strerror(errno));
      return;
    }
    std::unique_lock<std::mutex> l(mu_);
    if (r.bRequest == gud::REQ_SET_BUFFER) {
      // The host's bulk transfer may be complete on the wire before the bulk
      // thread took it: let it finish the previous buffer first.
      cv_.wait_for(l, std::chrono::seconds(2), [&] { return sim_.bulk_expected() == 0; });
      gud::decode(data.data(), data.size(), last_);
    }
    sim_.control_out(r.bRequest, value, data.data(), len);
    if (sim_.bulk_expected() > 0) cv_.notify_all();
  }
  void frame_done() {
    const auto& f = sim_.frame();
    ++frames_;
    const std::string count = std::to_string(sim_.buffers_completed()) + "\n";
    if (!ffs::write_file(frame_file_, f.data(), f.size()) ||
        !ffs::write_file(frame_file_ + ".count", count.data(), count.size()))
      std::printf("FIXEL-GUD-DEV-ERROR cannot write %s\n", frame_file_.c_str());
    std::printf("FIXEL-GUD-FRAME %llu %llu %016llx errors %zu%s%s\n",
                static_cast<unsigned long long>(sim_.buffers_completed()), static_cast<unsigned long long>(bytes_),
                static_cast<unsigned long long>(boards::vm::fnv1a64(f.data(), f.size())), sim_.errors().size(),
                sim_.errors().empty() ? "" : ": ", sim_.errors().empty() ? "" : sim_.errors().front().c_str());
    std::fflush(stdout);
  }

  int ep0_, ep1_;
  std::string frame_file_;
  std::mutex mu_;
  std::condition_variable cv_;
  devsim::GudSim sim_;
  gud::SetBuffer last_;
  ffs::Fault fault_;
  uint64_t bytes_ = 0, frames_ = 0, stalls_ = 0;
  bool stopped_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  ffs::Fault fault;
  if (!ffs::parse_args(argc, argv, kTag, "fixel-ffs-gud-device", "frame-file", &fault)) return 2;
  const auto eps = ffs::endpoints_for(fault, false);
  int ep0 = -1;
  std::vector<int> fds;
  if (!ffs::open_function(argv[1], ffs::descriptors(eps, 0), ffs::strings("fixel GUD"), eps.size(), kTag, &ep0, &fds))
    return 1;
  Device dev(ep0, fds.empty() ? -1 : fds[0], argv[2], fault);
  if (!fds.empty()) std::thread([&] { dev.serve_bulk(); }).detach();
  if (!ffs::announce_ready(argv[3], kTag)) return 1;
  dev.serve_ep0();
  return 1;
}
