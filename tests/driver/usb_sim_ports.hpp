// Test adapters: device simulators behind the USB seam (UsbPort/UsbOpener),
// so the FT232H and GUD transports run unchanged against them.
#pragma once
#include <functional>
#include <memory>

#include "devsim/ft232h_sim.hpp"
#include "devsim/gud_sim.hpp"
#include "gud/gud_display.hpp"
#include "usb/fault_port.hpp"
#include "usb/usb_port.hpp"

namespace fixel::testing {

class Ft232hSimPort final : public boards::UsbPort {
 public:
  explicit Ft232hSimPort(devsim::Ft232hSim& sim) : sim_(sim) {}
  int control(uint8_t rt, uint8_t req, uint16_t value, uint16_t index, uint8_t*, uint16_t, unsigned) override {
    if (rt & boards::kUsbDirIn) return boards::kUsbPipe;
    return sim_.control_out(req, value, index) < 0 ? boards::kUsbPipe : 0;
  }
  int bulk_out(uint8_t ep, const uint8_t* d, int len, int* t, unsigned) override {
    if (ep != 0x02) return boards::kUsbPipe;
    sim_.bulk_out(d, static_cast<size_t>(len));
    *t = len;
    return boards::kUsbOk;
  }
  int bulk_in(uint8_t ep, uint8_t* d, int len, int* t, unsigned) override {
    if (ep != 0x81) return boards::kUsbPipe;
    *t = static_cast<int>(sim_.bulk_in(d, static_cast<size_t>(len)));
    return boards::kUsbOk;
  }

 private:
  devsim::Ft232hSim& sim_;
};

class GudSimPort final : public boards::UsbPort {
 public:
  explicit GudSimPort(devsim::GudSim& sim) : sim_(sim) {}
  int control(uint8_t rt, uint8_t req, uint16_t value, uint16_t, uint8_t* d, uint16_t len, unsigned) override {
    const int rc = (rt & boards::kUsbDirIn) ? sim_.control_in(req, value, d, len) : sim_.control_out(req, value, d, len);
    return rc == -4 ? boards::kUsbNoDevice : rc < 0 ? boards::kUsbPipe : rc;
  }
  int bulk_out(uint8_t ep, const uint8_t* d, int len, int* t, unsigned) override {
    if (ep != 0x01) return boards::kUsbPipe;
    const int rc = sim_.bulk_out(d, static_cast<size_t>(len));
    *t = rc < 0 ? 0 : rc;
    return rc == -4 ? boards::kUsbNoDevice : boards::kUsbOk;
  }
  int bulk_in(uint8_t, uint8_t*, int, int* t, unsigned) override { *t = 0; return boards::kUsbPipe; }

 private:
  devsim::GudSim& sim_;
};

// Opens `inner` wrapped in a FaultPort; can refuse with a chosen error.
class SimOpener final : public boards::UsbOpener {
 public:
  explicit SimOpener(boards::UsbPort& inner) : inner_(inner) {}
  std::unique_ptr<boards::UsbPort> open(const boards::UsbMatch&, int* err) override {
    ++opens;
    if (refuse != boards::kUsbOk) { *err = refuse; return nullptr; }
    *err = boards::kUsbOk;
    auto p = std::make_unique<Holder>(inner_);
    last = &p->fault;
    if (on_open) on_open();
    return p;
  }
  int refuse = boards::kUsbOk;
  int opens = 0;
  boards::FaultPort* last = nullptr;  // the fault wrapper of the latest port
  std::function<void()> on_open;

 private:
  struct Holder final : boards::UsbPort {
    explicit Holder(boards::UsbPort& in) : fault(in) {}
    int control(uint8_t a, uint8_t b, uint16_t c, uint16_t d, uint8_t* e, uint16_t f, unsigned g) override { return fault.control(a, b, c, d, e, f, g); }
    int bulk_out(uint8_t a, const uint8_t* b, int c, int* d, unsigned e) override { return fault.bulk_out(a, b, c, d, e); }
    int bulk_in(uint8_t a, uint8_t* b, int c, int* d, unsigned e) override { return fault.bulk_in(a, b, c, d, e); }
    boards::FaultPort fault;
  };
  boards::UsbPort& inner_;
};

// A GUD display on the request-level device simulator (the GUD tests' common rig).
struct GudRig {
  devsim::GudSim sim;
  GudSimPort port;
  SimOpener opener;
  boards::GudDisplay display;
  explicit GudRig(devsim::GudSimConfig c = {}, boards::GudConfig g = {})
      : sim(std::move(c)), port(sim), opener(port), display(opener, g) {}
};

}  // namespace fixel::testing
