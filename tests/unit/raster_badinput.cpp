// Bad input gives defined behaviour with a counted diagnostic: out-of-range indices,
// degenerate triangles, zero normals, capacity overflow, refused frames, an aborting sink.
// Also band mode and the checksum sink.
#include <vector>

#include "fixel/checksum_sink.hpp"
#include "fixel_catch.hpp"
#include "raster_support.hpp"

using namespace rtest;

namespace {

constexpr int kW = 40, kH = 30;

RenderTarget target(PixelFormat f = PixelFormat::rgb888) {
  RenderTarget t;
  t.width = kW;
  t.height = kH;
  t.format = f;
  return t;
}

// Records the calls a renderer makes.
class RecordingSink final : public LineSink {
 public:
  int begins = 0, ends = 0, fail_at_line = -1;
  bool last_ok = false;
  std::vector<std::pair<int, int>> bands;
  bool begin_frame(const FrameInfo&) noexcept override {
    ++begins;
    return true;
  }
  bool write_lines(uint16_t y, uint16_t count, const uint8_t*) noexcept override {
    bands.emplace_back(y, count);
    return fail_at_line < 0 || y + count <= fail_at_line;
  }
  void end_frame(bool ok) noexcept override {
    ++ends;
    last_ok = ok;
  }
};

struct Setup {
  std::vector<MeshPosition> pos;
  std::vector<MeshNormal> nrm;
  std::vector<MeshTriangle> tris;
  Mesh mesh;
  std::unique_ptr<OwnedMaterial> mat = make_material(rgb(0.2, 0.2, 0.2), rgb(0.8, 0.8, 0.8), rgb(0.3, 0.3, 0.3), 20);
  SceneObject obj;
  Scene scene;
  Setup() {
    // A 1 x 1 quad at z = -2 (Q4.12 positions), normals toward +Z.
    const int16_t h = 4096 / 2;
    for (auto [x, y] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}})
      pos.push_back({Q4_12::from_raw(x), Q4_12::from_raw(y), Q4_12::from_raw(0)});
    nrm.assign(4, {Q1_15::zero(), Q1_15::zero(), Q1_15::from_raw(32767)});
    tris = {{{0, 1, 2}}, {{0, 2, 3}}};
    refresh();
    obj.model = translate_scale(0, 0, -2, 1);
    obj.material = &mat->m;
    obj.shading = Shading::phong;
    scene.objects = &obj;
    scene.object_count = 1;
    scene.camera = eye_camera(kH);
    const LookAt la = look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    scene.lighting = lighting(rgb(0.1, 0.1, 0.1), {directional(la, {0.3, 0.4, 1})});
  }
  void refresh() {
    mesh.positions = pos.data();
    mesh.normals = nrm.empty() ? nullptr : nrm.data();
    mesh.triangles = tris.data();
    mesh.vertex_count = static_cast<uint16_t>(pos.size());
    mesh.triangle_count = static_cast<uint32_t>(tris.size());
    obj.mesh = &mesh;
  }
};

void check_accounting(const RenderStats& s) {
  CHECK(s.triangles_in == s.triangles_culled + s.triangles_drawn + s.bad_index + s.capacity_dropped);
  CHECK(s.pixels_shaded == s.pixels_covered);
}

}  // namespace

TEST_CASE("out-of-range indices are skipped and counted") {
  Setup s;
  const Frame good = render(s.scene, target());
  s.tris.push_back({{0, 1, 7}});
  s.tris.push_back({{65535, 0, 1}});
  s.refresh();
  const Frame f = render(s.scene, target());
  REQUIRE(f.ok);
  CHECK(f.stats.bad_index == 2);
  CHECK(f.stats.triangles_in == 4);
  CHECK(f.pixels == good.pixels);
  check_accounting(f.stats);
}

TEST_CASE("degenerate and zero-area triangles cover nothing and are counted") {
  Setup s;
  s.tris = {{{0, 0, 1}}, {{0, 1, 1}}, {{2, 2, 2}}};
  s.pos.push_back({Q4_12::from_raw(0), Q4_12::from_raw(0), Q4_12::from_raw(0)});  // collinear with 0, 2
  s.tris.push_back({{0, 4, 2}});
  s.refresh();
  const Frame f = render(s.scene, target());
  REQUIRE(f.ok);
  CHECK(f.stats.degenerate == 4);
  CHECK(f.stats.pixels_covered == 0);
  check_accounting(f.stats);
}

TEST_CASE("zero-length normals fall back to the face normal, counted") {
  Setup s;
  const Frame good = render(s.scene, target());
  s.nrm[1] = {Q1_15::zero(), Q1_15::zero(), Q1_15::zero()};
  s.refresh();
  const Frame f = render(s.scene, target());
  REQUIRE(f.ok);
  CHECK(f.stats.zero_normals >= 1);
  CHECK(f.stats.pixels_covered == good.stats.pixels_covered);
  // The face normal is +Z too, so the picture is the same.
  CHECK(f.pixels == good.pixels);
  // No normals at all: the face normal everywhere.
  s.nrm.clear();
  s.refresh();
  const Frame g = render(s.scene, target());
  REQUIRE(g.ok);
  CHECK(g.pixels == good.pixels);
}

TEST_CASE("more active triangles than the capacity are rendered in groups: the same frame") {
  S1 s1(Shading::gouraud, 64);
  RenderTarget t = target();
  t.width = 64;
  t.height = 64;
  RendererLimits wide;
  wide.max_active = 254;
  const Frame all = render(s1.scene, t, wide);
  REQUIRE(all.ok);
  RendererLimits lim;
  lim.max_active = 4;  // raised to kMaxPieces (7): still far below the rows' needs
  const Frame f = render(s1.scene, t, lim);
  REQUIRE(f.ok);
  CHECK(f.stats.capacity_dropped == 0);
  CHECK(f.stats.active_peak > 7u);  // the rows' needs, not the list's size
  CHECK(f.stats.active_peak == all.stats.active_peak);
  CHECK(f.stats.pixels_covered == all.stats.pixels_covered);
  CHECK(f.stats.pixels_shaded == f.stats.pixels_covered);
  CHECK(f.pixels == all.pixels);
  CHECK(f.stats.failed_limit == FrameLimit::none);
  check_accounting(f.stats);
}

TEST_CASE("frames the limits or the camera cannot hold are refused before any output") {
  Setup s;
  RendererLimits lim;
  lim.max_width = 20;  // too narrow for the 40-pixel target
  lim.max_height = kH;
  lim.max_vertices = 4;
  lim.max_triangles = 2;
  std::vector<uint8_t> arena(Renderer::arena_bytes(lim));
  Renderer r(lim, arena.data(), arena.size());
  REQUIRE(r.ok());
  RecordingSink sink;
  RenderStats st;
  CHECK_FALSE(r.render(s.scene, target(), sink, &st));
  CHECK(st.frame_refused);
  CHECK(st.failed_limit == FrameLimit::max_width);
  CHECK(st.limit_value == 20u);
  CHECK(st.needed == target().width);
  char text[96];
  describe_failure(st, text, sizeof text);
  CHECK(std::string(text) == "max_width is 20, the scene needs " + std::to_string(target().width));
  CHECK(sink.begins == 0);
  // Too small an arena.
  Renderer small(lim, arena.data(), arena.size() / 2);
  CHECK_FALSE(small.ok());
  RenderTarget t20 = target();
  t20.width = 20;
  CHECK_FALSE(small.render(s.scene, t20, sink, &st));
  CHECK(st.frame_refused);
  CHECK(st.failed_limit == FrameLimit::arena);
  CHECK(st.limit_value == arena.size() / 2);
  CHECK(st.needed == Renderer::arena_bytes(lim));
  describe_failure(st, text, sizeof text);
  CHECK(std::string(text) == "the arena is " + std::to_string(arena.size() / 2) + " bytes, the limits need " +
                                 std::to_string(Renderer::arena_bytes(lim)));
  char tiny[8];
  CHECK(describe_failure(st, tiny, sizeof tiny) == 7u);  // truncated, terminated
  CHECK(std::string(tiny) == "the are");
  // Bad cameras: near <= 0, far <= near; a missing material; too many vertices.
  Renderer ok(lim, arena.data(), arena.size());
  Scene bad = s.scene;
  bad.camera.near_plane = Q16_16::zero();
  CHECK_FALSE(ok.render(bad, t20, sink, &st));
  CHECK(st.frame_refused);
  CHECK(st.failed_limit == FrameLimit::camera);
  bad = s.scene;
  bad.camera.far_plane = bad.camera.near_plane;
  CHECK_FALSE(ok.render(bad, t20, sink, &st));
  SceneObject no_mat = s.obj;
  no_mat.material = nullptr;
  bad = s.scene;
  bad.objects = &no_mat;
  CHECK_FALSE(ok.render(bad, t20, sink, &st));
  CHECK(st.failed_limit == FrameLimit::scene);
  s.pos.push_back(s.pos[0]);
  s.refresh();
  CHECK_FALSE(ok.render(s.scene, t20, sink, &st));
  CHECK(st.frame_refused);
  CHECK(st.failed_limit == FrameLimit::max_vertices);
  CHECK(st.limit_value == 4u);
  CHECK(st.needed == 5u);
  CHECK(sink.begins == 0);
}

TEST_CASE("a sink that fails stops the frame") {
  Setup s;
  RendererLimits lim;
  lim.max_width = kW;
  lim.max_height = kH;
  lim.max_vertices = 4;
  lim.max_triangles = 2;
  std::vector<uint8_t> arena(Renderer::arena_bytes(lim));
  Renderer r(lim, arena.data(), arena.size());
  RecordingSink sink;
  sink.fail_at_line = 10;
  RenderStats st;
  CHECK_FALSE(r.render(s.scene, target(), sink, &st));
  CHECK(st.sink_aborted);
  CHECK(st.failed_limit == FrameLimit::sink);
  CHECK(sink.ends == 1);
  CHECK_FALSE(sink.last_ok);
  CHECK(sink.bands.size() == 11);  // lines 0..10, the last one refused
}

TEST_CASE("band mode delivers the same frame in bands of N lines") {
  Setup s;
  for (PixelFormat fmt : {PixelFormat::rgb565_be, PixelFormat::grey4, PixelFormat::mono1}) {
    RenderTarget t1 = target(fmt), t8 = target(fmt);
    t8.band_lines = 8;
    RendererLimits lim;
    lim.max_band_lines = 8;
    const Frame a = render(s.scene, t1, lim);
    const Frame b = render(s.scene, t8, lim);
    REQUIRE(a.ok);
    REQUIRE(b.ok);
    CHECK(a.pixels == b.pixels);
    // Band calls: 8, 8, 8, 6 lines.
    lim.max_width = kW;
    lim.max_height = kH;
    lim.max_vertices = 4;
    lim.max_triangles = 2;
    std::vector<uint8_t> arena(Renderer::arena_bytes(lim));
    Renderer r(lim, arena.data(), arena.size());
    RecordingSink sink;
    RenderStats st;
    REQUIRE(r.render(s.scene, t8, sink, &st));
    REQUIRE(sink.bands.size() == 4);
    CHECK(sink.bands[0] == std::pair<int, int>{0, 8});
    CHECK(sink.bands[3] == std::pair<int, int>{24, 6});
    // Checksums agree between band sizes, and differ for a different picture.
    ChecksumSink c1, c8;
    REQUIRE(r.render(s.scene, t1, c1, &st));
    REQUIRE(r.render(s.scene, t8, c8, &st));
    CHECK(c1.complete());
    CHECK(c8.complete());
    CHECK(c1.hash() == c8.hash());
    Scene other = s.scene;
    other.background = {200, 200, 200};
    ChecksumSink c2;
    REQUIRE(r.render(other, t1, c2, &st));
    CHECK(c2.hash() != c1.hash());
  }
}

TEST_CASE("describe_failure names an option of fixel/config.hpp the build left out") {
  // The full build has every option, so the renderer never sets these here; the minimal
  // build's refusal is checked on the M0 (qemu.microbit_s1_lines_minimal).
  RenderStats st;
  char text[96];
  st.failed_limit = FrameLimit::shading_compiled_out;
  st.needed = static_cast<uint32_t>(Shading::phong);
  describe_failure(st, text, sizeof text);
  CHECK(std::string(text) == "shading mode phong is compiled out (fixel/config.hpp)");
  st.failed_limit = FrameLimit::format_compiled_out;
  st.needed = static_cast<uint32_t>(PixelFormat::grey4);
  describe_failure(st, text, sizeof text);
  CHECK(std::string(text) == "pixel format grey4 is compiled out (fixel/config.hpp)");
  st.failed_limit = FrameLimit::max_lights;
  st.limit_value = 1;
  st.needed = 2;
  describe_failure(st, text, sizeof text);
  CHECK(std::string(text) == "max_lights is 1, the scene needs 2");
  CHECK(std::string(frame_limit_name(FrameLimit::shading_compiled_out)) == "shading_compiled_out");
  // Every mode and format is compiled in by default.
  for (auto m : {Shading::flat, Shading::gouraud, Shading::phong}) CHECK(shading_compiled_in(m));
  for (int i = 0; i < kPixelFormatCount; ++i) CHECK(pixel_format_compiled_in(static_cast<PixelFormat>(i)));
  CHECK(kMaxLights == 8);
}
