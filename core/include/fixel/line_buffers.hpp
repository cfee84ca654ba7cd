// Line buffers the caller owns, used in turn (ping-pong with two, a ring with more), for
// sinks that send lines by DMA while the next ones render (line_sink.hpp, acquire_lines).
// Owns: LineBufferRing, which hands the buffers out in order and remembers, per buffer, the
// ticket of the last transfer that reads it: a buffer is free again once the transport has
// completed that ticket (display/bus.hpp: Bus::done / Bus::wait). No memory of its own.
//
// Per band, the sink: next() is the buffer to offer; wait until next_ticket() has completed;
// hand it to the renderer; when the filled buffer comes back, start its transfer(s) and
// submit(ticket of the last one). The ring never hands out a buffer that is still submitted
// and not waited for: next() is the oldest submitted buffer once every one has been used.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace fixel {

class LineBufferRing {
 public:
  static constexpr uint8_t kMaxBuffers = 8;

  // `buffers`: `count` pointers (2..kMaxBuffers; more are ignored) to `bytes_each` bytes each,
  // valid while the ring is used. A band of k lines needs k * FrameInfo::stride bytes.
  LineBufferRing(uint8_t* const* buffers, uint8_t count, size_t bytes_each) noexcept
      : count_(count > kMaxBuffers ? kMaxBuffers : count), bytes_each_(bytes_each) {
    for (uint8_t i = 0; i < count_; ++i) buffers_[i] = buffers[i];
  }

  // At least two buffers, all non-null: otherwise a sink should not offer them.
  bool ok() const noexcept {
    if (count_ < 2) return false;
    for (uint8_t i = 0; i < count_; ++i)
      if (buffers_[i] == nullptr) return false;
    return true;
  }
  uint8_t count() const noexcept { return count_; }
  size_t bytes_each() const noexcept { return bytes_each_; }
  // The buffer whose turn is next, and the ticket it waits for (0: never submitted).
  uint8_t* next() const noexcept { return buffers_[next_]; }
  uint32_t next_ticket() const noexcept { return ticket_[next_]; }
  // Is p one of the ring's buffers (a band the sink offered)?
  bool owns(const uint8_t* p) const noexcept {
    for (uint8_t i = 0; i < count_; ++i)
      if (buffers_[i] == p) return true;
    return false;
  }
  // next() has been filled and is in flight until `ticket` completes; the turn moves on.
  void submit(uint32_t ticket) noexcept {
    ticket_[next_] = ticket;
    next_ = static_cast<uint8_t>(next_ + 1u == count_ ? 0u : next_ + 1u);
  }

 private:
  uint8_t* buffers_[kMaxBuffers] = {};
  uint32_t ticket_[kMaxBuffers] = {};
  uint8_t count_;
  uint8_t next_ = 0;
  size_t bytes_each_;
};

}  // namespace fixel
