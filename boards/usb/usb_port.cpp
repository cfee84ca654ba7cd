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
