#include "spidev-gpiod/spidev_bus.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace fixel::boards {

using display::BusStatus;

size_t read_spidev_bufsiz(const std::string& path) {
  std::ifstream f(path);
  size_t v = 0;
  if (f >> v && v >= 64) return v;
  return 4096;
}

BusStatus errno_status(int err) {
  switch (err) {
    case 0: return BusStatus::ok;
    case ENOENT: case ENXIO: return BusStatus::absent;
    case EACCES: case EPERM: return BusStatus::permission;
    case ENODEV: case ESHUTDOWN: return BusStatus::disconnected;
    case ETIMEDOUT: return BusStatus::timeout;
    case EMSGSIZE: case EINVAL: return BusStatus::protocol;
    default: return BusStatus::io;
  }
}

SpidevBus::SpidevBus(SpiPort& spi, GpioPort& gpio, Clock& clock, SpidevConfig cfg)
    : spi_(spi), gpio_(gpio), clock_(clock), cfg_(std::move(cfg)) {
  if (cfg_.bufsiz < 64) cfg_.bufsiz = 64;
  if (cfg_.command_hz == 0 || cfg_.command_hz > cfg_.hz) cfg_.command_hz = cfg_.hz;
  buf_.reserve(cfg_.bufsiz);
}

void SpidevBus::fail_errno(int neg_errno, const char* what) {
  if (status_ == BusStatus::ok) {
    status_ = errno_status(-neg_errno);
    error_text_ = std::string(what) + ": " + std::strerror(-neg_errno);
  }
  buf_.clear();
}

BusStatus SpidevBus::configure() {
  const int rc = spi_.configure(cfg_.mode, cfg_.hz);
  if (rc < 0) fail_errno(rc, ("spidev configure " + cfg_.device).c_str());
  return status_;
}

void SpidevBus::clear_status() {
  status_ = BusStatus::ok;
  error_text_.clear();
  buf_.clear();
  dc_state_ = reset_state_ = bl_state_ = -1;  // drive every line again
}

void SpidevBus::set_line(int line, bool v, int* cache) {
  if (line < 0 || status_ != BusStatus::ok || *cache == static_cast<int>(v)) return;
  const int rc = gpio_.set(line, v);
  ++counts_.gpio_writes;
  if (rc < 0) {
    fail_errno(rc, "GPIO line write");
    return;
  }
  *cache = v;
}

void SpidevBus::flush() {
  if (status_ != BusStatus::ok || buf_.empty()) return;
  set_line(cfg_.dc_line, buf_dc_ == display::Dc::data, &dc_state_);
  if (status_ != BusStatus::ok) return;
  const uint32_t hz = buf_rate_ == display::Rate::control ? cfg_.command_hz : cfg_.hz;
  const int rc = spi_.transfer(buf_.data(), buf_.size(), hz);
  ++counts_.messages;
  if (buf_.size() > counts_.max_message) counts_.max_message = buf_.size();
  if (rc < 0) {
    fail_errno(rc, "SPI_IOC_MESSAGE");
    return;
  }
  counts_.bytes += static_cast<uint64_t>(rc);
  if (static_cast<size_t>(rc) != buf_.size()) {
    status_ = BusStatus::short_write;
    error_text_ = "SPI_IOC_MESSAGE moved " + std::to_string(rc) + " of " + std::to_string(buf_.size()) + " bytes";
  }
  buf_.clear();
}

void SpidevBus::write(display::Dc dc, display::Rate rate, const uint8_t* p, size_t n) {
  if (status_ != BusStatus::ok) return;
  if (!buf_.empty() && (dc != buf_dc_ || rate != buf_rate_)) flush();
  buf_dc_ = dc;
  buf_rate_ = rate;
  while (n > 0 && status_ == BusStatus::ok) {
    size_t k = cfg_.bufsiz - buf_.size();
    if (k > n) k = n;
    buf_.insert(buf_.end(), p, p + k);
    p += k;
    n -= k;
    if (buf_.size() == cfg_.bufsiz) flush();
  }
}

void SpidevBus::set_reset(bool asserted) {
  flush();
  set_line(cfg_.reset_line, !asserted, &reset_state_);  // RESX is active low
}

void SpidevBus::set_backlight(bool on) {
  flush();
  set_line(cfg_.backlight_line, on, &bl_state_);
}

void SpidevBus::delay_us(uint32_t us) {
  flush();
  clock_.sleep_us(us);
}

}  // namespace fixel::boards
