// See scene_blob.hpp. The order of the fields is the reader's (firmware/common/scene_blob.cpp);
// tests/unit/scene_blob.cpp renders both sides of a round trip and compares the frames.
#include "src/scene_blob.hpp"

#include <cstdint>
#include <stdexcept>

namespace fixel::host {
namespace {

constexpr std::uint32_t kMagic = 0x31535846u;  // "FXS1"
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kEndMark = 0x21444E45u;  // "END!"

class Writer {
 public:
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void u16(std::uint16_t v) {
    out_.push_back(static_cast<char>(v & 0xFFu));
    out_.push_back(static_cast<char>(v >> 8));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void align4() {
    while (out_.size() % 4 != 0) out_.push_back(0);
  }
  template <typename Q>
  void q(Q v) { i32(v.raw); }
  void rgb(const fixel::RgbQ16& c) { q(c.r), q(c.g), q(c.b); }
  template <typename Q>
  void vec(const fixel::Vec3<Q>& v) { q(v.x), q(v.y), q(v.z); }
  void affine(const fixel::Mat4<fixel::Q16_16>& m) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) q(m.m[r][c]);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

void write_target_and_limits(Writer& w, const CoreScene& cs) {
  const fixel::RenderTarget& t = cs.target;
  for (std::uint32_t v : {std::uint32_t{t.width}, std::uint32_t{t.height}, static_cast<std::uint32_t>(t.format),
                          std::uint32_t{t.dither}, std::uint32_t{t.band_lines}, std::uint32_t{t.affine}})
    w.u32(v);
  const fixel::RendererLimits& l = cs.limits;
  for (std::uint32_t v : {std::uint32_t{l.max_width}, std::uint32_t{l.max_height}, std::uint32_t{l.max_band_lines},
                          std::uint32_t{l.max_bytes_per_pixel}, l.max_vertices, l.max_triangles,
                          std::uint32_t{l.max_active}, std::uint32_t{l.max_pending}, std::uint32_t{l.max_objects},
                          std::uint32_t{l.compact_cache}, std::uint32_t{l.shade_cache}})
    w.u32(v);
}

void write_camera_and_lights(Writer& w, const fixel::Scene& s) {
  w.u32(s.background.r), w.u32(s.background.g), w.u32(s.background.b);
  w.affine(s.camera.view);
  w.q(s.camera.focal_px), w.q(s.camera.near_plane), w.q(s.camera.far_plane);
  const fixel::LightingEnv& env = s.lighting;
  w.rgb(env.ambient);
  w.u32(env.light_count);
  w.u32(static_cast<std::uint32_t>(env.viewer));
  w.vec(env.view_dir);
  for (int i = 0; i < env.light_count; ++i) {
    const fixel::Light& l = env.lights[i];
    w.u32(static_cast<std::uint32_t>(l.type));
    w.rgb(l.intensity);
    w.vec(l.direction);
    w.vec(l.position);
    w.q(l.kc), w.q(l.kl), w.q(l.kq), w.q(l.spot_cos_cutoff);
    w.u32(l.spot_exponent);
  }
}

void write_mesh(Writer& w, const fixel::Mesh& m) {
  w.u32(m.vertex_count), w.u32(m.triangle_count), w.u32(m.normals != nullptr);
  for (std::uint32_t i = 0; i < m.vertex_count; ++i)
    w.i16(m.positions[i].x.raw), w.i16(m.positions[i].y.raw), w.i16(m.positions[i].z.raw);
  w.align4();
  if (m.normals) {
    for (std::uint32_t i = 0; i < m.vertex_count; ++i)
      w.i16(m.normals[i].x.raw), w.i16(m.normals[i].y.raw), w.i16(m.normals[i].z.raw);
    w.align4();
  }
  for (std::uint32_t i = 0; i < m.triangle_count; ++i)
    for (std::uint16_t v : m.triangles[i].v) w.u16(v);
  w.align4();
}

template <typename T>
std::uint32_t index_in(const std::vector<T>& all, const T* p, const char* what) {
  for (size_t i = 0; i < all.size(); ++i)
    if (&all[i] == p) return static_cast<std::uint32_t>(i);
  throw std::logic_error(std::string("serialize_core_scene: an object's ") + what + " is not the scene's own");
}

}  // namespace

std::string serialize_core_scene(const CoreScene& cs) {
  Writer w;
  w.u32(kMagic), w.u32(kVersion);
  write_target_and_limits(w, cs);
  write_camera_and_lights(w, cs.scene);
  w.u32(static_cast<std::uint32_t>(cs.materials.size()));
  for (const fixel::Material& m : cs.materials) {
    w.rgb(m.ka), w.rgb(m.kd), w.rgb(m.ks), w.rgb(m.ie);
    w.u32(m.shininess_q16);
    w.u32(static_cast<std::uint32_t>(m.model));
    w.u32(m.spec != nullptr);
  }
  w.u32(static_cast<std::uint32_t>(cs.meshes.size()));
  for (const fixel::Mesh& m : cs.meshes) write_mesh(w, m);
  w.u32(static_cast<std::uint32_t>(cs.objects.size()));
  for (const fixel::SceneObject& o : cs.objects) {
    w.u32(index_in(cs.meshes, o.mesh, "mesh"));
    w.u32(index_in(cs.materials, o.material, "material"));
    w.affine(o.model);
    w.u32(static_cast<std::uint32_t>(o.shading));
    w.u32(o.cull_backfaces);
  }
  w.u32(kEndMark);
  return w.take();
}

}  // namespace fixel::host
