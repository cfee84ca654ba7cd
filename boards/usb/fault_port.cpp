#include "usb/fault_port.hpp"

namespace fixel::boards {

int FaultPort::control(uint8_t rt, uint8_t req, uint16_t value, uint16_t index, uint8_t* data, uint16_t len,
                       unsigned timeout_ms) {
  if (gone_) return kUsbNoDevice;
  return inner_.control(rt, req, value, index, data, len, timeout_ms);
}

int FaultPort::bulk_out(uint8_t ep, const uint8_t* data, int len, int* transferred, unsigned timeout_ms) {
  *transferred = 0;
  if (gone_) return kUsbNoDevice;
  ++bulk_outs_;
  if (fault_ != UsbFault::none && countdown_-- == 0) {
    const UsbFault f = fault_;
    if (f != UsbFault::disconnect) fault_ = UsbFault::none;
    switch (f) {
      case UsbFault::disconnect: {
        // Half of this transfer reaches the device, then the cable is pulled.
        int t = 0;
        inner_.bulk_out(ep, data, len / 2, &t, timeout_ms);
        *transferred = t;
        gone_ = true;
        return kUsbNoDevice;
      }
      case UsbFault::timeout: *transferred = 0; return kUsbTimeout;
      case UsbFault::short_write: {
        int t = 0;
        const int rc = inner_.bulk_out(ep, data, len > 1 ? len - 1 : 0, &t, timeout_ms);
        *transferred = t;
        return rc;  // "success" with fewer bytes than asked
      }
      case UsbFault::stall: return kUsbPipe;
      case UsbFault::none: break;
    }
  }
  return inner_.bulk_out(ep, data, len, transferred, timeout_ms);
}

int FaultPort::bulk_in(uint8_t ep, uint8_t* data, int len, int* transferred, unsigned timeout_ms) {
  *transferred = 0;
  if (gone_) return kUsbNoDevice;
  return inner_.bulk_in(ep, data, len, transferred, timeout_ms);
}

}  // namespace fixel::boards
