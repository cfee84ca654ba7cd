// boards/usb/fault_port.hpp - fault injection at the USB seam.
//
// Owns: FaultPort, a UsbPort wrapper that turns the Nth transfer (counting
// from when the fault is armed) into a disconnect, a timeout, a short write or
// a stall, and FaultOpener, whose open() can fail as absent or permission
// denied. Tests use them to prove that every transport turns each fault into a
// clear status and that the following frame is whole.
#pragma once
#include <memory>

#include "usb/usb_port.hpp"

namespace fixel::boards {

enum class UsbFault { none, disconnect, timeout, short_write, stall };

class FaultPort final : public UsbPort {
 public:
  explicit FaultPort(UsbPort& inner) : inner_(inner) {}
  // The fault hits the `after`-th bulk OUT from now (0 = the next one); a
  // disconnect stays until heal(), the others hit once.
  void arm(UsbFault f, int after_bulk_outs = 0) { fault_ = f; countdown_ = after_bulk_outs; }
  void heal() { fault_ = UsbFault::none; gone_ = false; }
  bool gone() const { return gone_; }
  int bulk_outs() const { return bulk_outs_; }

  int control(uint8_t rt, uint8_t req, uint16_t value, uint16_t index, uint8_t* data, uint16_t len,
              unsigned timeout_ms) override;
  int bulk_out(uint8_t ep, const uint8_t* data, int len, int* transferred, unsigned timeout_ms) override;
  int bulk_in(uint8_t ep, uint8_t* data, int len, int* transferred, unsigned timeout_ms) override;
  uint16_t interface_number() const override { return inner_.interface_number(); }
  UsbEndpoints endpoints() const override { return inner_.endpoints(); }

 private:
  UsbPort& inner_;
  UsbFault fault_ = UsbFault::none;
  int countdown_ = 0;
  bool gone_ = false;
  int bulk_outs_ = 0;
};

}  // namespace fixel::boards
