// S1 on the two Cortex-M33 of mps2-an521 (SSE-200): one core, then both (band_merge.hpp),
// counted with core 0's SysTick under `-icount shift=0`.
//
// QEMU runs both cores in one thread under -icount, and its virtual time advances with the
// instructions of both, so a core's SysTick cannot tell its own instructions during a
// two-core frame. Hence each core's share is first counted alone, with core 1 still held in
// CPUWAIT (nothing else runs): core 0 renders core 1's band set into a queue with a slot for
// every band, then its own set, taking core 1's bands from that queue into the sink: what each
// core executes in the two-core frame, less the waits (QEMU counts instructions, and both cores
// run the same code on the same data). With a shared vertex pass the screen cache is filled
// first (untimed) and each core writes its part again without waiting at the barrier. Then
// core 1 is started and the frame is rendered by both at once through a 4-slot queue, WFE/SEV
// between them. Per shading mode and split (kSplits):
//   FIXEL DUAL mode=<m> run=<r> share=<0|1> single=<ticks> core0=<ticks> core1=<ticks>
//        both=<ticks> hash_single=<fnv> hash_split=<fnv> hash_both=<fnv> covered=<n>
//        covered_both=<n> ok=<0|1>
// single: one renderer, every band; core0 / core1: each core's share alone (the critical path
// is the larger); both: the two-core frame's virtual time, the two cores' instructions added up
// with their waits. The counted frames go to a sink that drops the lines (as in firmware/bench);
// the hashes come from the same frames rendered again into a ChecksumSink. The line
//   FIXEL DUAL calibrate n=<iterations> expected=<instructions> ticks=<t>
// gives the instructions per SysTick tick (50 in QEMU 7.2's an521: a 20 MHz SysTick clock).
#include "fixel/band_merge.hpp"
#include "fixel/checksum_sink.hpp"
#include "drop_sink.hpp"
#include "app_config.hpp"
#include "an521/sse200.hpp"
#include "instruction_counter.hpp"
#include "runtime.hpp"
#include "scene_s1_sphere.hpp"
#include "scene_util.hpp"
#include "semihost.hpp"

extern "C" {
void fw_icount_loop(uint32_t n);  // firmware/icount_check/loop.S: 2 instructions an iteration
void HardFault_Handler();         // common/startup_cortexm.cpp
void Default_Handler();
[[noreturn]] void fw_core1_reset();
}

namespace {
namespace S = fw::scenes::s1_sphere;
namespace sh = fw::semihost;

constexpr size_t kStride = fixel::line_bytes(S::kFormat, S::kWidth);
constexpr uint32_t kBands = S::kHeight;  // band_lines 1
constexpr uint32_t kSlots = 4;           // the two-core frame's queue

alignas(8) uint8_t g_arena0[32 * 1024];
alignas(8) uint8_t g_arena1[32 * 1024];
alignas(8) uint8_t g_every_band[fixel::BandQueue::storage_bytes(kStride, 1, kBands)];
alignas(8) uint8_t g_slots[fixel::BandQueue::storage_bytes(kStride, 1, kSlots)];
alignas(8) uint8_t g_core1_stack[8 * 1024];

using Vector = void (*)();
alignas(256) Vector g_core1_vectors[16];  // SP, reset, then the system exceptions

fixel::BandQueue g_alone(g_every_band, kStride, kBands);
fixel::BandQueue g_queue(g_slots, kStride, kSlots, {fw::an521::wait_event, fw::an521::send_event, nullptr});
uint32_t g_job_mode = 0;        // the shading of the frame core 1 renders (set before start_frame)
fixel::RenderStats g_core1_stats;  // core 1's, readable once render_band_merged returned

fixel::RendererLimits limits() {
  return fw::scene_limits(S::kWidth, S::kHeight, S::kFormat, S::kObjectCount, S::kVertexCount, S::kTriangleCount,
                          fw::app::kBenchMaxActive);
}
fixel::RenderTarget target(fixel::BandSet bands) {
  fixel::RenderTarget t = fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither);
  t.bands = bands;
  return t;
}
constexpr fixel::Shading kModes[] = {fixel::Shading::flat, fixel::Shading::gouraud, fixel::Shading::phong};
const char* const kNames[] = {"flat", "gouraud", "phong"};
// How the frame is split (band_lines 1). run: 1 interleaves single rows (each core walks all
// the geometry), 120 gives core 0 the top half and core 1 the bottom half. share: the vertex
// pass is split too (VertexShare through the queue's barrier), else each core does all of it.
struct Split {
  uint16_t run;
  bool share;
};
constexpr Split kSplits[] = {{1, false}, {120, false}, {120, true}, {60, true}};
constexpr int kSplitCount = 4;
constexpr int kCases = 3 * kSplitCount;

fixel::BandSet core0_set(uint16_t run) { return {0, 2, run}; }
fixel::BandSet core1_set(uint16_t run) { return {1, 2, run}; }

alignas(8) uint8_t g_screen_cache[fixel::vertex_share_bytes(S::kVertexCount, false)];
// Part `index` of 2 (or the whole, count 1) of the shared vertex pass; sync: the queue's barrier.
fixel::VertexShare share(uint16_t index, uint16_t count, bool sync) {
  fixel::VertexShare v;
  v.cache = g_screen_cache;
  v.bytes = sizeof g_screen_cache;
  v.index = index;
  v.count = count;
  v.sync = sync ? fixel::band_queue_vertex_sync : nullptr;
  v.ctx = &g_queue;
  return v;
}
fixel::VertexShare g_core1_share;  // core 1's part in the two-core frame

struct Counts {
  uint32_t single = 0, core0 = 0, core1 = 0, both = 0;
  uint32_t hash_single = 0, hash_split = 0, hash_both = 0, covered = 0, covered_both = 0;
  bool ok = true;
};
Counts g_counts[kCases];
Split g_job_split{1, false};  // core 1's split (set before start_frame, like g_job_mode)

bool ticks_since(uint32_t* ticks) {
  bool wrapped = false;
  *ticks = fw::icount::counter_ticks(&wrapped);
  return !wrapped;
}

// Core 1 still held: the single-core frame and each core's share alone. Each is rendered
// twice: counted into a sink that drops the lines (the transport is not the renderer's cost,
// as in firmware/bench), and into a ChecksumSink for the hash.
void measure_alone(fixel::Renderer& r0, int m, Split sp, Counts& c) {
  const fixel::Scene& scene = S::scene_with(kModes[m]);
  fixel::RenderStats st, st0, st1;
  fixel::ChecksumSink single, split;
  fw::DropSink drop;
  // A shared vertex pass alone: the whole cache is written first (untimed), then each core's
  // frame writes its part again and reads the rest, without waiting at a barrier.
  const fixel::VertexShare whole = share(0, 1, false), part0 = share(0, 2, false), part1 = share(1, 2, false);
  fixel::RenderTarget t0 = target(core0_set(sp.run)), t1 = target(core1_set(sp.run)), tw = target({});
  if (sp.share) {
    tw.vertices = &whole;
    t0.vertices = &part0;
    t1.vertices = &part1;
    c.ok = r0.render(scene, tw, drop, &st);
  }
  c.ok = r0.render(scene, target({}), single, &st) && single.complete();
  fw::icount::counter_start();
  c.ok = r0.render(scene, target({}), drop, &st) && ticks_since(&c.single) && c.ok;
  c.hash_single = single.hash();
  c.covered = st.pixels_covered;
  for (int pass = 0; pass < 2; ++pass) {
    fixel::LineSink& sink = pass == 0 ? static_cast<fixel::LineSink&>(drop) : split;
    uint32_t ticks1 = 0, ticks0 = 0;
    g_alone.start_frame();
    fw::icount::counter_start();
    c.ok = fixel::render_band_producer(r0, scene, t1, g_alone, &st1) && ticks_since(&ticks1) && c.ok;
    fw::icount::counter_start();
    c.ok = fixel::render_band_merged(r0, scene, t0, g_alone, sink, &st0) && ticks_since(&ticks0) && c.ok;
    if (pass == 0) {
      c.core1 = ticks1;
      c.core0 = ticks0;
    }
  }
  c.ok = c.ok && split.complete();
  c.hash_split = split.hash();
}

// Both cores at once (core 1 runs fw_core1_main): counted into the drop sink, then hashed.
void measure_both(fixel::Renderer& r0, int m, Split sp, Counts& c) {
  fixel::ChecksumSink both;
  fw::DropSink drop;
  fixel::RenderStats st0;
  g_job_mode = static_cast<uint32_t>(m);
  g_job_split = sp;
  const fixel::VertexShare part0 = share(0, 2, true);
  fixel::RenderTarget t0 = target(core0_set(sp.run));
  if (sp.share) t0.vertices = &part0;
  for (int pass = 0; pass < 2; ++pass) {
    fixel::LineSink& sink = pass == 0 ? static_cast<fixel::LineSink&>(drop) : both;
    fw::icount::counter_start();
    g_queue.start_frame();  // publishes g_job_mode and g_job_run with the frame number
    c.ok = fixel::render_band_merged(r0, S::scene_with(kModes[m]), t0, g_queue, sink, &st0) &&
           (pass == 1 || ticks_since(&c.both)) && c.ok;
  }
  c.ok = c.ok && both.complete();
  c.hash_both = both.hash();
  c.covered_both = fixel::combine_band_stats(st0, g_core1_stats).pixels_covered;
}


}  // namespace

// Core 1: its own renderer and arena; one band set of every frame core 0 starts.
[[noreturn]] void fw_core1_main() {
  fixel::Renderer r1(limits(), g_arena1, sizeof g_arena1);
  uint32_t seen = 0;
  for (;;) {
    seen = g_queue.await_frame(seen);
    const uint32_t m = g_job_mode < 3 ? g_job_mode : 0;
    fixel::RenderTarget t1 = target(core1_set(g_job_split.run));
    g_core1_share = share(1, 2, true);
    if (g_job_split.share) t1.vertices = &g_core1_share;
    fixel::render_band_producer(r1, S::scene_with(kModes[m]), t1, g_queue, &g_core1_stats);
  }
}

extern "C" [[noreturn]] void fw_core1_reset() { fw_core1_main(); }

int main() {
  fixel::Renderer r0(limits(), g_arena0, sizeof g_arena0);
  if (!r0.ok() || fixel::Renderer::arena_bytes(limits()) > sizeof g_arena1) return 11;

  constexpr uint32_t kCalib = 1000000;
  uint32_t calib = 0;
  fw::icount::counter_start();
  fw_icount_loop(kCalib);
  bool all = ticks_since(&calib);
  sh::write("FIXEL DUAL calibrate");
  sh::write_field("n", kCalib);
  sh::write_field("expected", 2 * kCalib);
  sh::write_field("ticks", calib);
  sh::write("\n");

  for (int m = 0; m < 3; ++m)
    for (int k = 0; k < kSplitCount; ++k) measure_alone(r0, m, kSplits[k], g_counts[m * kSplitCount + k]);

  g_core1_vectors[0] = reinterpret_cast<Vector>(g_core1_stack + sizeof g_core1_stack);
  g_core1_vectors[1] = fw_core1_reset;
  for (int i = 2; i < 16; ++i) g_core1_vectors[i] = i == 3 ? HardFault_Handler : Default_Handler;
  fw::an521::start_core1(g_core1_vectors);

  for (int m = 0; m < 3; ++m) {
    for (int k = 0; k < kSplitCount; ++k) {
      Counts& c = g_counts[m * kSplitCount + k];
      measure_both(r0, m, kSplits[k], c);
      sh::write("FIXEL DUAL mode=");
      sh::write(kNames[m]);
      sh::write_field("run", kSplits[k].run);
      sh::write_field("share", kSplits[k].share ? 1u : 0u);
      sh::write_field("single", c.single);
      sh::write_field("core0", c.core0);
      sh::write_field("core1", c.core1);
      sh::write_field("both", c.both);
      sh::write_field("hash_single", c.hash_single);
      sh::write_field("hash_split", c.hash_split);
      sh::write_field("hash_both", c.hash_both);
      sh::write_field("covered", c.covered);
      sh::write_field("covered_both", c.covered_both);
      sh::write_field("ok", c.ok ? 1u : 0u);
      sh::write("\n");
      all = all && c.ok && c.hash_both == c.hash_single && c.hash_split == c.hash_single &&
            c.covered_both == c.covered;
    }
  }
  return all ? 0 : 12;
}
