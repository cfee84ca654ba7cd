// Fuzz target raster: the fixed-point renderer (fixel/renderer.hpp) fed arbitrary meshes,
// transforms, cameras, lights, materials and targets. Every number enters through the float
// API boundary (model/fixed_convert.hpp, saturating), so NaN, infinities and huge or tiny
// values arrive as the extreme fixed-point values a host program would produce; indices are
// raw (out of range included), and counts go past the documented capacities.
// Each input is rendered twice, over a black and over a white background; oracles:
//  - the LineSink protocol (line_sink.hpp): one begin/end, bands in order tiling every row,
//    band height within the announced maximum, nothing sent for a refused frame;
//  - the stats (render_stats.hpp): pixels_shaded == pixels_covered <= w * h, and every
//    submitted triangle is culled, drawn, bad_index or capacity_dropped, exactly once;
//  - coverage: the pixels equal in both renders are exactly the covered ones, there are
//    pixels_covered of them, and (unless triangles were dropped for capacity) they are the
//    union of row_span() over the triangles geometry_pass() reports, each of which is
//    oriented and inside the coordinate range raster_triangle.hpp documents;
//  - determinism: both renders shade every covered pixel identically.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "fixel/raster_triangle.hpp"
#include "fixel/renderer.hpp"
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "model/fixed_convert.hpp"

namespace {

using namespace fixel;
using fixel::fuzz::FuzzInput;

template <typename T>
T fx(FuzzInput& in, double scale) {
  return to_fixed_sat<T>(in.number(scale));
}
template <typename T>
Vec3<T> fx3(FuzzInput& in, double scale) {
  const T x = fx<T>(in, scale), y = fx<T>(in, scale), z = fx<T>(in, scale);
  return {x, y, z};
}
RgbQ16 rgb(FuzzInput& in, double scale) {
  const Vec3<Q16_16> v = fx3<Q16_16>(in, scale);
  return {v.x, v.y, v.z};
}

// Records a frame and checks the sink protocol as it goes.
class CheckingSink final : public LineSink {
 public:
  bool begin_frame(const FrameInfo& info) noexcept override {
    FUZZ_CHECK(begins_ == 0, "begin_frame called twice");
    ++begins_;
    info_ = info;
    FUZZ_CHECK(info.max_band_lines >= 1, "max_band_lines is 0");
    FUZZ_CHECK(info.stride >= line_bytes(info.format, info.width), "stride shorter than a line");
    bytes_ = line_bytes(info.format, info.width);
    frame_.assign(bytes_ * info.height, 0);
    return true;
  }
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override {
    FUZZ_CHECK(begins_ == 1 && ends_ == 0, "write_lines outside a frame");
    FUZZ_CHECK(count >= 1 && count <= info_.max_band_lines, "band height outside [1, max_band_lines]");
    FUZZ_CHECK(y == next_y_, "bands not in order or not tiling the rows");
    FUZZ_CHECK(static_cast<uint32_t>(y) + count <= info_.height, "band beyond the last row");
    for (uint16_t i = 0; i < count && bytes_ != 0; ++i)
      std::memcpy(frame_.data() + (y + i) * bytes_, data + i * info_.stride, bytes_);
    next_y_ = static_cast<uint16_t>(y + count);
    return true;
  }
  void end_frame(bool ok) noexcept override {
    FUZZ_CHECK(ends_ == 0, "end_frame called twice");
    ++ends_;
    ok_ = ok;
  }

  int begins_ = 0, ends_ = 0;
  bool ok_ = false;
  uint16_t next_y_ = 0;
  FrameInfo info_{};
  size_t bytes_ = 0;
  std::vector<uint8_t> frame_;
};

struct Mask {
  int w, h;
  std::vector<uint8_t> bits;
  static void add(void* ctx, const GeometryTriangle& t) {
    auto* m = static_cast<Mask*>(ctx);
    const ScreenVertex* v = t.screen.v;
    for (int k = 0; k < 3; ++k)
      FUZZ_CHECK(v[k].x_q4 > -(1 << 15) && v[k].x_q4 < (1 << 15) && v[k].y_q4 > -(1 << 15) &&
                     v[k].y_q4 < (1 << 15),
                 "screen vertex outside the documented |coordinate| < 2^15");
    FUZZ_CHECK(signed_area2(v[0], v[1], v[2]) > 0, "geometry_pass triangle not oriented");
    const TriangleEdges e = make_edges(t.screen);
    int32_t y0 = 0, y1 = 0;
    row_range(t.screen, &y0, &y1);
    for (int32_t y = std::max(y0, 0); y < std::min(y1, m->h); ++y) {
      int32_t xb = 0, xe = 0;
      if (!row_span(e, y, 0, m->w, &xb, &xe)) continue;
      FUZZ_CHECK(xb >= 0 && xe <= m->w && xb < xe, "row_span outside the limits it was given");
      for (int32_t x = xb; x < xe; ++x) m->bits[static_cast<size_t>(y * m->w + x)] = 1;
    }
  }
};

}  // namespace

FIXEL_FUZZ_TARGET(raster) {
  FuzzInput in(data, size);

  // Target and limits (sometimes outside what the renderer accepts).
  RenderTarget target;
  target.width = static_cast<uint16_t>(in.range(1, 48));
  target.height = static_cast<uint16_t>(in.range(1, 48));
  const uint8_t odd = in.u8();
  if (odd == 0xFF) target.width = static_cast<uint16_t>(in.range(0, 2100));
  if (odd == 0xFE) target.height = static_cast<uint16_t>(in.range(0, 8));
  const uint8_t fmt = in.u8();
  target.format = static_cast<PixelFormat>(fmt < 250 ? fmt % kPixelFormatCount : fmt);
  target.dither = in.flag();
  target.affine = in.flag();
  target.band_lines = static_cast<uint16_t>(in.range(0, 4));

  RendererLimits limits;
  limits.max_width = target.width;
  limits.max_height = target.height;
  limits.max_band_lines = static_cast<uint16_t>(in.range(1, 4));
  limits.max_active = static_cast<uint16_t>(in.range(0, 300));
  if (in.u8() == 0xFF) limits.max_width = static_cast<uint16_t>(in.range(0, 64));

  // One mesh shared by up to three objects.
  const uint32_t nv = in.range(0, 40), nt = in.range(0, 80);
  std::vector<MeshPosition> pos(nv);
  std::vector<MeshNormal> nrm(nv);
  std::vector<MeshTriangle> tri(nt);
  const double extent = in.flag() ? 8.0 : 1.0;
  for (auto& p : pos) p = fx3<Q4_12>(in, extent);
  const bool with_normals = in.flag();
  if (with_normals)
    for (auto& n : nrm) n = fx3<Q1_15>(in, 0.7);
  const bool raw_indices = in.flag();
  for (auto& t : tri)
    for (auto& v : t.v) v = raw_indices ? in.u16() : static_cast<uint16_t>(in.u8() % (nv + 1));
  Mesh mesh;
  mesh.positions = pos.data();
  mesh.normals = with_normals ? nrm.data() : nullptr;
  mesh.triangles = tri.data();
  mesh.vertex_count = static_cast<uint16_t>(nv);
  mesh.triangle_count = nt;

  // Materials (with or without a specular table).
  Material mats[2] = {};
  std::unique_ptr<SpecTable> tables[2];
  for (int i = 0; i < 2; ++i) {
    mats[i].ka = rgb(in, 1);
    mats[i].kd = rgb(in, 1);
    mats[i].ks = rgb(in, 1);
    mats[i].ie = rgb(in, 1);
    mats[i].shininess_q16 = in.flag() ? in.u32() : in.range(1u << 16, 2000u << 16);
    mats[i].model = in.flag() ? SpecularModel::blinn : SpecularModel::phong;
    mats[i].spec = nullptr;
    if (in.flag()) {
      tables[i] = std::make_unique<SpecTable>();
      build_spec_table(mats[i].shininess_q16, *tables[i]);
      mats[i].spec = tables[i].get();
    }
  }

  const uint32_t objects = in.range(1, 3);
  SceneObject obj[3];
  uint32_t submitted = 0;
  for (uint32_t i = 0; i < objects; ++i) {
    obj[i].mesh = &mesh;
    obj[i].material = &mats[in.u8() & 1];
    obj[i].shading = static_cast<Shading>(in.u8() % 3);
    obj[i].cull_backfaces = in.flag();
    Mat4<Q16_16> m = Mat4<Q16_16>::identity();
    if (in.flag()) {  // arbitrary affine
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) m.m[r][c] = fx<Q16_16>(in, c == 3 ? 4 : 1);
    } else {  // translate along z, to put the mesh in view or across the near plane
      m.m[2][3] = fx<Q16_16>(in, 4);
    }
    obj[i].model = m;
    submitted += nt;
  }

  Scene scene;
  scene.objects = obj;
  scene.object_count = static_cast<uint16_t>(objects);
  Camera& cam = scene.camera;
  if (in.flag())
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) cam.view.m[r][c] = fx<Q16_16>(in, c == 3 ? 8 : 1);
  else
    cam.view.m[2][3] = Q16_16::from_int(-3);
  if (in.flag()) cam.focal_px = fx<Q16_16>(in, 64);
  if (in.flag()) cam.near_plane = fx<Q16_16>(in, 0.5);
  if (in.flag()) cam.far_plane = fx<Q16_16>(in, 64);

  LightingEnv& lit = scene.lighting;
  lit.ambient = rgb(in, 0.2);
  lit.viewer = in.flag() ? Viewer::local : Viewer::infinite;
  lit.view_dir = {Q2_30::zero(), Q2_30::zero(), Q2_30::one()};
  lit.light_count = static_cast<uint8_t>(in.u8() % 10);  // 9: one past kMaxLights
  for (int i = 0; i < kMaxLights; ++i) {
    Light& l = lit.lights[i];
    l.type = static_cast<LightType>(in.u8() % 3);
    l.intensity = rgb(in, 1);
    l.direction = fx3<Q2_30>(in, 1);
    l.position = fx3<Q16_16>(in, 4);
    l.kc = fx<Q16_16>(in, 1);
    l.kl = fx<Q16_16>(in, 1);
    l.kq = fx<Q16_16>(in, 1);
    l.spot_cos_cutoff = fx<Q2_30>(in, 1);
    l.spot_exponent = static_cast<uint8_t>(in.u32());
  }
  if (in.flag()) lit.view_dir = fx3<Q2_30>(in, 1);  // not necessarily unit

  // Capacity for exactly this scene, or (rarely) less.
  limits.max_vertices = nv * objects;
  limits.max_triangles = nt * objects;
  limits.max_objects = static_cast<uint16_t>(objects);
  const uint8_t capacity = in.u8();
  // Odd: a pending list only max_active long, so the frame takes several passes over the
  // triangles (the image must not change).
  if ((capacity & 1) != 0) limits.max_pending = limits.max_active;
  // Bit 1: a one-slot vertex shading cache, where every vertex of a triangle collides.
  if ((capacity & 2) != 0) limits.shade_cache = 1;
  switch (capacity) {
    case 0xFF: limits.max_vertices /= 2; break;
    case 0xFE: limits.max_triangles /= 2; break;
    case 0xFD: limits.max_objects = 1; break;
    case 0xFC: limits.max_bytes_per_pixel = 1; break;
    default: break;
  }

  // Render over black, then over white.
  CheckingSink sinks[2];
  RenderStats stats[2];
  for (int pass = 0; pass < 2; ++pass) {
    const uint8_t bg = pass == 0 ? 0 : 255;
    scene.background = {bg, bg, bg};
    const size_t arena_size = Renderer::arena_bytes(limits);
    FUZZ_CHECK(arena_size < (size_t{64} << 20), "arena for a 48x48 target beyond 64 MiB");
    std::vector<uint8_t> arena(arena_size);
    Renderer r(limits, arena.data(), arena.size());
    FUZZ_CHECK(r.ok(), "the arena arena_bytes() asked for is not enough");
    const bool delivered = r.render(scene, target, sinks[pass], &stats[pass]);
    const RenderStats& s = stats[pass];
    const CheckingSink& k = sinks[pass];
    FUZZ_CHECK(k.ends_ <= 1 && k.begins_ <= 1, "begin/end_frame more than once");
    if (s.frame_refused) {
      if (std::getenv("FIXEL_FUZZ_VERBOSE")) std::fprintf(stderr, "raster: frame refused\n");
      FUZZ_CHECK(!delivered, "a refused frame reported as delivered");
      FUZZ_CHECK(k.next_y_ == 0, "a refused frame sent lines");
      return;
    }
    FUZZ_CHECK(static_cast<int>(target.format) < kPixelFormatCount, "a frame in an unknown pixel format was rendered");
    FUZZ_CHECK(delivered && k.begins_ == 1 && k.ends_ == 1 && k.ok_, "frame not delivered");
    FUZZ_CHECK(k.info_.width == target.width && k.info_.height == target.height, "frame size differs");
    FUZZ_CHECK(k.next_y_ == target.height, "not every row delivered");
    FUZZ_CHECK(s.pixels_shaded == s.pixels_covered, "pixels_shaded != pixels_covered");
    FUZZ_CHECK(s.pixels_covered <= uint32_t{target.width} * target.height, "more pixels covered than exist");
    FUZZ_CHECK(s.triangles_in == submitted, "triangles_in != triangles submitted");
    FUZZ_CHECK(s.triangles_culled + s.triangles_drawn + s.bad_index + s.capacity_dropped == s.triangles_in,
               "a triangle is not accounted for exactly once");
  }
  FUZZ_CHECK(stats[0].pixels_covered == stats[1].pixels_covered, "coverage depends on the background");
  if (std::getenv("FIXEL_FUZZ_VERBOSE"))
    std::fprintf(stderr, "raster: %ux%u fmt %u: in %u culled %u clipped %u drawn %u bad %u dropped %u covered %u\n",
                 target.width, target.height, static_cast<unsigned>(target.format), stats[0].triangles_in,
                 stats[0].triangles_culled, stats[0].triangles_clipped, stats[0].triangles_drawn,
                 stats[0].bad_index, stats[0].capacity_dropped, stats[0].pixels_covered);

  // Covered = equal in both renders (black vs white differ in every format).
  const int w = target.width, h = target.height;
  const size_t lb = sinks[0].bytes_;
  Mask mask{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * static_cast<size_t>(h), 0)};
  uint32_t same = 0;
  std::vector<uint8_t> covered(mask.bits.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PixelRgb8 a = unpack_pixel(target.format, sinks[0].frame_.data() + static_cast<size_t>(y) * lb, static_cast<uint32_t>(x));
      const PixelRgb8 b = unpack_pixel(target.format, sinks[1].frame_.data() + static_cast<size_t>(y) * lb, static_cast<uint32_t>(x));
      if (a.r == b.r && a.g == b.g && a.b == b.b) {
        ++same;
        covered[static_cast<size_t>(y * w + x)] = 1;
      }
    }
  FUZZ_CHECK(same == stats[0].pixels_covered, "pixels equal over both backgrounds != pixels_covered");

  RenderStats gs;
  const bool geo = geometry_pass(scene, target, &Mask::add, &mask, &gs);
  FUZZ_CHECK(geo, "geometry_pass refused a frame render() accepted");
  FUZZ_CHECK(gs.triangles_in == stats[0].triangles_in && gs.bad_index == stats[0].bad_index,
             "geometry_pass counts differ from render()");
  if (stats[0].capacity_dropped == 0)
    FUZZ_CHECK(mask.bits == covered, "covered pixels differ from the union of the triangles' spans");
  else
    for (size_t i = 0; i < covered.size(); ++i)
      FUZZ_CHECK(!covered[i] || mask.bits[i], "a pixel covered outside every triangle");
}
