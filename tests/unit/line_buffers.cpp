// The renderer's side of caller-owned line buffers (LineSink::acquire_lines, LineBufferRing):
// a sink that offers poisoned buffers gets every band rendered into the buffer it offered,
// handed back with the same pointer, and the same frame as the renderer's own band buffer
// gives, in every band height (a short last band too) and in formats of 1 to 32 bits; a
// false acquire_lines aborts the frame through the renderer's sink-abort path.
#include <string>
#include <vector>

#include "fixel/framebuffer.hpp"
#include "fixel/line_buffers.hpp"
#include "fixel/renderer.hpp"
#include "fixel_catch.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"

using namespace fixel;

namespace {

// Offers the ring's buffers in turn, each filled with 0xA5 first; copies the bands it gets
// into a frame. fail_at: the acquire_lines call (0-based) that returns false.
struct RingSink final : LineSink {
  LineBufferRing& ring;
  std::vector<uint8_t> frame;
  FrameInfo info{};
  uint8_t* offered = nullptr;
  uint16_t offered_y = 0, offered_count = 0;
  int acquires = 0, writes = 0, ends = 0, fail_at = -1, mismatched = 0;
  bool ended_ok = false;
  explicit RingSink(LineBufferRing& r) : ring(r) {}

  bool begin_frame(const FrameInfo& i) noexcept override {
    info = i;
    frame.assign(info.stride * info.height, 0);
    return true;
  }
  bool acquire_lines(uint16_t y, uint16_t count, uint8_t** buffer) noexcept override {
    if (acquires++ == fail_at) return false;
    offered = ring.next();
    std::fill(offered, offered + ring.bytes_each(), uint8_t{0xA5});
    offered_y = y;
    offered_count = count;
    *buffer = offered;
    return true;
  }
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override {
    ++writes;
    if (data != offered || y != offered_y || count != offered_count) ++mismatched;
    std::copy(data, data + count * info.stride, frame.begin() + static_cast<long>(y * info.stride));
    ring.submit(static_cast<uint32_t>(writes));  // no transport: done at once
    offered = nullptr;
    return true;
  }
  void end_frame(bool ok) noexcept override {
    ++ends;
    ended_ok = ok;
  }
};

struct SmallScene {
  host::LoadedScene ls;
  std::unique_ptr<host::CoreScene> cs;
  SmallScene(PixelFormat f, uint16_t w, uint16_t h, uint16_t band) {
    ls = host::load_scene_and_meshes(std::string(FIXEL_SOURCE_DIR) + "/host_sim/scenes/s1-sphere.json");
    ls.scene.width = w;
    ls.scene.height = h;
    ls.scene.format = f;
    cs = host::make_core_scene(ls, f);
    cs->target.band_lines = band;
    cs->limits.max_band_lines = band;
  }
};

}  // namespace

TEST_CASE("bands are rendered into the sink's own buffers, the same frame as the arena's", "[line_buffers]") {
  const uint16_t w = 64, h = 47;  // 47 rows: the last band of 2, 3 or 4 is short
  for (const PixelFormat f : {PixelFormat::rgb565_be, PixelFormat::rgb666, PixelFormat::xrgb8888,
                              PixelFormat::grey4, PixelFormat::mono1}) {
    for (const uint16_t band : {uint16_t{1}, uint16_t{3}, uint16_t{4}}) {
      INFO(pixel_format_name(f) << " band " << band);
      SmallScene s(f, w, h, band);
      std::vector<uint8_t> arena(Renderer::arena_bytes(s.cs->limits));
      Renderer r(s.cs->limits, arena.data(), arena.size());
      REQUIRE(r.ok());
      const size_t stride = line_bytes(f, w);
      std::vector<uint8_t> want(stride * h);
      FramebufferSink fb(want.data(), w, h, f, stride);
      RenderStats st_fb;
      REQUIRE(r.render(s.cs->scene, s.cs->target, fb, &st_fb));

      std::vector<std::vector<uint8_t>> store(3, std::vector<uint8_t>(band * stride));
      uint8_t* ptrs[3] = {store[0].data(), store[1].data(), store[2].data()};
      LineBufferRing ring(ptrs, 3, band * stride);
      REQUIRE(ring.ok());
      RingSink sink(ring);
      RenderStats st;
      REQUIRE(r.render(s.cs->scene, s.cs->target, sink, &st));
      CHECK(sink.frame == want);
      CHECK(sink.mismatched == 0);
      CHECK(sink.writes == (h + band - 1) / band);
      CHECK(sink.acquires == sink.writes);
      CHECK(st.pixels_covered == st_fb.pixels_covered);
      CHECK(st.pixels_covered > 100);
    }
  }
}

TEST_CASE("a sink that cannot give a buffer aborts the frame", "[line_buffers]") {
  SmallScene s(PixelFormat::rgb565_be, 64, 48, 2);
  std::vector<uint8_t> arena(Renderer::arena_bytes(s.cs->limits));
  Renderer r(s.cs->limits, arena.data(), arena.size());
  std::vector<uint8_t> a(2 * 128), b(2 * 128);
  uint8_t* ptrs[2] = {a.data(), b.data()};
  LineBufferRing ring(ptrs, 2, a.size());
  RingSink sink(ring);
  sink.fail_at = 5;
  RenderStats st;
  CHECK_FALSE(r.render(s.cs->scene, s.cs->target, sink, &st));
  CHECK(st.sink_aborted);
  CHECK(st.failed_limit == FrameLimit::sink);
  CHECK_FALSE(st.frame_refused);
  CHECK(sink.writes == 5);  // the bands before the failed one, nothing after
  CHECK(sink.ends == 1);
  CHECK_FALSE(sink.ended_ok);
}

TEST_CASE("LineBufferRing hands its buffers out in turn with their tickets", "[line_buffers]") {
  uint8_t a[4], b[4], c[4];
  uint8_t* ptrs[3] = {a, b, c};
  LineBufferRing ring(ptrs, 3, 4);
  REQUIRE(ring.ok());
  CHECK(ring.next() == a);
  CHECK(ring.next_ticket() == 0);
  ring.submit(7);
  CHECK(ring.next() == b);
  ring.submit(9);
  ring.submit(12);
  CHECK(ring.next() == a);
  CHECK(ring.next_ticket() == 7);
  CHECK(ring.owns(c));
  CHECK_FALSE(ring.owns(a + 1));
  uint8_t* one[1] = {a};
  CHECK_FALSE(LineBufferRing(one, 1, 4).ok());
  uint8_t* with_null[2] = {a, nullptr};
  CHECK_FALSE(LineBufferRing(with_null, 2, 4).ok());
}
