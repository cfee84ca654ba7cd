// Two renderers, one frame (band_split.hpp, band_merge.hpp): the bands of two interleaved band
// sets, rendered by two renderers with their own arenas (on two threads, or one after the
// other) and merged into one sink, equal the single renderer's frame bit for bit, with the same
// stats; a refused or aborted frame on either side aborts the merged frame.
#include <algorithm>
#include <thread>
#include <vector>

#include "fixel/band_merge.hpp"
#include "fixel_catch.hpp"
#include "raster_support.hpp"

using namespace rtest;

namespace {

// A frame buffer sink that records the protocol: the rows in order, begin/end, and can refuse
// a row or offer its own band buffer (the DMA path, where the merge copies core 1's bands).
class RecordingSink final : public LineSink {
 public:
  RecordingSink(const RenderTarget& t, int abort_at_y = -1, bool own_buffer = false)
      : stride_(line_bytes(t.format, t.width)), abort_at_(abort_at_y), own_(own_buffer) {
    pixels.assign(stride_ * t.height, 0);
    scratch_.assign(stride_ * t.band_lines, 0);
  }
  bool begin_frame(const FrameInfo& info) noexcept override {
    ++begins;
    info_seen = info;
    return true;
  }
  bool acquire_lines(uint16_t, uint16_t, uint8_t** buf) noexcept override {
    *buf = own_ ? scratch_.data() : nullptr;
    return true;
  }
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override {
    if (abort_at_ >= 0 && y + count > abort_at_) return false;
    if (y != next_y) in_order = false;
    for (uint16_t i = 0; i < count; ++i) {
      rows.push_back(y + i);
      std::copy(data + i * stride_, data + (i + 1) * stride_, pixels.begin() + (y + i) * stride_);
    }
    next_y = y + count;
    return true;
  }
  void end_frame(bool ok) noexcept override {
    ++ends;
    ended_ok = ok;
  }

  std::vector<uint8_t> pixels;
  std::vector<int> rows;
  FrameInfo info_seen{};
  int begins = 0, ends = 0, next_y = 0;
  bool in_order = true, ended_ok = false;

 private:
  size_t stride_;
  int abort_at_;
  bool own_;
  std::vector<uint8_t> scratch_;
};

RendererLimits limits_for(const Scene& s, const RenderTarget& t) {
  RendererLimits l;
  l.max_band_lines = t.band_lines;
  l.max_vertices = s.objects[0].mesh->vertex_count;
  l.max_triangles = s.objects[0].mesh->triangle_count;
  return l;
}

// One renderer with its arena (a core's).
struct Core {
  std::vector<uint8_t> arena;
  Renderer r;
  RenderStats st;
  explicit Core(const RendererLimits& l) : arena(Renderer::arena_bytes(l)), r(l, arena.data(), arena.size()) {}
};

struct Merged {
  bool ok = false, producer_ok = false;
  RenderStats st0, st1;
};

// Core 0 renders `set0` and merges, "core 1" renders `set1` into a queue of `slots` slots: on a
// thread, or (threaded = false, slots for every band) before core 0 starts.
uint32_t vertices_of(const Scene& s) {
  uint32_t n = 0;
  for (uint16_t o = 0; o < s.object_count; ++o) n += s.objects[o].mesh->vertex_count;
  return n;
}

// share_vertices: the two split the vertex pass (VertexShare) through the queue's barrier,
// or (not threaded) core 1 reads a cache that a whole-scene part filled before.
Merged render_two(const Scene& s, const RenderTarget& t, LineSink& sink, bool threaded, uint32_t slots,
                  RendererLimits l0, RendererLimits l1, BandSet set0 = {0, 2, 1}, BandSet set1 = {1, 2, 1},
                  bool share_vertices = false) {
  Core c0(l0), c1(l1);
  const size_t stride = line_bytes(t.format, t.width);
  std::vector<uint8_t> storage(BandQueue::storage_bytes(stride, t.band_lines, slots));
  BandQueueHooks hooks;
  hooks.wait = [](void*) { std::this_thread::yield(); };
  BandQueue q(storage.data(), stride * t.band_lines, slots, hooks);
  RenderTarget t0 = t, t1 = t;
  t0.bands = set0;
  t1.bands = set1;
  std::vector<uint32_t> cache(vertex_share_bytes(vertices_of(s), l0.compact_cache) / 4 + 1);
  VertexShare v0, v1;
  v0.cache = v1.cache = cache.data();
  v0.bytes = v1.bytes = cache.size() * 4;
  v0.count = v1.count = 2;
  v1.index = 1;
  if (threaded) {
    v0.sync = v1.sync = band_queue_vertex_sync;
    v0.ctx = v1.ctx = &q;
  } else if (share_vertices) {  // every part written first, as the firmware counts core 1 alone
    VertexShare whole = v0;
    whole.count = 1;
    RenderTarget tw = t;
    tw.vertices = &whole;
    Core cw(l0);
    RecordingSink ignore(t);
    REQUIRE(cw.r.render(s, tw, ignore, &cw.st));
  }
  if (share_vertices) {
    t0.vertices = &v0;
    t1.vertices = &v1;
  }
  Merged m;
  q.start_frame();
  auto producer = [&]() {
    const uint32_t frame = q.await_frame(0);
    (void)frame;
    m.producer_ok = render_band_producer(c1.r, s, t1, q, &m.st1);
  };
  if (threaded) {
    std::thread core1(producer);
    m.ok = render_band_merged(c0.r, s, t0, q, sink, &m.st0);
    core1.join();
  } else {
    producer();
    m.ok = render_band_merged(c0.r, s, t0, q, sink, &m.st0);
  }
  return m;
}

uint32_t bands_of(const RenderTarget& t) { return (t.height + t.band_lines - 1u) / t.band_lines; }

void check_same_frame(const Scene& s, const RenderTarget& t, RendererLimits lim, bool threaded, uint32_t slots,
                      uint16_t run = 1, bool share_vertices = false) {
  const Frame single = render(s, t, lim);
  REQUIRE(single.ok);
  RecordingSink sink(t);
  const Merged m = render_two(s, t, sink, threaded, slots, lim, lim, {0, 2, run}, {1, 2, run}, share_vertices);
  REQUIRE(m.ok);
  REQUIRE(m.producer_ok);
  CHECK(sink.begins == 1);
  CHECK(sink.ends == 1);
  CHECK(sink.ended_ok);
  CHECK(sink.in_order);
  CHECK(sink.rows.size() == t.height);
  CHECK(band_sets_equal(sink.info_seen.bands, BandSet{}));
  CHECK(sink.pixels == single.pixels);
  const RenderStats c = combine_band_stats(m.st0, m.st1);
  CHECK(c.pixels_covered == single.stats.pixels_covered);
  CHECK(c.pixels_shaded == single.stats.pixels_shaded);
  CHECK(c.triangles_drawn == single.stats.triangles_drawn);
  CHECK(c.triangles_culled == single.stats.triangles_culled);
  CHECK(c.triangles_in == single.stats.triangles_in);
  CHECK(c.triangles_clipped == single.stats.triangles_clipped);
  CHECK(c.degenerate == single.stats.degenerate);
  CHECK(c.active_peak == single.stats.active_peak);
  CHECK(c.ram_bytes == 2 * single.stats.ram_bytes);
  CHECK(c.failed_limit == FrameLimit::none);
  // Both cores shaded a share of the pixels (interleaved bands split the sphere).
  CHECK(m.st0.pixels_covered > single.stats.pixels_covered / 4);
  CHECK(m.st1.pixels_covered > single.stats.pixels_covered / 4);
}

}  // namespace

TEST_CASE("band set: a renderer sends only its bands, in order") {
  S1 s1(Shading::gouraud);
  RenderTarget t;
  t.band_lines = 7;  // 240 = 34 * 7 + 2: the last band is shorter
  t.bands = {2, 3, 1};
  const RendererLimits lim = limits_for(s1.scene, t);
  Core c(lim);
  RecordingSink sink(t);
  REQUIRE(c.r.render(s1.scene, t, sink, &c.st));
  CHECK(band_sets_equal(sink.info_seen.bands, t.bands));
  std::vector<int> want;
  for (int y = 0; y < t.height; ++y)
    if ((y / 7) % 3 == 2) want.push_back(y);  // band y / 7, runs of 1
  CHECK(sink.rows == want);
  CHECK(sink.ended_ok);
  // Runs of 3 bands in turn between 2: rows 21..41, 63..83, ... (jumped-over stretches).
  t.bands = {1, 2, 3};
  RecordingSink runs(t);
  REQUIRE(c.r.render(s1.scene, t, runs, &c.st));
  want.clear();
  for (int y = 0; y < t.height; ++y)
    if ((y / 7 / 3) % 2 == 1) want.push_back(y);
  CHECK(runs.rows == want);
}

TEST_CASE("band set: an invalid set is refused as a bad target") {
  S1 s1(Shading::flat);
  for (BandSet b : {BandSet{0, 0, 1}, BandSet{2, 2, 1}, BandSet{0, 2, 0}}) {
    RenderTarget t;
    t.bands = b;
    const Frame f = render(s1.scene, t);
    CHECK_FALSE(f.ok);
    CHECK(f.stats.frame_refused);
    CHECK(f.stats.failed_limit == FrameLimit::target);
  }
}

TEST_CASE("two band sets merged equal the single renderer's frame (S1, every shading)") {
  for (Shading mode : {Shading::flat, Shading::gouraud, Shading::phong}) {
    S1 s1(mode);
    for (uint16_t band_lines : {1, 5, 7}) {
      RenderTarget t;
      t.band_lines = band_lines;
      const RendererLimits lim = limits_for(s1.scene, t);
      INFO("mode " << static_cast<int>(mode) << " band_lines " << band_lines);
      check_same_frame(s1.scene, t, lim, true, 2);                // threads, 2 slots
      check_same_frame(s1.scene, t, lim, false, bands_of(t));     // one after the other
    }
  }
}

TEST_CASE("band set runs: each renderer jumps over the other's rows, the same frame and stats") {
  // A stretch of kSkipRows or more rows is skipped (nothing activated) and the active list is
  // rebuilt where the renderer's rows begin again: top and bottom halves, and runs of 21 rows.
  for (Shading mode : {Shading::flat, Shading::gouraud, Shading::phong}) {
    S1 s1(mode);
    struct Split {
      uint16_t band_lines, run;
    };
    for (Split sp : {Split{1, 120}, Split{2, 60}, Split{3, 7}, Split{5, 3}, Split{1, 15}}) {
      RenderTarget t;
      t.band_lines = sp.band_lines;
      INFO("mode " << static_cast<int>(mode) << " band_lines " << sp.band_lines << " run " << sp.run);
      check_same_frame(s1.scene, t, limits_for(s1.scene, t), true, 2, sp.run);
    }
  }
  // Crowded rows (max_active 7 < the 42 S1 needs) on both sides of every jump.
  S1 s1(Shading::gouraud);
  RenderTarget t;
  t.band_lines = 4;
  RendererLimits lim = limits_for(s1.scene, t);
  lim.max_active = 7;
  check_same_frame(s1.scene, t, lim, false, bands_of(t), 6);
  // The compact screen cache culls at the first row: still counted once.
  lim = limits_for(s1.scene, t);
  lim.compact_cache = true;
  check_same_frame(s1.scene, t, lim, true, 2, 30);
  check_same_frame(s1.scene, t, lim, true, 2, 1);
}

TEST_CASE("shared vertex pass: each core projects half the vertices, the same frame and stats") {
  for (Shading mode : {Shading::flat, Shading::gouraud, Shading::phong}) {
    S1 s1(mode);
    RenderTarget t;
    t.band_lines = 2;
    RendererLimits lim = limits_for(s1.scene, t);
    INFO("mode " << static_cast<int>(mode));
    check_same_frame(s1.scene, t, lim, true, 2, 60, true);
    check_same_frame(s1.scene, t, lim, false, bands_of(t), 60, true);
    check_same_frame(s1.scene, t, lim, true, 3, 1, true);
    lim.compact_cache = true;
    check_same_frame(s1.scene, t, lim, true, 2, 60, true);
  }
}

TEST_CASE("shared vertex pass: a bad share is refused, a failed barrier sends nothing") {
  S1 s1(Shading::gouraud);
  RenderTarget t;
  const RendererLimits lim = limits_for(s1.scene, t);
  std::vector<uint32_t> cache(vertices_of(s1.scene));
  VertexShare v;
  v.cache = cache.data();
  v.bytes = cache.size() * 4 - 1;  // one byte short
  t.vertices = &v;
  Frame f = render(s1.scene, t, lim);
  CHECK_FALSE(f.ok);
  CHECK(f.stats.failed_limit == FrameLimit::target);
  v.bytes = cache.size() * 4;
  v.index = 1;  // not below count 1
  f = render(s1.scene, t, lim);
  CHECK(f.stats.failed_limit == FrameLimit::target);
  v.index = 0;
  v.sync = [](void*, uint16_t) { return false; };
  Core c(lim);
  RecordingSink sink(t);
  CHECK_FALSE(c.r.render(s1.scene, t, sink, &c.st));
  CHECK(c.st.frame_refused);
  CHECK(c.st.failed_limit == FrameLimit::sink);
  CHECK(sink.begins == 0);
  // Core 1 refuses with a shared vertex pass: core 0 gives up at the barrier, nothing sent.
  RendererLimits small = lim;
  small.max_vertices = 100;
  RecordingSink merged(t);
  const Merged m = render_two(s1.scene, t, merged, true, 2, lim, small, {0, 2, 1}, {1, 2, 1}, true);
  CHECK_FALSE(m.ok);
  CHECK(merged.begins == 0);
  CHECK(combine_band_stats(m.st0, m.st1).failed_limit == FrameLimit::max_vertices);
  // Core 0 refuses: core 1 is cancelled at the barrier.
  RecordingSink merged2(t);
  const Merged m2 = render_two(s1.scene, t, merged2, true, 2, small, lim, {0, 2, 1}, {1, 2, 1}, true);
  CHECK_FALSE(m2.ok);
  CHECK_FALSE(m2.producer_ok);
  CHECK(m2.st1.failed_limit == FrameLimit::sink);
}

TEST_CASE("band set runs: a jump-over renderer activates fewer triangles") {
  S1 s1(Shading::gouraud);
  RenderTarget t;
  t.band_lines = 2;
  const RendererLimits lim = limits_for(s1.scene, t);
  Core all(lim), half(lim);
  RecordingSink a(t), b(t);
  REQUIRE(all.r.render(s1.scene, t, a, &all.st));
  t.bands = {0, 2, 60};  // the top half
  REQUIRE(half.r.render(s1.scene, t, b, &half.st));
  CHECK(b.rows.size() == 120u);
  CHECK(half.st.triangles_drawn < all.st.triangles_drawn * 3 / 4);  // about half, plus the equator's
  CHECK(half.st.triangles_drawn > all.st.triangles_drawn / 3);
}

TEST_CASE("two band sets merged: a world-space light, RGB888 and dithered RGB565") {
  S1 s1(Shading::phong);
  Light& l = s1.scene.lighting.lights[0];
  const double k = 1.0 / std::sqrt(3.0);
  l.direction = {q30(k), q30(k), q30(k)};  // (1, 1, 1) in world space
  l.space = LightSpace::world;
  RenderTarget t;
  t.band_lines = 4;
  check_same_frame(s1.scene, t, limits_for(s1.scene, t), true, 3);
  t.format = PixelFormat::rgb888;
  t.band_lines = 1;
  check_same_frame(s1.scene, t, limits_for(s1.scene, t), true, 2);
  t.format = PixelFormat::rgb565_be;
  t.dither = true;
  check_same_frame(s1.scene, t, limits_for(s1.scene, t), false, bands_of(t));
}

TEST_CASE("two band sets merged: crowded rows (rendered in groups) and the sink's own buffers") {
  S1 s1(Shading::gouraud);
  RenderTarget t;
  t.band_lines = 3;
  RendererLimits lim = limits_for(s1.scene, t);
  lim.max_active = 7;  // the busiest S1 rows need 42 entries
  check_same_frame(s1.scene, t, lim, true, 2);
  // A DMA-style sink that renders into its own buffer: core 1's bands are copied into it.
  const Frame single = render(s1.scene, t, limits_for(s1.scene, t));
  RecordingSink own(t, -1, true);
  const Merged m = render_two(s1.scene, t, own, true, 2, limits_for(s1.scene, t), limits_for(s1.scene, t));
  REQUIRE(m.ok);
  CHECK(own.pixels == single.pixels);
}

TEST_CASE("two band sets merged: a failure on either core aborts the merged frame") {
  S1 s1(Shading::gouraud);
  RenderTarget t;
  t.band_lines = 2;
  const RendererLimits lim = limits_for(s1.scene, t);
  RendererLimits small = lim;
  small.max_vertices = 100;  // S1 has 1106
  for (bool threaded : {true, false}) {
    INFO("threaded " << threaded);
    DYNAMIC_SECTION("core 1 refuses its frame, threaded " << threaded) {
      RecordingSink sink(t);
      const Merged m = render_two(s1.scene, t, sink, threaded, threaded ? 2 : bands_of(t), lim, small);
      CHECK_FALSE(m.ok);
      CHECK_FALSE(m.producer_ok);
      CHECK(sink.ends == 1);
      CHECK_FALSE(sink.ended_ok);
      CHECK(sink.rows.size() < t.height);
      const RenderStats c = combine_band_stats(m.st0, m.st1);
      CHECK(c.failed_limit == FrameLimit::max_vertices);
      CHECK(c.needed == 1106u);
      CHECK(m.st0.sink_aborted);
    }
    DYNAMIC_SECTION("core 0 refuses its frame: nothing is sent, core 1 stops; threaded " << threaded) {
      RecordingSink sink(t);
      const Merged m = render_two(s1.scene, t, sink, threaded, threaded ? 2 : bands_of(t), small, lim);
      CHECK_FALSE(m.ok);
      CHECK(sink.begins == 0);
      CHECK(sink.ends == 0);
      CHECK(m.st0.failed_limit == FrameLimit::max_vertices);
      if (threaded) CHECK_FALSE(m.producer_ok);  // cancelled (unthreaded: it had finished)
    }
    DYNAMIC_SECTION("the real sink aborts in the middle, threaded " << threaded) {
      RecordingSink sink(t, 101);
      const Merged m = render_two(s1.scene, t, sink, threaded, threaded ? 2 : bands_of(t), lim, lim);
      CHECK_FALSE(m.ok);
      CHECK(sink.ends == 1);
      CHECK_FALSE(sink.ended_ok);
      CHECK(m.st0.failed_limit == FrameLimit::sink);
      CHECK(combine_band_stats(m.st0, m.st1).sink_aborted);
    }
    DYNAMIC_SECTION("core 1's slots are too small for its bands, " << threaded) {
      RecordingSink sink(t);  // the queue is sized for 1 line, core 1 renders 2
      Core c0(lim), c1(lim);
      const size_t stride = line_bytes(t.format, t.width);
      std::vector<uint8_t> storage(BandQueue::storage_bytes(stride, 1, bands_of(t)));
      BandQueue q(storage.data(), stride, bands_of(t));
      q.start_frame();
      RenderTarget a = t, b = t;
      a.bands = {0, 2, 1};
      b.bands = {1, 2, 1};
      CHECK_FALSE(render_band_producer(c1.r, s1.scene, b, q, &c1.st));
      CHECK(c1.st.sink_aborted);
      CHECK_FALSE(render_band_merged(c0.r, s1.scene, a, q, sink, &c0.st));
      CHECK_FALSE(sink.ended_ok);
    }
  }
  SECTION("the two sets overlap (both {0, 2}): never a complete frame") {
    RecordingSink sink(t);
    const Merged m = render_two(s1.scene, t, sink, true, 2, lim, lim, {0, 2, 1}, {0, 2, 1});
    CHECK_FALSE(m.ok);
    CHECK(sink.ends == 1);
    CHECK_FALSE(sink.ended_ok);
  }
  SECTION("core 1 renders every band: never a complete frame") {
    RecordingSink sink(t);
    const Merged m = render_two(s1.scene, t, sink, false, bands_of(t), lim, lim, {0, 2, 1}, {0, 1, 1});
    CHECK_FALSE(m.ok);
    CHECK_FALSE(sink.ended_ok);
  }
}

TEST_CASE("band queue: consecutive frames reuse the queue") {
  S1 s1(Shading::flat);
  RenderTarget t;
  const RendererLimits lim = limits_for(s1.scene, t);
  const Frame single = render(s1.scene, t, lim);
  Core c0(lim), c1(lim);
  const size_t stride = line_bytes(t.format, t.width);
  std::vector<uint8_t> storage(BandQueue::storage_bytes(stride, 1, 2));
  BandQueueHooks hooks;
  hooks.wait = [](void*) { std::this_thread::yield(); };
  BandQueue q(storage.data(), stride, 2, hooks);
  RenderTarget t0 = t, t1 = t;
  t0.bands = {1, 2, 1};  // core 0 may take the odd bands as well
  t1.bands = {0, 2, 1};
  constexpr int kFrames = 3;
  std::thread core1([&]() {
    uint32_t seen = 0;
    for (int i = 0; i < kFrames; ++i) {
      seen = q.await_frame(seen);
      render_band_producer(c1.r, s1.scene, t1, q, &c1.st);
    }
  });
  for (int i = 0; i < kFrames; ++i) {
    RecordingSink sink(t);
    q.start_frame();
    CHECK(render_band_merged(c0.r, s1.scene, t0, q, sink, &c0.st));
    CHECK(sink.pixels == single.pixels);
  }
  core1.join();
}
