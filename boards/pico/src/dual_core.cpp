#include "fixel/pico/dual_core.hpp"

#include <stdio.h>

#include "fixel/pico/st7789_display.hpp"

#include <hardware/sync.h>
#include <pico/time.h>
#if !FIXEL_PICO_CORE1_INLINE
#include <pico/multicore.h>
#endif

namespace fixel::pico {
namespace {

DualCore* g_core1_job = nullptr;  // the object whose loop core 1 runs

void wait_event(void*) { __wfe(); }
void send_event(void*) { __sev(); }

BandQueueHooks queue_hooks() {
  BandQueueHooks h;
  if (!DualCore::kCore1Inline) {  // inline nothing ever waits: every band is queued first
    h.wait = wait_event;
    h.notify = send_event;
  }
  return h;
}

#if !FIXEL_PICO_CORE1_INLINE
[[noreturn]] void core1_entry() { g_core1_job->core1_loop(); }
#endif

VertexShare share_part(void* cache, size_t bytes, uint16_t index, uint16_t count, BandQueue* barrier) {
  VertexShare v;
  v.cache = cache;
  v.bytes = bytes;
  v.index = index;
  v.count = count;
  v.sync = barrier != nullptr ? band_queue_vertex_sync : nullptr;
  v.ctx = barrier;
  return v;
}

}  // namespace

DualCore::DualCore(const RendererLimits& limits, uint8_t* arenas, size_t arena_bytes, uint8_t* slots,
                   size_t band_bytes, uint32_t slot_count) noexcept
    : r0_(limits, arenas, arena_bytes),
      r1_(limits, arenas + arena_bytes, arena_bytes),
      queue_(slots, band_bytes, slot_count, queue_hooks()),
      slot_count_(slot_count) {
  // The shared screen cache goes after renderer 0's need in its arena, when it fits.
  const size_t need = (Renderer::arena_bytes(limits) + 7u) & ~size_t{7};
  const size_t cache = vertex_share_bytes(limits.max_vertices, limits.compact_cache);
  shared_ = need + cache <= arena_bytes;
  if (shared_) {
    BandQueue* barrier = kCore1Inline ? nullptr : &queue_;
    share0_ = share_part(arenas + need, cache, 0, 2, barrier);
    share1_ = share_part(arenas + need, cache, 1, 2, barrier);
    whole_ = share_part(arenas + need, cache, 0, 1, nullptr);
  }
  report_arena(limits, arena_bytes, r0_.ok() && r1_.ok());
  printf("FIXEL PICO cores=2 core1=%s shared_vertices=%d slots=%lu\n", kCore1Inline ? "inline" : "launch",
         shared_ ? 1 : 0, static_cast<unsigned long>(slot_count));
}

// Core 0 takes the first half of the bands, core 1 the rest (the best split measured on the
// an521 for a centred model: each core jumps over the other's rows).
bool DualCore::split(const RenderTarget& target, RenderTarget* t0, RenderTarget* t1) noexcept {
  if (target.band_lines == 0) return false;
  const uint32_t bands = (uint32_t{target.height} + target.band_lines - 1u) / target.band_lines;
  const uint16_t run = static_cast<uint16_t>((bands + 1u) / 2u);
  *t0 = target;
  *t1 = target;
  t0->bands = {0, 2, run};
  t1->bands = {1, 2, run};
  t0->vertices = shared_ ? &share0_ : nullptr;
  t1->vertices = shared_ ? (kCore1Inline ? &whole_ : &share1_) : nullptr;
  // Inline, core 1's bands all wait in the queue until core 0 renders: one slot each.
  return !kCore1Inline || bands - run <= slot_count_;
}

bool DualCore::render(const Scene& scene, const RenderTarget& target, LineSink& sink, RenderStats* stats) noexcept {
  RenderTarget t0;
  RenderStats st0;
  if (!split(target, &t0, &target1_)) {
    printf("FIXEL PICO two cores: %lu queue slots are fewer than core 1's bands\n",
           static_cast<unsigned long>(slot_count_));
    if (stats != nullptr) {  // refused before it began: the sink sees nothing, as for one renderer
      *stats = RenderStats{};
      stats->failed_limit = FrameLimit::target;
    }
    return false;
  }
  scene1_ = &scene;
  stats1_ = RenderStats{};
  queue_.start_frame();  // publishes scene1_ and target1_ to core 1
  if (kCore1Inline) {
    const uint32_t t0_us = time_us_32();
    render_band_producer(r1_, scene, target1_, queue_, &stats1_);
    core1_us_ = time_us_32() - t0_us;
  } else if (!launched_) {
    launched_ = true;
    g_core1_job = this;
#if !FIXEL_PICO_CORE1_INLINE
    multicore_launch_core1(core1_entry);
#endif
  }
  // Returns once core 1 has finished: stats1_ is readable, the scene free again.
  const uint32_t merge_us = time_us_32();
  const bool ok = render_band_merged(r0_, scene, t0, queue_, sink, &st0);
  core0_us_ = time_us_32() - merge_us;
  if (stats != nullptr) *stats = combine_band_stats(st0, stats1_);
  return ok;
}

void DualCore::core1_loop() noexcept {
  uint32_t seen = 0;
  for (;;) {
    seen = queue_.await_frame(seen);
    render_band_producer(r1_, *scene1_, target1_, queue_, &stats1_);
  }
}

bool St7789Display::render(DualCore& renderer, const Scene& scene, const RenderTarget& target) {
  const bool ok = timed_frame(renderer, scene, target);
  if (DualCore::kCore1Inline)  // after the frame: printing is not part of it
    printf("FIXEL PICO inline core1_us=%lu core0_us=%lu\n", static_cast<unsigned long>(renderer.core1_us()),
           static_cast<unsigned long>(renderer.core0_us()));
  return ok;
}

}  // namespace fixel::pico
