// Two cores, one frame: core 1 renders one band set into a queue, core 0 renders the other and
// merges both, in order, into the real sink. Owns: BandQueue (a lock-free single-producer /
// single-consumer ring of bands over caller memory), render_band_producer (core 1),
// render_band_merged (core 0) and combine_band_stats. No heap, no threads: the caller starts
// the second core (multicore_launch_core1 on the RP2040, CPUWAIT on the SSE-200) and gives each
// core its own Renderer and arena.
//
// Protocol, per frame:
//   core 0: queue.start_frame()               resets the ring, publishes the frame number
//   core 1: seen = queue.await_frame(seen)     waits for it (after the previous frame's end)
//   core 1: render_band_producer(r1, scene, target{bands = {1, 2}}, queue, &st1)
//   core 0: render_band_merged(r0, scene, target{bands = {0, 2}}, queue, sink, &st0)
// Both see the same scene and target apart from `bands`; neither may change until
// render_band_merged returned (it waits for core 1 to finish, so the queue, the scene and
// st1 are free again and st1 is readable). The two sets must cover every band exactly once.
//
// The ring: core 1 renders each band straight into a free slot (LineSink::acquire_lines, no
// copy), writes its rows into the slot header and publishes it by advancing `head`; core 0,
// before each of its own bands and at the end, takes core 1's bands that come before it,
// hands them to the real sink (copied into the sink's buffer when it offers one) and frees the
// slot by advancing `tail`. With a shared vertex pass (band_split.hpp VertexShare, sync =
// band_queue_vertex_sync) each core also publishes the frame number once its part of the
// screen cache is written, and waits for the other's. When core 1's renderer returns, it publishes `state` (done or
// failed); core 0 sets `cancel` when its side fails. Each of these words has one writer;
// shared_store / shared_load (target.hpp) order the slot contents before the word that
// publishes them (DMB on Cortex-M). A core that must wait calls the hooks' wait() in its loop
// (WFE, a yield, or nothing to spin); after each publication notify() (SEV) wakes the other.
//
// The merged frame is complete, or aborted: the real sink receives end_frame(true) only when
// every row came exactly once, in order, and both renderers succeeded; otherwise
// end_frame(false) (or nothing at all when core 0's frame was refused before it began, as for
// a single renderer), and render_band_merged returns false. A gap, an overlap or a refused or
// aborted frame on either core is never passed on as a finished frame.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "fixel/renderer.hpp"

namespace fixel {

struct BandQueueHooks {
  void (*wait)(void* ctx) = nullptr;    // called while a core waits (null: spin)
  void (*notify)(void* ctx) = nullptr;  // called after a core published (null: nothing)
  void* ctx = nullptr;
};

class BandQueue {
 public:
  static constexpr size_t kHeaderBytes = 4;  // per slot: first row and row count (uint16 each)

  // Bytes of storage for `slots` slots of bands up to band_lines lines of `stride` bytes.
  static constexpr size_t storage_bytes(size_t stride, uint16_t band_lines, uint32_t slots) noexcept {
    return slots * slot_size(stride * band_lines);
  }

  // `storage`: storage_bytes(...) bytes that both cores can reach, 4-byte aligned; `slots` >= 1
  // (2 or more let core 1 run ahead). band_bytes: the largest band, band_lines * stride.
  BandQueue(uint8_t* storage, size_t band_bytes, uint32_t slots, BandQueueHooks hooks = {}) noexcept
      : storage_(storage), slot_bytes_(slot_size(band_bytes)), band_bytes_(band_bytes), slots_(slots),
        hooks_(hooks) {}

  bool ok() const noexcept { return storage_ != nullptr && slots_ >= 1; }

  // Core 0: a new frame (the previous one is over: render_band_merged returned).
  void start_frame() noexcept;
  // Core 1: waits until the frame after `seen` has started; returns its number (pass it back
  // next time; 0 before the first frame).
  uint32_t await_frame(uint32_t seen) noexcept;

 private:
  friend class BandQueueAccess;
  static constexpr size_t slot_size(size_t band_bytes) noexcept { return kHeaderBytes + ((band_bytes + 3u) & ~size_t{3}); }

  uint8_t* storage_;
  size_t slot_bytes_;
  size_t band_bytes_;
  uint32_t slots_;
  BandQueueHooks hooks_;
  // Shared words, one writer each (see the protocol above).
  uint32_t frame_ = 0;   // core 0: the frame number
  uint32_t head_ = 0;    // core 1: bands published this frame
  uint32_t tail_ = 0;    // core 0: bands taken this frame
  uint32_t state_ = 0;   // core 1: 0 rendering, 1 done, 2 failed (BandQueueAccess)
  uint32_t cancel_ = 0;  // core 0: 1 = stop, the merged frame is lost
  uint32_t vertices0_ = 0, vertices1_ = 0;  // core 0 / 1: frame whose vertex part is written
};

// Core 1: renders target.bands of the frame into the queue. Returns the renderer's result;
// false also when core 0 cancelled the frame or a band does not fit a slot (sink_aborted).
bool render_band_producer(Renderer& r, const Scene& scene, const RenderTarget& target, BandQueue& q,
                          RenderStats* stats) noexcept;

// Core 0: renders target.bands and merges them with the queue's into `sink`, which sees one
// whole frame (FrameInfo::bands = every band). Returns true when the merged frame is complete;
// when it is not because of core 1 or the merge, stats->sink_aborted is set (failed_limit
// sink) and core 1's stats say why. Returns after core 1 has finished.
bool render_band_merged(Renderer& r, const Scene& scene, const RenderTarget& target, BandQueue& q,
                        LineSink& sink, RenderStats* stats) noexcept;

// The barrier of a vertex pass shared by the two cores (VertexShare::sync with ctx = the
// BandQueue, count 2): index 0 is core 0 (render_band_merged's side), 1 is core 1. Returns
// false when the other side gave the frame up (core 1 finished or failed, core 0 cancelled).
bool band_queue_vertex_sync(void* queue, uint16_t index) noexcept;

// The frame's stats from both renderers': the per-frame counts (triangles_in, bad_index,
// triangles_clipped, the same on both) from a; triangles_drawn, zero_normals, the pixel counts
// and RAM summed (band_split.hpp: a triangle counts where its first row is rendered); culled
// what remains of triangles_in; the larger active_peak. Equal to the single renderer's stats
// except zero_normals (which depends on the shading cache's hits) and, with compact_cache,
// degenerate (a's only). A failure of either is the combined one's (the first that is not
// just the sink's abort, which the other's failure causes).
RenderStats combine_band_stats(const RenderStats& a, const RenderStats& b) noexcept;

}  // namespace fixel
