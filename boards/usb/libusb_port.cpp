// The libusb-1.0 implementation of the USB seam. Exercised against a real
// USB stack by driver.gud_dummy_hcd, driver.ft232h_dummy_hcd and
// driver.usb_faults_dummy_hcd (boards/usb/vm/: FunctionFS gadgets on
// dummy_hcd inside a Debian kernel under QEMU); the other tests use simulators.
#include <libusb-1.0/libusb.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <utility>

#include "usb/usb_port.hpp"

namespace fixel::boards {

namespace {

class LibusbPort final : public UsbPort {
 public:
  LibusbPort(libusb_context* ctx, libusb_device_handle* h, int iface, UsbEndpoints eps)
      : ctx_(ctx), h_(h), iface_(iface), eps_(std::move(eps)) {}
  ~LibusbPort() override {
    libusb_release_interface(h_, iface_);
    libusb_close(h_);  // auto-detach re-attaches the kernel driver
    libusb_exit(ctx_);
  }
  int control(uint8_t rt, uint8_t req, uint16_t value, uint16_t index, uint8_t* data, uint16_t len,
              unsigned timeout_ms) override {
    return gone_or(libusb_control_transfer(h_, rt, req, value, index, data, len, timeout_ms));
  }
  int bulk_out(uint8_t ep, const uint8_t* data, int len, int* transferred, unsigned timeout_ms) override {
    // libusb's signature is not const-correct; it does not write to OUT buffers.
    return cleared(ep, gone_or(libusb_bulk_transfer(h_, ep, const_cast<uint8_t*>(data), len, transferred, timeout_ms)));
  }
  int bulk_in(uint8_t ep, uint8_t* data, int len, int* transferred, unsigned timeout_ms) override {
    const uint8_t in = static_cast<uint8_t>(ep | LIBUSB_ENDPOINT_IN);
    return cleared(in, gone_or(libusb_bulk_transfer(h_, in, data, len, transferred, timeout_ms)));
  }
  uint16_t interface_number() const override { return static_cast<uint16_t>(iface_); }
  UsbEndpoints endpoints() const override { return eps_; }

 private:
  // A transfer in flight when the device goes away may end as an I/O error
  // rather than "no device" (seen on dummy_hcd: the URB is killed before
  // usbfs reports the disconnect). A standard GET_STATUS (a real transfer;
  // libusb answers GET_CONFIGURATION from sysfs) tells the two apart; it fails
  // too while the hub has not yet processed the disconnect, so it is retried
  // for up to 100 ms before the I/O error stands.
  int gone_or(int rc) {
    if (rc != LIBUSB_ERROR_IO && rc != LIBUSB_ERROR_PIPE) return rc;
    for (int i = 0; i < 10; ++i) {
      uint8_t st[2];
      const int probe = libusb_control_transfer(h_, LIBUSB_ENDPOINT_IN, LIBUSB_REQUEST_GET_STATUS, 0, 0, st, 2, 100);
      if (probe == LIBUSB_ERROR_NO_DEVICE) return LIBUSB_ERROR_NO_DEVICE;
      if (probe >= 0) return rc;  // still there: a real I/O error
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return rc;
  }
  // A halted bulk endpoint stays halted until the host clears it: the error
  // is reported, and the halt cleared so that the transport's recovery (a
  // resync, the next frame) can use the endpoint again.
  int cleared(uint8_t ep, int rc) {
    if (rc == LIBUSB_ERROR_PIPE) libusb_clear_halt(h_, ep);
    return rc;
  }
  libusb_context* ctx_;
  libusb_device_handle* h_;
  int iface_;
  UsbEndpoints eps_;
};

// The endpoints of `iface` (alternate setting 0) in the active configuration.
UsbEndpoints describe_endpoints(libusb_device_handle* h, int iface) {
  UsbEndpoints out;
  libusb_config_descriptor* cfg = nullptr;
  if (libusb_get_active_config_descriptor(libusb_get_device(h), &cfg) != 0) return out;
  out.known = true;
  static const char* const kType[] = {"control", "isochronous", "bulk", "interrupt"};
  for (int i = 0; i < cfg->bNumInterfaces; ++i) {
    if (cfg->interface[i].num_altsetting < 1) continue;
    const libusb_interface_descriptor& alt = cfg->interface[i].altsetting[0];
    if (alt.bInterfaceNumber != iface) continue;
    for (int e = 0; e < alt.bNumEndpoints; ++e) {
      const libusb_endpoint_descriptor& d = alt.endpoint[e];
      const bool in = (d.bEndpointAddress & LIBUSB_ENDPOINT_IN) != 0;
      const int type = d.bmAttributes & LIBUSB_TRANSFER_TYPE_MASK;
      uint8_t& first = in ? out.bulk_in : out.bulk_out;
      if (type == LIBUSB_TRANSFER_TYPE_BULK && first == 0) first = d.bEndpointAddress;
      char one[40];
      std::snprintf(one, sizeof one, "%s0x%02x %s %s", out.summary.empty() ? "" : ", ", d.bEndpointAddress,
                    kType[type], in ? "IN" : "OUT");
      out.summary += one;
    }
  }
  libusb_free_config_descriptor(cfg);
  return out;
}

class LibusbOpener final : public UsbOpener {
 public:
  std::unique_ptr<UsbPort> open(const UsbMatch& m, int* error) override {
    libusb_context* ctx = nullptr;
    int rc = libusb_init(&ctx);
    if (rc != 0) { *error = rc; return nullptr; }
    libusb_device** list = nullptr;
    const ssize_t n = libusb_get_device_list(ctx, &list);
    libusb_device_handle* found = nullptr;
    int last = kUsbNotFound;
    for (ssize_t i = 0; i < n && !found; ++i) {
      libusb_device_descriptor d;
      if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
      if (d.idVendor != m.vid || d.idProduct != m.pid) continue;
      libusb_device_handle* h = nullptr;
      rc = libusb_open(list[i], &h);
      if (rc != 0) { last = rc; continue; }
      if (!m.serial.empty()) {
        unsigned char s[128] = {};
        if (d.iSerialNumber == 0 ||
            libusb_get_string_descriptor_ascii(h, d.iSerialNumber, s, sizeof s - 1) < 0 ||
            m.serial != reinterpret_cast<const char*>(s)) {
          libusb_close(h);
          continue;
        }
      }
      found = h;
    }
    if (list) libusb_free_device_list(list, 1);
    if (!found) { libusb_exit(ctx); *error = last; return nullptr; }
    libusb_set_auto_detach_kernel_driver(found, 1);
    if (libusb_kernel_driver_active(found, m.interface) == 1) {
      rc = libusb_detach_kernel_driver(found, m.interface);
      if (rc != 0 && rc != LIBUSB_ERROR_NOT_SUPPORTED) { libusb_close(found); libusb_exit(ctx); *error = rc; return nullptr; }
    }
    rc = libusb_claim_interface(found, m.interface);
    if (rc != 0) { libusb_close(found); libusb_exit(ctx); *error = rc; return nullptr; }
    *error = kUsbOk;
    return std::make_unique<LibusbPort>(ctx, found, m.interface, describe_endpoints(found, m.interface));
  }
};

}  // namespace

std::unique_ptr<UsbOpener> make_libusb_opener() { return std::make_unique<LibusbOpener>(); }

}  // namespace fixel::boards
