// The per-frame animation path: one mesh, one renderer and its arena, a new model matrix each
// frame (rotation_y of k/60 turn). 60 frames from one renderer must hash (ChecksumSink) the same
// as 60 renders each by a fresh renderer on a fresh arena (filled with a different garbage
// byte each time, so that nothing may depend on what a previous frame left there).
#include <set>
#include <vector>

#include "fixel/checksum_sink.hpp"
#include "fixel/transform.hpp"
#include "fixel_catch.hpp"
#include "torus_scene.hpp"

using namespace fixel;

namespace {
constexpr int kFrames = 60;

Q16_16 q16(double v) { return rtest::q16(v); }
RgbQ16 grey(double v) { return {q16(v), q16(v), q16(v)}; }

struct Spinning : rtest::TorusScene {
  Mat4<Q16_16> base;
  explicit Spinning(Shading sh) : TorusScene(23, 0.35, sh, {q16(0.3), q16(0.6), q16(0.8)}, 32u << 16) {
    base = compose(rotation_x(Turn::degrees(60)), scaling(q16(mesh->scale)));
    scene.camera = perspective(look_at({q16(0), q16(1), q16(3.5)}, {}, {q16(0), q16(1), q16(0)}), Turn::degrees(45),
                               40, q16(0.1), q16(20));
    scene.lighting = LightingEnv::with_ambient(grey(0.2));
    scene.lighting.add(Light::directional(grey(0.9), {q16(1), q16(1), q16(1)}, LightSpace::world));
  }
  // Frame k: the model turned k/60 of a turn about its Y axis, after the fixed tilt.
  void at(uint32_t k) { obj.model = compose(base, rotation_y(Turn::ratio(k, kFrames))); }
};

uint32_t frame_hash(Renderer& r, const Scene& s, const RenderTarget& t) {
  ChecksumSink sink;
  RenderStats st;
  REQUIRE(r.render(s, t, sink, &st));
  REQUIRE((sink.complete() && sink.in_order() && st.frame_refused == false));
  return sink.hash();
}
}  // namespace

TEST_CASE("animation: 60 frames from one renderer equal 60 renders by fresh renderers") {
  const RenderTarget t{48, 40, PixelFormat::rgb565_be};
  for (Shading sh : {Shading::gouraud, Shading::phong}) {
    Spinning s(sh);
    RendererLimits lim;
    lim.max_width = t.width;
    lim.max_height = t.height;
    lim.max_vertices = s.mesh->mesh.vertex_count;
    lim.max_triangles = s.mesh->mesh.triangle_count;
    std::vector<uint8_t> arena(Renderer::arena_bytes(lim));
    Renderer shared(lim, arena.data(), arena.size());
    REQUIRE(shared.ok());
    std::vector<uint32_t> one;
    for (uint32_t k = 0; k <= kFrames; ++k) {  // frame 60 is frame 0 again (a whole turn)
      s.at(k);
      one.push_back(frame_hash(shared, s.scene, t));
    }
    std::set<uint32_t> distinct;
    for (uint32_t k = 0; k < kFrames; ++k) {
      std::vector<uint8_t> fresh_arena(Renderer::arena_bytes(lim), static_cast<uint8_t>(0x5Au + 37u * k));
      Renderer fresh(lim, fresh_arena.data(), fresh_arena.size());
      s.at(k);
      INFO("frame " << k << " shading " << static_cast<int>(sh));
      REQUIRE(frame_hash(fresh, s.scene, t) == one[k]);
      distinct.insert(one[k]);
    }
    CHECK(one[kFrames] == one[0]);
    CHECK(distinct.size() >= kFrames - 5);  // the model turns (23 segments: no frame repeats in 60)
  }
}
