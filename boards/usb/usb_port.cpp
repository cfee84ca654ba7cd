#include "usb/usb_port.hpp"

namespace fixel::boards {

const char* usb_error_name(int e) {
  switch (e) {
    case kUsbOk: return "ok";
    case kUsbIo: return "I/O error";
    case kUsbInvalidParam: return "invalid parameter";
    case kUsbAccess: return "access denied (insufficient permissions; check the udev rules)";
    case kUsbNoDevice: return "no such device (it may have been disconnected)";
    case kUsbNotFound: return "device not found";
    case kUsbBusy: return "resource busy (claimed by another program)";
    case kUsbTimeout: return "operation timed out";
    case kUsbOverflow: return "overflow";
    case kUsbPipe: return "pipe error (endpoint halted or request refused)";
    default: return "unknown USB error";
  }
}

std::string usb_missing_bulk(const UsbEndpoints& e, bool need_in, bool need_out) {
  if (!e.known) return "";
  const bool no_in = need_in && e.bulk_in == 0, no_out = need_out && e.bulk_out == 0;
  if (!no_in && !no_out) return "";
  return std::string("the interface has no bulk ") + (no_in && no_out ? "IN or OUT" : no_in ? "IN" : "OUT") +
         " endpoint (its endpoints: " + (e.summary.empty() ? "none" : e.summary) + ")";
}

display::BusStatus usb_error_status(int e) {
  using display::BusStatus;
  switch (e) {
    case kUsbOk: return BusStatus::ok;
    case kUsbAccess: return BusStatus::permission;
    case kUsbNotFound: return BusStatus::absent;
    case kUsbNoDevice: return BusStatus::disconnected;
    case kUsbTimeout: return BusStatus::timeout;
    case kUsbPipe: case kUsbOverflow: return BusStatus::protocol;
    default: return BusStatus::io;
  }
}

}  // namespace fixel::boards
