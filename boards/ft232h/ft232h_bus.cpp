#include "ft232h/ft232h_bus.hpp"

#include <cstdio>

#include "ft232h/mpsse.hpp"

namespace fixel::boards {

using display::BusStatus;

Ft232hBus::Ft232hBus(UsbOpener& opener, Clock& clock, Ft232hConfig cfg)
    : opener_(opener), clock_(clock), cfg_(std::move(cfg)) {
  buf_.reserve(cfg_.batch_bytes + mpsse::kMaxBytesPerCommand + 16);
}

uint32_t Ft232hBus::actual_hz() const { return mpsse::sck_hz(mpsse::divisor_for(cfg_.hz)); }

void Ft232hBus::fail(BusStatus s, const std::string& why) {
  if (status_ == BusStatus::ok) {
    status_ = s;
    error_text_ = why;
  }
  buf_.clear();
  open_cmd_ = SIZE_MAX;
  needs_resync_ = true;
}

bool Ft232hBus::send(const uint8_t* p, size_t n) {
  // A bulk OUT either completes or fails; a short one is retried for the rest
  // (the device took the first part), giving up when no progress is made.
  int stalls = 0;
  while (n > 0) {
    int done = 0;
    const int rc = port_->bulk_out(ep_out_, p, static_cast<int>(n), &done, cfg_.timeout_ms);
    counts_.usb_bytes += static_cast<uint64_t>(done > 0 ? done : 0);
    ++counts_.bulk_writes;
    if (rc != kUsbOk) {
      fail(usb_error_status(rc), std::string("FT232H bulk write: ") + usb_error_name(rc));
      return false;
    }
    if (done <= 0 && ++stalls >= 3) {
      fail(BusStatus::short_write, "FT232H bulk write: device accepts no data");
      return false;
    }
    p += done;
    n -= static_cast<size_t>(done);
  }
  return true;
}

bool Ft232hBus::setup_mpsse() {
  const uint8_t vo = kUsbTypeVendor | kUsbRecipDevice;
  const uint16_t idx = static_cast<uint16_t>(cfg_.usb.interface + 1);
  auto ctl = [&](uint8_t req, uint16_t value, const char* what) {
    const int rc = port_->control(vo, req, value, idx, nullptr, 0, cfg_.timeout_ms);
    if (rc < 0) fail(usb_error_status(rc), std::string("FT232H ") + what + ": " + usb_error_name(rc));
    return rc >= 0;
  };
  if (!ctl(mpsse::SIO_RESET, 0, "reset") || !ctl(mpsse::SIO_SET_LATENCY_TIMER, 1, "latency timer") ||
      !ctl(mpsse::SIO_SET_BITMODE, mpsse::BITMODE_RESET, "bitmode reset") ||
      !ctl(mpsse::SIO_SET_BITMODE, mpsse::BITMODE_MPSSE, "MPSSE mode") ||
      !ctl(mpsse::SIO_RESET, 1, "purge RX") || !ctl(mpsse::SIO_RESET, 2, "purge TX")) {
    return false;
  }
  // Sync: an invalid opcode must come back as 0xFA 0xAA (AN_135 section 5.3).
  const uint8_t bad = mpsse::BAD_COMMAND;
  if (!send(&bad, 1)) return false;
  // A whole high-speed packet (512 bytes): a smaller buffer overflows when the chip has
  // more queued than fits, and libusb then fails the read instead of truncating it.
  uint8_t in[512];
  bool synced = false;
  for (int tries = 0; tries < 8 && !synced; ++tries) {
    int got = 0;
    const int rc = port_->bulk_in(ep_in_, in, sizeof in, &got, cfg_.timeout_ms);
    if (rc != kUsbOk && rc != kUsbTimeout) {
      fail(usb_error_status(rc), std::string("FT232H sync read: ") + usb_error_name(rc));
      return false;
    }
    // Every packet starts with two modem status bytes.
    for (int i = 2; i + 1 < got; ++i) {
      if (in[i] == mpsse::BAD_COMMAND_REPLY && in[i + 1] == mpsse::BAD_COMMAND) synced = true;
    }
  }
  if (!synced) {
    fail(BusStatus::protocol, "FT232H did not answer the MPSSE sync (not an MPSSE device?)");
    return false;
  }
  const uint16_t div = mpsse::divisor_for(cfg_.hz);
  // Outputs: SCK, MOSI, CS, D/C, reset, backlight. CS idles high until set up, SCK low (mode 0).
  value_ = static_cast<uint16_t>(1u << mpsse::kPinCs);
  dir_ = static_cast<uint16_t>((1u << mpsse::kPinSck) | (1u << mpsse::kPinMosi) | (1u << mpsse::kPinCs));
  for (int pin : {cfg_.dc_pin, cfg_.reset_pin, cfg_.backlight_pin}) {
    if (pin >= 0) dir_ = static_cast<uint16_t>(dir_ | (1u << pin));
  }
  if (cfg_.reset_pin >= 0) value_ = static_cast<uint16_t>(value_ | (1u << cfg_.reset_pin));  // not in reset
  const uint8_t cfg[] = {mpsse::DIV5_OFF, mpsse::ADAPTIVE_OFF, mpsse::THREE_PHASE_OFF, mpsse::LOOPBACK_OFF,
                         mpsse::SET_DIVISOR, static_cast<uint8_t>(div & 0xFF), static_cast<uint8_t>(div >> 8)};
  buf_.assign(cfg, cfg + sizeof cfg);
  emit_gpio(false);
  emit_gpio(true);
  // CS low for the session: the panel sees one long transaction, D/C toggling inside it.
  value_ = static_cast<uint16_t>(value_ & ~(1u << mpsse::kPinCs));
  emit_gpio(false);
  if (!send(buf_.data(), buf_.size())) return false;
  buf_.clear();
  open_cmd_ = SIZE_MAX;
  needs_resync_ = false;
  ++counts_.resyncs;
  return true;
}

BusStatus Ft232hBus::open() {
  int err = kUsbOk;
  port_ = opener_.open(cfg_.usb, &err);
  status_ = BusStatus::ok;
  error_text_.clear();
  if (!port_) {
    status_ = usb_error_status(err);
    char id[32];
    std::snprintf(id, sizeof id, "%04x:%04x", cfg_.usb.vid, cfg_.usb.pid);
    error_text_ = std::string("FT232H ") + id + (cfg_.usb.serial.empty() ? "" : " serial " + cfg_.usb.serial) +
                  ": " + usb_error_name(err);
    return status_;
  }
  // A real FT232H has 0x81 and 0x02; a port that reads the descriptor may say otherwise.
  const UsbEndpoints eps = port_->endpoints();
  const std::string no_bulk = usb_missing_bulk(eps, true, true);
  if (!no_bulk.empty()) {
    status_ = BusStatus::protocol;
    error_text_ = "FT232H: " + no_bulk;
    return status_;
  }
  ep_out_ = eps.known ? eps.bulk_out : mpsse::kEpOut;
  ep_in_ = eps.known ? eps.bulk_in : mpsse::kEpIn;
  setup_mpsse();
  return status_;
}

void Ft232hBus::clear_status() {
  if (status_ == BusStatus::ok && !needs_resync_) return;
  const bool gone = status_ == BusStatus::disconnected || status_ == BusStatus::absent || !port_;
  status_ = BusStatus::ok;
  error_text_.clear();
  if (gone) {
    port_.reset();
    if (open() == BusStatus::ok) {
      ++counts_.reconnects;
      reconnected_ = true;
    }
    return;
  }
  setup_mpsse();
}

void Ft232hBus::emit_gpio(bool high_byte) {
  const uint8_t op = high_byte ? mpsse::SET_HIGH_BYTE : mpsse::SET_LOW_BYTE;
  const uint8_t v = static_cast<uint8_t>(high_byte ? value_ >> 8 : value_ & 0xFF);
  const uint8_t d = static_cast<uint8_t>(high_byte ? dir_ >> 8 : dir_ & 0xFF);
  buf_.push_back(op);
  buf_.push_back(v);
  buf_.push_back(d);
  open_cmd_ = SIZE_MAX;
}

void Ft232hBus::set_pin(int pin, bool level) {
  if (pin < 0) return;
  const uint16_t bit = static_cast<uint16_t>(1u << pin);
  const uint16_t nv = static_cast<uint16_t>(level ? (value_ | bit) : (value_ & ~bit));
  if (nv == value_) return;
  value_ = nv;
  emit_gpio(pin >= 8);
}

void Ft232hBus::write(display::Dc dc, display::Rate, const uint8_t* p, size_t n) {
  if (status_ != BusStatus::ok || n == 0) return;
  set_pin(cfg_.dc_pin, dc == display::Dc::data);
  counts_.spi_bytes += n;
  while (n > 0) {
    if (open_cmd_ == SIZE_MAX) {
      open_cmd_ = buf_.size();
      buf_.push_back(mpsse::BYTES_OUT_FALLING_MSB);
      buf_.push_back(0);
      buf_.push_back(0);
    }
    const size_t have = buf_.size() - open_cmd_ - 3;  // bytes already in the open command
    size_t k = mpsse::kMaxBytesPerCommand - have;
    if (k > n) k = n;
    buf_.insert(buf_.end(), p, p + k);
    const size_t len = have + k - 1;  // the field holds n - 1
    buf_[open_cmd_ + 1] = static_cast<uint8_t>(len & 0xFF);
    buf_[open_cmd_ + 2] = static_cast<uint8_t>(len >> 8);
    p += k;
    n -= k;
    if (have + k == mpsse::kMaxBytesPerCommand) open_cmd_ = SIZE_MAX;
    if (buf_.size() >= cfg_.batch_bytes) flush();
    if (status_ != BusStatus::ok) return;
  }
}

void Ft232hBus::set_reset(bool asserted) {
  if (status_ != BusStatus::ok) return;
  set_pin(cfg_.reset_pin, !asserted);
}

void Ft232hBus::set_backlight(bool on) {
  if (status_ != BusStatus::ok) return;
  set_pin(cfg_.backlight_pin, on);
}

void Ft232hBus::delay_us(uint32_t us) {
  flush();  // the delay is between what was queued and what follows
  clock_.sleep_us(us);
}

void Ft232hBus::flush() {
  if (status_ != BusStatus::ok || buf_.empty()) return;
  if (send(buf_.data(), buf_.size())) buf_.clear();
  open_cmd_ = SIZE_MAX;
}

}  // namespace fixel::boards
