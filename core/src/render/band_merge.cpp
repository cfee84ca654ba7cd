// The two-core band queue and the merge (band_merge.hpp): core 1's sink puts bands into the
// ring, core 0's sink takes them out in row order between its own.
#include "fixel/band_merge.hpp"

#include "fixel/target.hpp"

namespace fixel {

namespace {
constexpr uint32_t kRendering = 0, kDone = 1, kFailed = 2;  // BandQueue::state_
}  // namespace

// The queue's shared words and slots, for the two sinks below.
class BandQueueAccess {
 public:
  enum class Word { frame, head, tail, state, cancel, vertices0, vertices1 };
  explicit BandQueueAccess(BandQueue& q) noexcept : q_(q) {}
  uint32_t load(Word w) const noexcept { return shared_load(word(w)); }
  void store(Word w, uint32_t v) noexcept {
    shared_store(word(w), v);
    if (q_.hooks_.notify != nullptr) q_.hooks_.notify(q_.hooks_.ctx);
  }
  void wait() noexcept {
    if (q_.hooks_.wait != nullptr) q_.hooks_.wait(q_.hooks_.ctx);
  }
  uint32_t slots() const noexcept { return q_.slots_; }
  size_t band_bytes() const noexcept { return q_.band_bytes_; }
  // Slot i (< slots): its header, its band, and the slot after it (counted, not divided).
  uint8_t* header(uint32_t i) const noexcept { return q_.storage_ + i * q_.slot_bytes_; }
  uint8_t* data(uint32_t i) const noexcept { return header(i) + BandQueue::kHeaderBytes; }
  uint32_t next(uint32_t i) const noexcept { return i + 1u == q_.slots_ ? 0u : i + 1u; }
  bool cancelled() const noexcept { return load(Word::cancel) != 0; }

  static void put_u16(uint8_t* p, uint16_t v) noexcept {
    p[0] = static_cast<uint8_t>(v);
    p[1] = static_cast<uint8_t>(v >> 8);
  }
  static uint16_t get_u16(const uint8_t* p) noexcept { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

 private:
  uint32_t* word(Word w) const noexcept {
    switch (w) {
      case Word::frame: return &q_.frame_;
      case Word::head: return &q_.head_;
      case Word::tail: return &q_.tail_;
      case Word::state: return &q_.state_;
      case Word::vertices0: return &q_.vertices0_;
      case Word::vertices1: return &q_.vertices1_;
      case Word::cancel: break;
    }
    return &q_.cancel_;
  }
  BandQueue& q_;
};
using Word = BandQueueAccess::Word;

void BandQueue::start_frame() noexcept {
  BandQueueAccess a(*this);
  // Core 1 is idle (the previous frame ended with its state published and seen).
  head_ = 0;
  tail_ = 0;
  state_ = kRendering;
  cancel_ = 0;
  a.store(Word::frame, frame_ + 1u);  // the barrier publishes the resets with it
}

bool band_queue_vertex_sync(void* queue, uint16_t index) noexcept {
  BandQueueAccess a(*static_cast<BandQueue*>(queue));
  const uint32_t frame = a.load(Word::frame);
  a.store(index == 0 ? Word::vertices0 : Word::vertices1, frame);  // this part is written
  for (;;) {
    if (a.load(index == 0 ? Word::vertices1 : Word::vertices0) == frame) return true;
    if (index == 0 ? a.load(Word::state) != kRendering : a.cancelled()) return false;
    a.wait();
  }
}

uint32_t BandQueue::await_frame(uint32_t seen) noexcept {
  BandQueueAccess a(*this);
  for (;;) {
    const uint32_t f = a.load(Word::frame);
    if (f != seen) return f;
    a.wait();
  }
}

namespace {

void copy_bytes(uint8_t* d, const uint8_t* s, size_t n) noexcept { __builtin_memcpy(d, s, n); }

// Core 1's sink: each band is rendered into the next free slot and published.
class ProducerSink final : public LineSink {
 public:
  explicit ProducerSink(BandQueue& q) noexcept : a_(q) {}

  bool begin_frame(const FrameInfo& info) noexcept override {
    stride_ = info.stride;
    return !a_.cancelled() && stride_ * info.max_band_lines <= a_.band_bytes();
  }
  bool acquire_lines(uint16_t, uint16_t, uint8_t** buffer) noexcept override {
    for (;;) {  // a free slot: fewer than `slots` published and not yet taken
      if (a_.cancelled()) return false;
      if (head_ - a_.load(Word::tail) < a_.slots()) break;
      a_.wait();
    }
    *buffer = a_.data(slot_);
    return true;
  }
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override {
    uint8_t* slot = a_.data(slot_);
    if (data != slot) copy_bytes(slot, data, stride_ * count);  // not from acquire_lines
    BandQueueAccess::put_u16(a_.header(slot_), y);
    BandQueueAccess::put_u16(a_.header(slot_) + 2, count);
    slot_ = a_.next(slot_);
    ++head_;
    a_.store(Word::head, head_);
    return true;
  }
  void end_frame(bool) noexcept override {}

 private:
  BandQueueAccess a_;
  uint32_t head_ = 0;  // this core's copy of the shared head
  uint32_t slot_ = 0;  // the slot of band head_
  size_t stride_ = 0;
};

// Core 0's sink: its own bands, with core 1's before each, go to the real sink in row order.
class MergeSink final : public LineSink {
 public:
  MergeSink(BandQueue& q, LineSink& real) noexcept : a_(q), real_(real) {}

  bool begin_frame(const FrameInfo& info) noexcept override {
    info_ = info;
    info_.bands = BandSet{};  // the real sink sees the whole frame
    began_ = true;
    return real_.begin_frame(info_);
  }
  bool acquire_lines(uint16_t y, uint16_t count, uint8_t** buffer) noexcept override {
    return take_until(y) && real_.acquire_lines(y, count, buffer);
  }
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override {
    if (!take_until(y) || y != next_y_ || !real_.write_lines(y, count, data)) return false;
    next_y_ = static_cast<uint32_t>(y) + count;
    return true;
  }
  void end_frame(bool ok) noexcept override {
    ok = ok && take_until(info_.height) && producer_finished() == kDone &&
         a_.load(Word::head) == tail_;  // nothing past the last row
    complete_ = ok;
    real_.end_frame(ok);
  }

  bool began() const noexcept { return began_; }
  bool complete() const noexcept { return complete_; }

  // Waits for core 1's renderer to return; its state (kDone or kFailed).
  uint32_t producer_finished() noexcept {
    for (;;) {
      const uint32_t s = a_.load(Word::state);
      if (s != kRendering) return s;
      a_.wait();
    }
  }

 private:
  // Hands core 1's bands to the real sink until row y (exclusive) is delivered. False: a band
  // is missing (core 1 finished or failed without it), out of place, or the sink refused it.
  bool take_until(uint32_t y) noexcept {
    while (next_y_ < y) {
      for (;;) {
        if (a_.load(Word::head) != tail_) break;
        if (a_.load(Word::state) != kRendering && a_.load(Word::head) == tail_) return false;
        a_.wait();
      }
      const uint16_t by = BandQueueAccess::get_u16(a_.header(slot_));
      const uint16_t count = BandQueueAccess::get_u16(a_.header(slot_) + 2);
      const uint32_t end = static_cast<uint32_t>(by) + count;  // the row after the band
      if (by != next_y_ || count == 0 || end > y || end > info_.height) return false;
      const uint8_t* data = a_.data(slot_);
      uint8_t* own = nullptr;
      if (!real_.acquire_lines(by, count, &own)) return false;
      if (own != nullptr) {
        copy_bytes(own, data, info_.stride * count);
        data = own;
      }
      if (!real_.write_lines(by, count, data)) return false;
      slot_ = a_.next(slot_);
      ++tail_;
      a_.store(Word::tail, tail_);
      next_y_ = static_cast<uint32_t>(by) + count;
    }
    return true;
  }

  BandQueueAccess a_;
  LineSink& real_;
  FrameInfo info_{};
  uint32_t next_y_ = 0;  // the first row the real sink has not received
  uint32_t tail_ = 0;    // this core's copy of the shared tail
  uint32_t slot_ = 0;    // the slot of band tail_
  bool began_ = false;
  bool complete_ = false;
};

}  // namespace

bool render_band_producer(Renderer& r, const Scene& scene, const RenderTarget& target, BandQueue& q,
                          RenderStats* stats) noexcept {
  ProducerSink sink(q);
  const bool ok = q.ok() && r.render(scene, target, sink, stats);
  // After the stats are written: core 0 reads them once it sees the state.
  BandQueueAccess(q).store(Word::state, ok ? kDone : kFailed);
  return ok;
}

bool render_band_merged(Renderer& r, const Scene& scene, const RenderTarget& target, BandQueue& q,
                        LineSink& sink, RenderStats* stats) noexcept {
  RenderStats local;
  RenderStats& st = stats != nullptr ? *stats : local;
  MergeSink merge(q, sink);
  const bool rendered = q.ok() && r.render(scene, target, merge, &st);
  if (!merge.complete()) {
    BandQueueAccess(q).store(Word::cancel, 1);  // core 1 stops at its next band
    if (st.failed_limit == FrameLimit::none) {  // core 0's frame was fine: the merge or core 1 failed
      st.sink_aborted = true;
      st.failed_limit = FrameLimit::sink;
    }
  }
  merge.producer_finished();
  return rendered && merge.complete();
}

RenderStats combine_band_stats(const RenderStats& a, const RenderStats& b) noexcept {
  RenderStats c = a;  // the per-frame counts: triangles_in, bad_index, clipped, degenerate
  c.triangles_drawn = a.triangles_drawn + b.triangles_drawn;  // at the owner of the first row
  c.zero_normals = a.zero_normals + b.zero_normals;
  // Every triangle is culled, drawn, a bad index or dropped (render_stats.hpp); culling is
  // counted per frame and, with compact_cache, at the first row: what is not otherwise counted.
  c.triangles_culled = a.triangles_in - c.triangles_drawn - a.bad_index - a.capacity_dropped;
  c.pixels_covered = a.pixels_covered + b.pixels_covered;
  c.pixels_shaded = a.pixels_shaded + b.pixels_shaded;
  c.ram_bytes = a.ram_bytes + b.ram_bytes;
  if (b.active_peak > c.active_peak) c.active_peak = b.active_peak;
  c.frame_refused = a.frame_refused || b.frame_refused;
  c.sink_aborted = a.sink_aborted || b.sink_aborted;
  // b's reason when a has none, or only the sink's abort while b has a reason of its own.
  const bool b_reason = b.failed_limit != FrameLimit::none &&
                        (a.failed_limit == FrameLimit::none ||
                         (a.failed_limit == FrameLimit::sink && b.failed_limit != FrameLimit::sink));
  if (b_reason) {
    c.failed_limit = b.failed_limit;
    c.limit_value = b.limit_value;
    c.needed = b.needed;
  }
  return c;
}

}  // namespace fixel
