// DMA-style line output: the renderer renders each band straight into a buffer the caller
// owns (LineBufferRing through DcsPanel::use_line_buffers), and the panel sends it with
// Bus::start_write while the next band renders. Under a simulated asynchronous bus whose
// completions come late and out of step (a pseudo-random delay per write, counted in bus
// steps, completions also arriving while the renderer waits for a buffer), the bytes on the
// wire must equal the blocking path's bit for bit, with 2 and 3 buffers; a buffer must never
// change while in flight (the bus keeps a copy of every started write and compares it at
// completion, then poisons the buffer so that a band not fully re-rendered shows); and a
// failing transfer aborts the frame with the renderer's usual stats.
#include <algorithm>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include "devsim/spi_device.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel/line_buffers.hpp"
#include "fixel/renderer.hpp"
#include "fixel_catch.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"

using namespace fixel;
using namespace fixel::display;
using fixel::devsim::SimBus;
using fixel::devsim::SpiDevice;

namespace {

// Every byte the panel receives, with its D/C level (a change of level is recorded too).
struct WireLog final : SpiDevice {
  std::vector<uint8_t> bytes;
  void reset_line(bool asserted, uint64_t) override { bytes.push_back(asserted ? 0xE1 : 0xE0); }
  void spi_bytes(bool dc_data, const uint8_t* p, size_t n, uint64_t) override {
    bytes.push_back(dc_data ? 0xD1 : 0xD0);
    bytes.insert(bytes.end(), p, p + n);
  }
};

// An asynchronous bus in front of a SimBus: a started write goes on the wire when it
// completes, `delay` bus steps after it started (steps: each start_write and each poll while
// someone waits), completions in start order. Blocking calls complete everything first.
class LateBus final : public Bus {
 public:
  LateBus(SimBus& wire, uint32_t seed, uint32_t max_delay) : wire_(wire), rng_(seed), max_delay_(max_delay) {}

  void write(Dc dc, Rate rate, const uint8_t* p, size_t n) override {
    drain();
    if (status_ == BusStatus::ok) wire_.write(dc, rate, p, n);
  }
  void set_reset(bool asserted) override {
    drain();
    wire_.set_reset(asserted);
  }
  void delay_us(uint32_t us) override { wire_.delay_us(us); }
  void flush() override { drain(); }
  BusStatus status() const override { return status_ != BusStatus::ok ? status_ : wire_.status(); }
  void clear_status() override {
    status_ = BusStatus::ok;
    wire_.clear_status();
  }

  // The k-th completion from now on (0: the next) fails with `s`, and so does every later one.
  void fail_at_completion(uint32_t k, BusStatus s) {
    fail_at_ = completions + k;
    fail_status_ = s;
  }
  void heal() { fail_at_ = UINT64_MAX; }

  uint64_t completions = 0, completions_while_waiting = 0, polls = 0;
  uint64_t idle_polls = 0;  // polls that completed nothing: the wait went on
  uint64_t changed_in_flight = 0;  // started writes whose bytes changed before completing
  size_t max_in_flight = 0;
  std::vector<const uint8_t*> started;  // where each started write's bytes were

 protected:
  void begin_write(Dc dc, Rate rate, const uint8_t* p, size_t n) override {
    step(false);
    const uint32_t d = next_delay();
    queue_.push_back(Pending{dc, rate, p, std::vector<uint8_t>(p, p + n), now_ + d});
    started.push_back(p);
    if (queue_.size() > max_in_flight) max_in_flight = queue_.size();
  }
  void poll() override {
    ++polls;
    const uint64_t before = completions;
    step(true);
    if (completions == before) ++idle_polls;
  }

 private:
  struct Pending {
    Dc dc;
    Rate rate;
    const uint8_t* p;
    std::vector<uint8_t> copy;
    uint64_t due;
  };

  uint32_t next_delay() {
    rng_ = rng_ * 1664525u + 1013904223u;
    return (rng_ >> 16) % (max_delay_ + 1u);
  }
  void step(bool waiting) {
    ++now_;
    while (!queue_.empty() && queue_.front().due <= now_) {
      complete_front();
      if (waiting) ++completions_while_waiting;
    }
  }
  void drain() {
    while (!queue_.empty()) complete_front();
  }
  void complete_front() {
    Pending w = std::move(queue_.front());
    queue_.pop_front();
    if (std::memcmp(w.p, w.copy.data(), w.copy.size()) != 0) ++changed_in_flight;
    if (completions >= fail_at_ && status_ == BusStatus::ok) status_ = fail_status_;
    if (status_ == BusStatus::ok) wire_.write(w.dc, w.rate, w.p, w.copy.size());
    // The buffer is the sink's again: poison it, a band that is not fully rendered shows.
    std::memset(const_cast<uint8_t*>(w.p), 0xA5, w.copy.size());
    ++completions;
    write_done();
  }

  SimBus& wire_;
  uint32_t rng_, max_delay_;
  uint64_t now_ = 0;
  std::deque<Pending> queue_;
  BusStatus status_ = BusStatus::ok;
  uint64_t fail_at_ = UINT64_MAX;
  BusStatus fail_status_ = BusStatus::ok;
};

struct Scene240 {
  host::LoadedScene ls;
  std::unique_ptr<host::CoreScene> cs;
  std::vector<uint8_t> arena;
  Scene240(PixelFormat f, uint16_t band) {
    ls = host::load_scene_and_meshes(std::string(FIXEL_SOURCE_DIR) + "/host_sim/scenes/s1-sphere.json");
    ls.scene.width = 240;
    ls.scene.height = 240;
    ls.scene.format = f;
    cs = host::make_core_scene(ls, f);
    cs->target.band_lines = band;
    cs->limits.max_band_lines = band;
    arena.resize(Renderer::arena_bytes(cs->limits));
  }
  bool render(LineSink& sink, RenderStats& st) {
    Renderer r(cs->limits, arena.data(), arena.size());
    return r.ok() && r.render(cs->scene, cs->target, sink, &st);
  }
};

// The bytes a blocking DcsPanel puts on the wire for one frame (after init).
std::vector<uint8_t> blocking_bytes(Scene240& s, PixelFormat f) {
  WireLog log;
  SimBus wire(log);
  DcsPanel panel(wire, kSt7789_240x240, 1, f);
  REQUIRE(panel.init() == BusStatus::ok);
  RenderStats st;
  REQUIRE(s.render(panel, st));
  return log.bytes;
}

struct Ring {
  std::vector<std::vector<uint8_t>> store;
  std::vector<uint8_t*> ptrs;
  LineBufferRing ring;
  Ring(uint8_t n, size_t bytes)
      : store(n, std::vector<uint8_t>(bytes, 0x5A)), ptrs(pointers(store)), ring(ptrs.data(), n, bytes) {}
  static std::vector<uint8_t*> pointers(std::vector<std::vector<uint8_t>>& s) {
    std::vector<uint8_t*> p;
    for (auto& b : s) p.push_back(b.data());
    return p;
  }
  bool inside(const uint8_t* p) const {
    for (const auto& b : store)
      if (p >= b.data() && p < b.data() + b.size()) return true;
    return false;
  }
};

}  // namespace

TEST_CASE("DMA line buffers: late, out-of-step completions give the blocking path's bytes", "[dcs][dma]") {
  for (const PixelFormat f : {PixelFormat::rgb565_be, PixelFormat::rgb666}) {
    for (const uint16_t band : {uint16_t{1}, uint16_t{4}}) {
      Scene240 s(f, band);
      const std::vector<uint8_t> want = blocking_bytes(s, f);
      const size_t stride = line_bytes(f, 240);
      REQUIRE(want.size() > 240u * stride);
      for (const uint8_t buffers : {uint8_t{2}, uint8_t{3}}) {
        for (const uint32_t seed : {1u, 77u}) {
          INFO(pixel_format_name(f) << " band " << band << ", " << int(buffers) << " buffers, seed " << seed);
          WireLog log;
          SimBus wire(log);
          LateBus bus(wire, seed, 6u * band);  // steps: a band starts `band` writes
          DcsPanel panel(bus, kSt7789_240x240, 1, f);
          REQUIRE(panel.init() == BusStatus::ok);
          Ring r(buffers, band * stride);
          panel.use_line_buffers(&r.ring);
          RenderStats st;
          REQUIRE(s.render(panel, st));
          CHECK(log.bytes == want);
          CHECK(bus.changed_in_flight == 0);
          CHECK_FALSE(bus.busy());
          // Every line went out of a caller's buffer, started (not copied), and the ring was used
          // in full: every buffer was in flight at once (more lines than all but one hold), and
          // buffers were waited for, some over several polls.
          REQUIRE(bus.started.size() == 240u);
          size_t outside = 0;
          for (const uint8_t* p : bus.started) outside += r.inside(p) ? 0u : 1u;
          CHECK(outside == 0);
          CHECK(bus.max_in_flight > size_t{buffers - 1u} * band);
          CHECK(bus.max_in_flight <= size_t{buffers} * band);
          CHECK(bus.completions_while_waiting > 0);
          CHECK(bus.idle_polls > 0);
        }
      }
    }
  }
}

TEST_CASE("DMA line buffers: a ring too small for the band falls back to the blocking path", "[dcs][dma]") {
  Scene240 s(PixelFormat::rgb565_be, 4);
  const std::vector<uint8_t> want = blocking_bytes(s, PixelFormat::rgb565_be);
  WireLog log;
  SimBus wire(log);
  LateBus bus(wire, 5, 6);
  DcsPanel panel(bus, kSt7789_240x240, 1);
  REQUIRE(panel.init() == BusStatus::ok);
  Ring r(2, 240 * 2);  // one line, the band is four
  panel.use_line_buffers(&r.ring);
  RenderStats st;
  REQUIRE(s.render(panel, st));
  CHECK(log.bytes == want);
  CHECK(bus.started.empty());
}

TEST_CASE("DMA line buffers: a failing transfer aborts the frame, the next frame is whole", "[dcs][dma]") {
  Scene240 s(PixelFormat::rgb565_be, 1);
  const std::vector<uint8_t> want = blocking_bytes(s, PixelFormat::rgb565_be);
  for (const uint8_t buffers : {uint8_t{2}, uint8_t{3}}) {
    INFO(int(buffers) << " buffers");
    WireLog log;
    SimBus wire(log);
    LateBus bus(wire, 9, 4);
    DcsPanel panel(bus, kSt7789_240x240, 1);
    REQUIRE(panel.init() == BusStatus::ok);
    Ring r(buffers, 240 * 2);
    panel.use_line_buffers(&r.ring);
    bus.fail_at_completion(57, BusStatus::disconnected);
    RenderStats st;
    CHECK_FALSE(s.render(panel, st));
    CHECK(st.sink_aborted);
    CHECK(st.failed_limit == FrameLimit::sink);
    CHECK_FALSE(st.frame_refused);
    CHECK(panel.last_status() == BusStatus::disconnected);
    CHECK_FALSE(bus.busy());  // end_frame(false) waited for the transfers in flight
    CHECK(bus.changed_in_flight == 0);
    // Found at the next wait for a buffer or the next band's start: a few lines later at most.
    CHECK(bus.started.size() >= 58u);
    CHECK(bus.started.size() <= 58u + buffers + 1u);

    bus.heal();
    log.bytes.clear();
    RenderStats st2;
    REQUIRE(s.render(panel, st2));
    CHECK(panel.last_status() == BusStatus::ok);
    // The frame (from its window commands on) is the blocking frame's tail.
    REQUIRE(log.bytes.size() < want.size());
    CHECK(std::equal(log.bytes.begin(), log.bytes.end(), want.end() - static_cast<long>(log.bytes.size())));
    CHECK(bus.changed_in_flight == 0);
  }
}
