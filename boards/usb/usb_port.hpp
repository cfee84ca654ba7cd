// boards/usb/usb_port.hpp - the thin seam between USB protocol logic and libusb.
//
// Owns: UsbPort (one opened, claimed interface: control and bulk transfers,
// each with a timeout), UsbOpener (find by VID:PID[+serial], detach the kernel
// driver, claim), the error codes (libusb's values, so the real port passes
// them through) and their mapping to display::BusStatus. Protocol code (FT232H
// MPSSE, GUD) sees only this interface, so it runs unchanged against libusb,
// a device simulator, or a fault-injecting wrapper (fault_port.hpp).
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "fixel/display/bus.hpp"

namespace fixel::boards {

enum UsbError : int {
  kUsbOk = 0,
  kUsbIo = -1,
  kUsbInvalidParam = -2,
  kUsbAccess = -3,
  kUsbNoDevice = -4,
  kUsbNotFound = -5,
  kUsbBusy = -6,
  kUsbTimeout = -7,
  kUsbOverflow = -8,
  kUsbPipe = -9,
};
const char* usb_error_name(int e);
display::BusStatus usb_error_status(int e);

// bmRequestType helpers (USB 2.0 9.3).
constexpr uint8_t kUsbDirIn = 0x80;
constexpr uint8_t kUsbTypeVendor = 0x40;
constexpr uint8_t kUsbRecipDevice = 0x00;
constexpr uint8_t kUsbRecipInterface = 0x01;

// Alternate setting 0 of the claimed interface, as its descriptor lists it.
struct UsbEndpoints {
  bool known = false;                 // false: a simulator (no descriptor)
  uint8_t bulk_out = 0, bulk_in = 0;  // the first bulk endpoint each way, 0 = none
  std::string summary;                // every endpoint, e.g. "0x81 bulk IN, 0x02 interrupt OUT"
};
// Empty when the endpoints are not known or include a bulk endpoint in each
// direction asked for; else what is missing and what the interface has.
std::string usb_missing_bulk(const UsbEndpoints& e, bool need_in, bool need_out);

class UsbPort {
 public:
  virtual ~UsbPort() = default;
  // Returns bytes transferred (>= 0) or a UsbError.
  virtual int control(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                      uint8_t* data, uint16_t length, unsigned timeout_ms) = 0;
  // Returns kUsbOk or a UsbError; *transferred is set in both cases (a timeout
  // may still have moved some bytes).
  virtual int bulk_out(uint8_t endpoint, const uint8_t* data, int length, int* transferred,
                       unsigned timeout_ms) = 0;
  virtual int bulk_in(uint8_t endpoint, uint8_t* data, int length, int* transferred,
                      unsigned timeout_ms) = 0;
  virtual uint16_t interface_number() const { return 0; }
  // The claimed interface's endpoints as its descriptor gives them; not known
  // for simulators, and protocols then use their default endpoints. A
  // gadget's endpoint numbers are the UDC's choice (dummy_hcd: 0x81, 0x02).
  virtual UsbEndpoints endpoints() const { return {}; }
  // The first bulk OUT endpoint, 0 when not known.
  uint8_t bulk_out_endpoint() const { return endpoints().bulk_out; }
};

struct UsbMatch {
  uint16_t vid = 0, pid = 0;
  std::string serial;  // empty: any
  int interface = 0;
};

class UsbOpener {
 public:
  virtual ~UsbOpener() = default;
  // nullptr on failure, with *error set (kUsbNotFound, kUsbAccess, kUsbBusy...).
  virtual std::unique_ptr<UsbPort> open(const UsbMatch& m, int* error) = 0;
};

#if defined(FIXEL_WITH_LIBUSB)
// The real thing: libusb-1.0. Detaches a bound kernel driver (ftdi_sio,
// gud) before claiming, re-attaches it on close.
std::unique_ptr<UsbOpener> make_libusb_opener();
#endif

}  // namespace fixel::boards
