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
  // begin_frame's common part: the frame must have the panel's size and a format it
  // accepts (else status_ = protocol), then out = frame_rect. False: refuse the frame.
  bool start_frame(const FrameInfo& info, Rect& out) noexcept;
  Rect dirty_{};
  BusStatus status_ = BusStatus::ok;
};

// A panel behind a display::Bus (every panel driver in core/): owns the bus reference, the
// current frame's rectangle and the end-of-frame and end-of-init bookkeeping they share.
class BusPanel : public Panel {
 public:
  // Flushes a started frame; the frame's status is the bus's, or protocol when the
  // renderer reports a failed frame on a healthy bus. Clears the dirty rectangle.
  void end_frame(bool ok) noexcept override;

 protected:
  explicit BusPanel(Bus& bus) noexcept : bus_(bus) {}
  ~BusPanel() = default;
  // The last step of init(): flush, then the bus status is the init's.
  BusStatus finish_init() noexcept;
  Bus& bus_;
  Rect rect_{};
  bool in_frame_ = false;
};

}  // namespace fixel::display
