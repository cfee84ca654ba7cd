// Microbenchmarks of the rasterizer (fixel/renderer.hpp) through its public API:
//  - span filling per shading mode and pixel format: one screen-filling quad at 240 x 240,
//    so nearly all of the frame is the span loop (reported per covered pixel);
//  - triangle setup: a grid of tiny triangles that cover about one pixel each, so the frame
//    is dominated by the per-triangle work (collecting, edge setup, activation; reported per
//    triangle).
// Wall-clock ns are machine-dependent; the deterministic counts come from callgrind
// (host_sim/bench/run-benchmarks.sh).
#include <benchmark/benchmark.h>

#include <vector>

#include "fixel/renderer.hpp"
#include "fixel/spec_table.hpp"
#include "model/fixed_convert.hpp"

namespace {

using namespace fixel;

class NullSink final : public LineSink {
 public:
  bool begin_frame(const FrameInfo&) noexcept override { return true; }
  bool write_lines(uint16_t, uint16_t count, const uint8_t* data) noexcept override {
    benchmark::DoNotOptimize(data);
    lines += count;
    return true;
  }
  void end_frame(bool) noexcept override {}
  uint64_t lines = 0;
};

// A mesh in the plane z = 0 (model space, Q4.12), facing +z: an n x n grid of quads spanning
// [-h, h]^2, two triangles each; normals tilted a little so Phong has work to do.
struct Grid {
  std::vector<MeshPosition> pos;
  std::vector<MeshNormal> nrm;
  std::vector<MeshTriangle> tri;
  Mesh mesh;
  Grid(int n, double h) {
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double x = -h + 2 * h * i / n, y = -h + 2 * h * j / n;
        MeshPosition p{};
        to_fixed(x, y, 0.0, p);
        pos.push_back(p);
        MeshNormal q{};
        to_fixed(0.3 * x / h, 0.3 * y / h, 0.9, q);
        nrm.push_back(q);
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto v = static_cast<uint16_t>(j * (n + 1) + i);
        const auto r = static_cast<uint16_t>(n + 1);
        tri.push_back({{v, static_cast<uint16_t>(v + 1), static_cast<uint16_t>(v + r + 1)}});
        tri.push_back({{v, static_cast<uint16_t>(v + r + 1), static_cast<uint16_t>(v + r)}});
      }
    mesh.positions = pos.data();
    mesh.normals = nrm.data();
    mesh.triangles = tri.data();
    mesh.vertex_count = static_cast<uint16_t>(pos.size());
    mesh.triangle_count = static_cast<uint32_t>(tri.size());
  }
};

struct Bench {
  Grid grid;
  SpecTable table{};
  Material mat{};
  SceneObject obj;
  Scene scene;
  RenderTarget target;
  RendererLimits limits;
  std::vector<uint8_t> arena;
  Renderer renderer;
  NullSink sink;

  Bench(int n, double h, Shading mode, PixelFormat format)
      : grid(n, h), renderer(make_limits(grid), nullptr, 0) {
    build_spec_table(32u << 16, table);
    auto q = [](double v) { return to_fixed_sat<Q16_16>(v); };
    mat.ka = {q(0.07), q(0.035), q(0.014)};
    mat.kd = {q(0.7), q(0.35), q(0.14)};
    mat.ks = {q(0.5), q(0.5), q(0.5)};
    mat.shininess_q16 = 32u << 16;
    mat.model = SpecularModel::phong;
    mat.spec = &table;
    obj.mesh = &grid.mesh;
    obj.material = &mat;
    obj.shading = mode;
    obj.model.m[2][3] = Q16_16::from_int(-3);  // 3 units in front of the camera
    scene.objects = &obj;
    scene.object_count = 1;
    scene.camera.focal_px = to_fixed_sat<Q16_16>(120 / 0.41421356);  // 45 degrees over 240 px
    scene.lighting.ambient = {q(0.1), q(0.1), q(0.1)};
    scene.lighting.viewer = Viewer::infinite;
    to_fixed(0, 0, 1, scene.lighting.view_dir);
    scene.lighting.light_count = 1;
    Light& l = scene.lighting.lights[0];
    l.type = LightType::directional;
    l.intensity = {q(1), q(1), q(1)};
    to_fixed(0.57735, 0.57735, 0.57735, l.direction);
    target.format = format;
    limits = make_limits(grid);
    arena.resize(Renderer::arena_bytes(limits));
    renderer = Renderer(limits, arena.data(), arena.size());
  }
  static RendererLimits make_limits(const Grid& g) {
    RendererLimits l;
    l.max_vertices = g.mesh.vertex_count;
    l.max_triangles = g.mesh.triangle_count;
    l.max_active = 254;
    return l;
  }
  RenderStats frame() {
    RenderStats st;
    renderer.render(scene, target, sink, &st);
    return st;
  }
};

void BM_span_fill(benchmark::State& state, Shading mode, PixelFormat format) {
  Bench b(1, 1.5, mode, format);  // 2 triangles, the quad fills the 240 x 240 target
  RenderStats st = b.frame();
  if (st.frame_refused || st.pixels_covered == 0) state.SkipWithError("frame refused or empty");
  for (auto _ : state) st = b.frame();
  state.counters["ns_per_pixel"] = benchmark::Counter(static_cast<double>(st.pixels_covered),
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
  state.counters["pixels"] = st.pixels_covered;
}

void BM_triangle_setup(benchmark::State& state, Shading mode) {
  // 64 x 64 quads over about 100 x 100 pixels: 8192 triangles of about 1.6 pixels, at most
  // 128 on a row (the active list holds 254).
  Bench b(64, 0.62, mode, PixelFormat::rgb565_be);
  RenderStats st = b.frame();
  if (st.frame_refused || st.triangles_drawn == 0) state.SkipWithError("frame refused or empty");
  for (auto _ : state) st = b.frame();
  state.counters["ns_per_triangle"] = benchmark::Counter(static_cast<double>(st.triangles_in),
                                                         benchmark::Counter::kIsIterationInvariantRate |
                                                             benchmark::Counter::kInvert);
  state.counters["triangles"] = st.triangles_in;
  state.counters["pixels"] = st.pixels_covered;
  state.counters["dropped"] = st.capacity_dropped;
}

}  // namespace

BENCHMARK_CAPTURE(BM_span_fill, flat_rgb565, Shading::flat, PixelFormat::rgb565_be);
BENCHMARK_CAPTURE(BM_span_fill, gouraud_rgb565, Shading::gouraud, PixelFormat::rgb565_be);
BENCHMARK_CAPTURE(BM_span_fill, phong_rgb565, Shading::phong, PixelFormat::rgb565_be);
BENCHMARK_CAPTURE(BM_span_fill, gouraud_rgb888, Shading::gouraud, PixelFormat::rgb888);
BENCHMARK_CAPTURE(BM_span_fill, phong_rgb888, Shading::phong, PixelFormat::rgb888);
BENCHMARK_CAPTURE(BM_span_fill, gouraud_xrgb8888, Shading::gouraud, PixelFormat::xrgb8888);
BENCHMARK_CAPTURE(BM_span_fill, gouraud_rgb666, Shading::gouraud, PixelFormat::rgb666);
BENCHMARK_CAPTURE(BM_span_fill, gouraud_grey4, Shading::gouraud, PixelFormat::grey4);
BENCHMARK_CAPTURE(BM_span_fill, gouraud_mono1, Shading::gouraud, PixelFormat::mono1);
BENCHMARK_CAPTURE(BM_span_fill, phong_mono1, Shading::phong, PixelFormat::mono1);
BENCHMARK_CAPTURE(BM_triangle_setup, flat, Shading::flat);
BENCHMARK_CAPTURE(BM_triangle_setup, gouraud, Shading::gouraud);
BENCHMARK_CAPTURE(BM_triangle_setup, phong, Shading::phong);
