// The line sink: where the renderer hands each finished line (or band of lines).
// Owns: the LineSink interface and the FrameInfo it receives. Implementations live in
// framebuffer.hpp (memory frame buffer), checksum_sink.hpp (tests), and in the display
// drivers and host file writers, which are separate modules.
//
// Protocol, per frame: begin_frame(info) once; then write_lines() for bands in increasing y
// that exactly tile rows 0..height-1 (band height <= info.max_band_lines); then end_frame().
// A renderer with a band set (band_split.hpp) sends only the bands of info.bands, still in
// increasing y; the bands in between are another renderer's.
// The data pointer is valid only during the call: a sink that needs the pixels later copies
// them. A sink returns false to abort the frame (e.g. a transport error); the renderer then
// stops, calls end_frame(false) and reports the abort in its stats.
//
// Sinks that own their line buffers (DMA ping-pong, line_buffers.hpp): before rendering each
// band the renderer calls acquire_lines(y, count, &buf). When the sink sets buf, the band is
// rendered straight into it (no copy): the renderer writes every pixel of those lines (the
// bits after the last pixel of a grey4 / mono1 line keep what the buffer held), then
// passes the same pointer to write_lines, after which the buffer is the sink's again (it may
// stay in flight until the transfer completes; the renderer does not touch it). acquire_lines
// may wait for a transfer to free a buffer; returning false aborts the frame exactly as a
// false write_lines does. The default leaves buf null: the band is rendered into the arena
// and the pointer is valid only during write_lines, as above.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "fixel/band_split.hpp"
#include "fixel/pixel_format.hpp"

namespace fixel {

struct FrameInfo {
  uint16_t width = 0;           // pixels per line
  uint16_t height = 0;          // lines per frame
  PixelFormat format = PixelFormat::rgb565_be;
  uint16_t max_band_lines = 1;  // largest `count` write_lines will be called with
  size_t stride = 0;            // bytes between consecutive lines of a band (>= line_bytes)
  BandSet bands{};              // the bands this sink receives (band_split.hpp); all by default
};

class LineSink {
 public:
  // A new frame begins. Returning false refuses it (nothing else is called but end_frame).
  virtual bool begin_frame(const FrameInfo& info) noexcept = 0;
  // `count` finished lines y, y+1, ..., y+count-1; line i starts at data + i * info.stride
  // and holds line_bytes(format, width) bytes in the frame's pixel format.
  virtual bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept = 0;
  // Optional: *buffer = where lines y..y+count-1 are to be rendered (line i at
  // *buffer + i * info.stride, so at least count * stride bytes), or null (the default) for the
  // renderer's own band buffer. Returns false to abort the frame.
  virtual bool acquire_lines(uint16_t y, uint16_t count, uint8_t** buffer) noexcept {
    (void)y;
    (void)count;
    *buffer = nullptr;
    return true;
  }
  // The frame is over; ok == false when it was refused or aborted.
  virtual void end_frame(bool ok) noexcept = 0;

 protected:
  // Not virtual: core has no heap, sinks are never deleted through this interface.
  ~LineSink() = default;
};

}  // namespace fixel
