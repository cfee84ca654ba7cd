#include "fixel/display/panel.hpp"

namespace fixel::display {

bool Panel::frame_rect(Rect& out) const noexcept {
  const uint32_t W = width(), H = height();
  if (dirty_.empty()) {
    out = Rect{0, 0, static_cast<uint16_t>(W), static_cast<uint16_t>(H)};
    return W != 0 && H != 0;
  }
  if (dirty_.x >= W || dirty_.y >= H) return false;
  const uint32_t x1 = dirty_.x + static_cast<uint32_t>(dirty_.w);
  const uint32_t y1 = dirty_.y + static_cast<uint32_t>(dirty_.h);
  out.x = dirty_.x;
  out.y = dirty_.y;
  out.w = static_cast<uint16_t>((x1 > W ? W : x1) - dirty_.x);
  out.h = static_cast<uint16_t>((y1 > H ? H : y1) - dirty_.y);
  return !out.empty();
}

bool Panel::start_frame(const FrameInfo& info, Rect& out) noexcept {
  if (info.width != width() || info.height != height() || !accepts(info.format)) {
    status_ = BusStatus::protocol;
    return false;
  }
  return frame_rect(out);
}

void BusPanel::end_frame(bool ok) noexcept {
  // Started transfers (DMA) complete, aborted frame or not: their buffers are the caller's.
  bus_.wait_all();
  if (in_frame_) bus_.flush();
  status_ = bus_.status();
  if (!ok && status_ == BusStatus::ok) status_ = BusStatus::protocol;
  in_frame_ = false;
  dirty_ = Rect{};
}

BusStatus BusPanel::finish_init() noexcept {
  bus_.flush();
  status_ = bus_.status();
  return status_;
}

}  // namespace fixel::display
