// fixel/display/panel.hpp - a display the renderer can stream lines into.
//
// Owns: the Panel interface every panel driver implements on top of h2's
// LineSink (fixel/line_sink.hpp): bring-up (init), the visible size after
// rotation, the pixel formats the panel takes, and partial updates. The
// renderer always produces whole frames; set_dirty() restricts what the next
// frame sends to one rectangle (lines outside it are dropped by the driver,
// columns outside it are not sent).
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/display/bus.hpp"
#include "fixel/line_sink.hpp"
#include "fixel/pixel_format.hpp"

namespace fixel::display {

class Panel : public LineSink {
 public:
  // Reset + init sequence + mode setup. Returns the bus status afterwards.
  virtual BusStatus init() noexcept = 0;
  // Visible size in the configured rotation.
  virtual uint16_t width() const noexcept = 0;
  virtual uint16_t height() const noexcept = 0;
  // The format to render in (the panel's native one).
  virtual PixelFormat format() const noexcept = 0;
  // True when begin_frame() accepts frames in `f` (some panels take two).
  virtual bool accepts(PixelFormat f) const noexcept { return f == format(); }
  // Restricts the next frame to `r` (clipped to the panel); an empty rect
  // means the whole panel. Cleared by end_frame().
  void set_dirty(const Rect& r) noexcept { dirty_ = r; }
  // Status of the last frame (or init).
  BusStatus last_status() const noexcept { return status_; }

 protected:
  Panel() = default;
  ~Panel() = default;
  // The rectangle the current frame sends: dirty_ clipped, or the full panel.
  // Returns false when the clipped rectangle is empty.
  bool frame_rect(Rect& out) const noexcept;
  Rect dirty_{};
  BusStatus status_ = BusStatus::ok;
};

}  // namespace fixel::display
