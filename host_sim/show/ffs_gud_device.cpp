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
// The fault: with <unbind-at-byte> and the gadget's configfs UDC file, the
// device unbinds itself from the UDC (the USB cable pulled, as the host sees
// it) once that many bulk bytes arrived, in the middle of a bulk transfer.
//   usage: fixel-ffs-gud-device <functionfs-mount> <frame-file> <ready-file>
//                               [<unbind-at-byte> <gadget-UDC-file>]
#include <fcntl.h>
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
#include "usb/vm/frame_hash.hpp"

using namespace fixel;

namespace {

constexpr uint16_t kWidth = 800, kHeight = 600;  // fb_scene's size: the host renders that scene
constexpr uint32_t kMaxBuffer = 64000;           // 40 lines of RGB565: several SET_BUFFERs a frame

void le16(std::vector<uint8_t>& v, uint16_t x) { v.push_back(uint8_t(x)); v.push_back(uint8_t(x >> 8)); }
void le32(std::vector<uint8_t>& v, uint32_t x) { for (int i = 0; i < 4; ++i) v.push_back(uint8_t(x >> (8 * i))); }
void patch32(std::vector<uint8_t>& v, size_t at, uint32_t x) { for (int i = 0; i < 4; ++i) v[at + i] = uint8_t(x >> (8 * i)); }

// FunctionFS descriptors, v2 layout: one vendor-class interface, one bulk OUT
// endpoint (the UDC chooses its number), at full (64) and high (512) speed.
std::vector<uint8_t> descriptors() {
  std::vector<uint8_t> d;
  le32(d, FUNCTIONFS_DESCRIPTORS_MAGIC_V2);
  le32(d, 0);  // length, patched below
  le32(d, FUNCTIONFS_HAS_FS_DESC | FUNCTIONFS_HAS_HS_DESC);
  le32(d, 2);
  le32(d, 2);
  for (uint16_t max_packet : {uint16_t{64}, uint16_t{512}}) {
    for (uint8_t b : {uint8_t{9}, uint8_t{USB_DT_INTERFACE}, uint8_t{0}, uint8_t{0}, uint8_t{1},
                      uint8_t{USB_CLASS_VENDOR_SPEC}, uint8_t{0}, uint8_t{0}, uint8_t{1}})
      d.push_back(b);
    for (uint8_t b : {uint8_t{7}, uint8_t{USB_DT_ENDPOINT}, uint8_t{1 | USB_DIR_OUT}, uint8_t{USB_ENDPOINT_XFER_BULK}})
      d.push_back(b);
    le16(d, max_packet);
    d.push_back(0);
  }
  patch32(d, 4, static_cast<uint32_t>(d.size()));
  return d;
}
std::vector<uint8_t> strings() {
  std::vector<uint8_t> s;
  le32(s, FUNCTIONFS_STRINGS_MAGIC);
  le32(s, 0);
  le32(s, 1);  // strings per language
  le32(s, 1);  // languages
  le16(s, 0x0409);
  for (char c : std::string("fixel GUD")) s.push_back(static_cast<uint8_t>(c));
  s.push_back(0);
  patch32(s, 4, static_cast<uint32_t>(s.size()));
  return s;
}

bool write_all(int fd, const std::vector<uint8_t>& v) {
  return ::write(fd, v.data(), v.size()) == static_cast<ssize_t>(v.size());
}
bool write_file(const std::string& path, const void* p, size_t n) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(p, 1, n, f) == n;
  return std::fclose(f) == 0 && ok && std::rename(tmp.c_str(), path.c_str()) == 0;
}

// configfs attributes are written in place (no rename).
void write_file_in_place(const std::string& path, const std::string& text) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f || std::fputs(text.c_str(), f) < 0 || std::fclose(f) != 0)
    std::printf("FIXEL-GUD-DEV-ERROR cannot write %s: %s\n", path.c_str(), std::strerror(errno));
}

class Device {
 public:
  Device(int ep0, int ep1, std::string frame_file)
      : ep0_(ep0), ep1_(ep1), frame_file_(std::move(frame_file)), sim_(config()) {}
  void unbind_at(uint64_t bytes, std::string udc_file) { unbind_at_ = bytes; udc_file_ = std::move(udc_file); }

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
    usb_functionfs_event ev[4];
    for (;;) {
      const ssize_t n = ::read(ep0_, ev, sizeof ev);
      if (n < 0) {
        if (errno == EINTR) continue;
        std::printf("FIXEL-GUD-DEV-ERROR ep0 read: %s\n", std::strerror(errno));
        return;
      }
      for (size_t i = 0; i < static_cast<size_t>(n) / sizeof ev[0]; ++i) event(ev[i]);
    }
  }

  void serve_bulk() {
    std::vector<uint8_t> buf(16384);
    for (;;) {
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
      if (unbind_at_ != 0 && bytes_ >= unbind_at_) {
        unbind_at_ = 0;
        std::printf("FIXEL-GUD-DEV-UNBIND at %llu bulk bytes, %zu of the buffer still to come\n",
                    static_cast<unsigned long long>(bytes_), sim_.bulk_expected() - static_cast<size_t>(n));
        std::fflush(stdout);
        std::thread([f = udc_file_] { write_file_in_place(f, "\n"); }).detach();
      }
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
  void note(const char* what) {
    std::printf("FIXEL-GUD-DEV-EVENT %s\n", what);
    std::fflush(stdout);
  }
  // FunctionFS stalls a request when ep0 is used in the direction opposite to its data stage.
  void stall(bool in) {
    uint8_t b = 0;
    if (in) {
      (void)!::read(ep0_, &b, 0);
    } else {
      (void)!::write(ep0_, &b, 0);
    }
    ++stalls_;
  }
  void setup(const usb_ctrlrequest& r) {
    const bool in = (r.bRequestType & USB_DIR_IN) != 0;
    const uint16_t len = le16toh(r.wLength), value = le16toh(r.wValue);
    if ((r.bRequestType & USB_TYPE_MASK) != USB_TYPE_VENDOR) return stall(in);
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
    if (!write_file(frame_file_, f.data(), f.size()) || !write_file(frame_file_ + ".count", count.data(), count.size()))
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
  uint64_t bytes_ = 0, frames_ = 0, stalls_ = 0, unbind_at_ = 0;
  std::string udc_file_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 6) {
    std::printf("FIXEL-GUD-DEV-ERROR usage: fixel-ffs-gud-device <functionfs-mount> <frame-file> <ready-file> "
                "[<unbind-at-byte> <gadget-UDC-file>]\n");
    return 2;
  }
  const std::string ffs = argv[1];
  const int ep0 = ::open((ffs + "/ep0").c_str(), O_RDWR);
  if (ep0 < 0) { std::printf("FIXEL-GUD-DEV-ERROR open %s/ep0: %s\n", ffs.c_str(), std::strerror(errno)); return 1; }
  if (!write_all(ep0, descriptors())) { std::printf("FIXEL-GUD-DEV-ERROR descriptors refused: %s\n", std::strerror(errno)); return 1; }
  if (!write_all(ep0, strings())) { std::printf("FIXEL-GUD-DEV-ERROR strings refused: %s\n", std::strerror(errno)); return 1; }
  const int ep1 = ::open((ffs + "/ep1").c_str(), O_RDONLY);
  if (ep1 < 0) { std::printf("FIXEL-GUD-DEV-ERROR open %s/ep1: %s\n", ffs.c_str(), std::strerror(errno)); return 1; }
  Device dev(ep0, ep1, argv[2]);
  if (argc == 6) dev.unbind_at(std::strtoull(argv[4], nullptr, 10), argv[5]);
  std::thread bulk([&] { dev.serve_bulk(); });
  bulk.detach();
  if (!write_file(argv[3], "1\n", 2)) { std::printf("FIXEL-GUD-DEV-ERROR cannot write %s\n", argv[3]); return 1; }
  std::printf("FIXEL-GUD-DEV-READY\n");
  std::fflush(stdout);
  dev.serve_ep0();
  return 1;
}
