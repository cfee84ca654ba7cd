#include "devsim/spi_device.hpp"

namespace fixel::devsim {

void SimBus::write(display::Dc dc, display::Rate rate, const uint8_t* p, size_t n) {
  if (status_ != display::BusStatus::ok) return;
  if (counts_.total() + n > fail_at_) {
    const uint64_t room = fail_at_ > counts_.total() ? fail_at_ - counts_.total() : 0;
    if (room != 0) dev_.spi_bytes(dc == display::Dc::data, p, static_cast<size_t>(room), now_us_);
    counts_.pixel_bytes += room;
    status_ = fail_status_;
    return;
  }
  dev_.spi_bytes(dc == display::Dc::data, p, n, now_us_);
  ++counts_.writes;
  if (rate == display::Rate::pixel) {
    counts_.pixel_bytes += n;
  } else if (dc == display::Dc::command) {
    counts_.command_bytes += n;
  } else {
    counts_.data_bytes += n;
  }
  if (hz_ != 0) {
    frac_ += static_cast<uint64_t>(n) * 8u * 1000000u;
    now_us_ += frac_ / hz_;
    frac_ %= hz_;
  }
}

}  // namespace fixel::devsim
