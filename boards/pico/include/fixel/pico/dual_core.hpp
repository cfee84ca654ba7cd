// fixel::pico::DualCore: one frame rendered by both RP2040 cores (the core's band_merge.hpp
// protocol, docs/two-cores.md). Core 0 draws the top half of the rows and merges them with
// core 1's bottom half, in order, into the sink (the panel); core 1, started on the first
// frame with the SDK's multicore_launch_core1, renders its half into a queue of band slots.
// Each core has its own Renderer and arena; the vertex pass is shared (each core projects
// half of the vertices into one screen cache, the queue's barrier between them) when arena
// 0 has room for the cache after the renderer's need. The stats of the frame are both
// cores' combined (combine_band_stats); a failure on either core ends the frame with
// end_frame(false) and render() returns false (St7789Display prints ok=0).
//
// kCore1Inline (FIXEL_PICO_CORE1=inline, fixel_pico.cmake): no second core is started;
// core 0 renders core 1's half into a queue with a slot for each of its bands, then its own
// half, merging as above. The same code path apart from the launch and the concurrency, for
// an emulator that has core 0 only (rp2040js; tests/rp2040 checks its frames).
//
// Keep it in static storage (DualCoreRenderer holds both arenas and the slots). One per
// program: core 1 runs this object's loop for ever once started.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/band_merge.hpp"
#include "fixel/renderer.hpp"

#ifndef FIXEL_PICO_CORE1_INLINE
#define FIXEL_PICO_CORE1_INLINE 0
#endif
#ifndef FIXEL_PICO_LINE_BYTES
#define FIXEL_PICO_LINE_BYTES 480
#endif

namespace fixel::pico {

class DualCore {
 public:
  static constexpr bool kCore1Inline = FIXEL_PICO_CORE1_INLINE != 0;

  // arenas: two arenas of arena_bytes each (8-aligned); slots: `slots` queue slots of
  // band_bytes (BandQueue::storage_bytes). Prints the arena line and halts when an arena is
  // too small, like ArenaRenderer.
  DualCore(const RendererLimits& limits, uint8_t* arenas, size_t arena_bytes, uint8_t* slots, size_t band_bytes,
           uint32_t slot_count) noexcept;

  // Renders one frame on both cores into sink (the same signature as Renderer::render); the
  // scene and target must stay unchanged until it returns, which is after core 1 finished.
  bool render(const Scene& scene, const RenderTarget& target, LineSink& sink, RenderStats* stats) noexcept;

  // Inline only, the last frame's times on the SDK's microsecond timer: core 1's half
  // (rendered into the queue), and core 0's half with the merge (its own rows, the copy of
  // core 1's into the sink, the waits for the wire). Two cores would need about the larger.
  uint32_t core1_us() const noexcept { return core1_us_; }
  uint32_t core0_us() const noexcept { return core0_us_; }

  // Core 1's loop (entered through multicore_launch_core1).
  [[noreturn]] void core1_loop() noexcept;

 private:
  bool split(const RenderTarget& target, RenderTarget* t0, RenderTarget* t1) noexcept;

  Renderer r0_, r1_;
  BandQueue queue_;
  uint32_t slot_count_;
  VertexShare share0_, share1_, whole_;  // each core's part; whole_: inline core 1 projects all
  bool shared_ = false;                  // the vertex pass is shared (the cache fits arena 0)
  bool launched_ = false;
  uint32_t core1_us_ = 0, core0_us_ = 0;
  // Core 1's frame: written by core 0 before BandQueue::start_frame publishes it.
  const Scene* scene1_ = nullptr;
  RenderTarget target1_;
  RenderStats stats1_;
};

template <size_t kArenaBytes, uint32_t kSlots>
struct DualCoreStorage {
  static constexpr size_t kBandBytes = FIXEL_PICO_LINE_BYTES;  // one line a band (the panel's)
  alignas(8) uint8_t arenas[2 * ((kArenaBytes + 7) & ~size_t{7})];
  alignas(8) uint8_t slots[BandQueue::storage_bytes(kBandBytes, 1, kSlots)];
};

// Inline, the queue holds all of core 1's bands (half of 240 one-line bands); else 4 slots
// let core 1 run ahead of core 0 by up to four lines.
constexpr uint32_t kDefaultSlots = DualCore::kCore1Inline ? 120 : 4;

// Both cores' renderers with an arena of kArenaBytes each, and the queue's slots.
template <size_t kArenaBytes, uint32_t kSlots = kDefaultSlots>
class DualCoreRenderer : private DualCoreStorage<kArenaBytes, kSlots>, public DualCore {
  using Storage = DualCoreStorage<kArenaBytes, kSlots>;

 public:
  explicit DualCoreRenderer(const RendererLimits& limits) noexcept
      : DualCore(limits, Storage::arenas, (kArenaBytes + 7) & ~size_t{7}, Storage::slots, Storage::kBandBytes,
                 kSlots) {}
};

}  // namespace fixel::pico
