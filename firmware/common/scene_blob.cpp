// See scene_blob.hpp. Every field is a little-endian 32-bit word except the mesh arrays
// (16-bit values, each array padded to a multiple of 4 bytes); a read past the end or an
// out-of-range count stops the decode with an error instead of reading on.
#include "scene_blob.hpp"

namespace fw::blob {
namespace {

class Reader {
 public:
  Reader(const uint8_t* p, size_t n) : p_(p), left_(n) {}
  bool ok() const { return ok_; }
  uint32_t u32() {
    if (!take(4)) return 0;
    const uint8_t* b = p_ - 4;
    return uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
  }
  int32_t i32() { return static_cast<int32_t>(u32()); }
  uint16_t u16() {
    if (!take(2)) return 0;
    const uint8_t* b = p_ - 2;
    return static_cast<uint16_t>(b[0] | b[1] << 8);
  }
  int16_t i16() { return static_cast<int16_t>(u16()); }
  void align4(size_t written) {
    if (written % 4 != 0) take(4 - written % 4);
  }
  fixel::Q16_16 q16() { return fixel::Q16_16::from_raw(i32()); }
  fixel::Q2_30 q30() { return fixel::Q2_30::from_raw(i32()); }
  fixel::RgbQ16 rgb() {
    fixel::RgbQ16 c;
    c.r = q16();
    c.g = q16();
    c.b = q16();
    return c;
  }
  fixel::Vec3<fixel::Q16_16> vec_q16() { return {q16(), q16(), q16()}; }
  fixel::Vec3<fixel::Q2_30> vec_q30() { return {q30(), q30(), q30()}; }
  fixel::Mat4<fixel::Q16_16> affine() {  // rows 0..2, 4 columns; row 3 is 0 0 0 1
    auto m = fixel::Mat4<fixel::Q16_16>::identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m.m[r][c] = q16();
    return m;
  }

 private:
  bool take(size_t n) {
    if (!ok_ || left_ < n) {
      ok_ = false;
      return false;
    }
    p_ += n;
    left_ -= n;
    return true;
  }
  const uint8_t* p_;
  size_t left_;
  bool ok_ = true;
};

class Pool {
 public:
  Pool(uint8_t* p, size_t n) : base_(p), size_(n) {}
  template <typename T>
  T* alloc(size_t count) {
    const size_t at = (used_ + alignof(T) - 1) / alignof(T) * alignof(T);
    if (at > size_ || count > (size_ - at) / sizeof(T)) return nullptr;
    used_ = at + count * sizeof(T);
    // Trivial types only (no <new> in the RISC-V freestanding headers): value-initialised.
    T* p = reinterpret_cast<T*>(base_ + at);
    for (size_t i = 0; i < count; ++i) p[i] = T{};
    return p;
  }

 private:
  uint8_t* base_;
  size_t size_;
  size_t used_ = 0;
};

void read_light(Reader& r, fixel::Light& l) {
  l.type = static_cast<fixel::LightType>(r.u32());
  l.intensity = r.rgb();
  l.direction = r.vec_q30();
  l.position = r.vec_q16();
  l.kc = r.q16();
  l.kl = r.q16();
  l.kq = r.q16();
  l.spot_cos_cutoff = r.q30();
  l.spot_exponent = static_cast<uint8_t>(r.u32());
}

Error read_mesh(Reader& r, Pool& pool, fixel::Mesh& m) {
  const uint32_t vertices = r.u32(), triangles = r.u32(), has_normals = r.u32();
  if (!r.ok()) return Error::truncated;
  if (vertices > 0xFFFFu || triangles > 65534u) return Error::range;
  auto* pos = pool.alloc<fixel::MeshPosition>(vertices);
  auto* nrm = has_normals ? pool.alloc<fixel::MeshNormal>(vertices) : nullptr;
  auto* tri = pool.alloc<fixel::MeshTriangle>(triangles);
  if (!pos || (has_normals && !nrm) || !tri) return Error::pool;
  for (uint32_t i = 0; i < vertices; ++i)
    pos[i] = {fixel::Q4_12::from_raw(r.i16()), fixel::Q4_12::from_raw(r.i16()), fixel::Q4_12::from_raw(r.i16())};
  r.align4(size_t{vertices} * 6);
  if (nrm) {
    for (uint32_t i = 0; i < vertices; ++i)
      nrm[i] = {fixel::Q1_15::from_raw(r.i16()), fixel::Q1_15::from_raw(r.i16()), fixel::Q1_15::from_raw(r.i16())};
    r.align4(size_t{vertices} * 6);
  }
  for (uint32_t i = 0; i < triangles; ++i)
    for (uint16_t& v : tri[i].v) v = r.u16();
  r.align4(size_t{triangles} * 6);
  m.positions = pos;
  m.normals = nrm;
  m.triangles = tri;
  m.vertex_count = static_cast<uint16_t>(vertices);
  m.triangle_count = triangles;
  return r.ok() ? Error::none : Error::truncated;
}

void read_target_and_limits(Reader& r, Decoded& d) {
  fixel::RenderTarget& t = d.target;
  t.width = static_cast<uint16_t>(r.u32());
  t.height = static_cast<uint16_t>(r.u32());
  t.format = static_cast<fixel::PixelFormat>(r.u32());
  t.dither = r.u32() != 0;
  t.band_lines = static_cast<uint16_t>(r.u32());
  t.affine = r.u32() != 0;
  fixel::RendererLimits& l = d.limits;
  l.max_width = static_cast<uint16_t>(r.u32());
  l.max_height = static_cast<uint16_t>(r.u32());
  l.max_band_lines = static_cast<uint16_t>(r.u32());
  l.max_bytes_per_pixel = static_cast<uint8_t>(r.u32());
  l.max_vertices = r.u32();
  l.max_triangles = r.u32();
  l.max_active = static_cast<uint16_t>(r.u32());
  l.max_pending = static_cast<uint16_t>(r.u32());
  l.max_objects = static_cast<uint16_t>(r.u32());
  l.compact_cache = r.u32() != 0;
  l.shade_cache = static_cast<uint16_t>(r.u32());
}

void read_camera_and_lights(Reader& r, fixel::Scene& s) {
  s.background.r = static_cast<uint8_t>(r.u32());
  s.background.g = static_cast<uint8_t>(r.u32());
  s.background.b = static_cast<uint8_t>(r.u32());
  s.camera.view = r.affine();
  s.camera.focal_px = r.q16();
  s.camera.near_plane = r.q16();
  s.camera.far_plane = r.q16();
  fixel::LightingEnv& env = s.lighting;
  env.ambient = r.rgb();
  const uint32_t lights = r.u32();
  env.light_count = static_cast<uint8_t>(lights > fixel::kMaxLights ? 0 : lights);
  env.viewer = static_cast<fixel::Viewer>(r.u32());
  env.view_dir = r.vec_q30();
  for (uint32_t i = 0; i < env.light_count; ++i) read_light(r, env.lights[i]);
}

// A table's count (at most 255) and its zeroed entries from the pool.
template <typename T>
Error table(Reader& r, Pool& pool, uint32_t* count, T** out) {
  *count = r.u32();
  if (!r.ok()) return Error::truncated;
  if (*count > 255) return Error::range;
  *out = pool.alloc<T>(*count);
  return *count && !*out ? Error::pool : Error::none;
}

}  // namespace

const char* error_name(Error e) {
  switch (e) {
    case Error::none: return "none";
    case Error::magic: return "magic";
    case Error::version: return "version";
    case Error::truncated: return "truncated";
    case Error::pool: return "pool";
    case Error::range: return "range";
    case Error::end_mark: return "end_mark";
  }
  return "unknown";
}

Error decode(const uint8_t* data, size_t size, uint8_t* pool_mem, size_t pool_size, Decoded* out) {
  Reader r(data, size);
  Pool pool(pool_mem, pool_size);
  if (r.u32() != kMagic) return Error::magic;
  if (r.u32() != kVersion) return Error::version;
  Decoded& d = *out;
  d = Decoded{};
  read_target_and_limits(r, d);
  read_camera_and_lights(r, d.scene);
  if (!r.ok()) return Error::truncated;

  uint32_t materials = 0, meshes = 0, objects = 0;
  fixel::Material* mats = nullptr;
  fixel::Mesh* mesh = nullptr;
  fixel::SceneObject* obj = nullptr;
  if (const Error e = table(r, pool, &materials, &mats); e != Error::none) return e;
  for (uint32_t i = 0; i < materials; ++i) {
    fixel::Material& m = mats[i];
    m.ka = r.rgb();
    m.kd = r.rgb();
    m.ks = r.rgb();
    m.ie = r.rgb();
    m.shininess_q16 = r.u32();
    m.model = static_cast<fixel::SpecularModel>(r.u32());
    m.spec = nullptr;
    if (r.u32() != 0) {  // the host built a table for this exponent: build the same one
      auto* t = pool.alloc<fixel::SpecTable>(1);
      if (!t) return Error::pool;
      fixel::build_spec_table(m.shininess_q16, *t);
      m.spec = t;
    }
  }

  if (const Error e = table(r, pool, &meshes, &mesh); e != Error::none) return e;
  for (uint32_t i = 0; i < meshes; ++i)
    if (const Error e = read_mesh(r, pool, mesh[i]); e != Error::none) return e;

  if (const Error e = table(r, pool, &objects, &obj); e != Error::none) return e;
  for (uint32_t i = 0; i < objects; ++i) {
    const uint32_t mi = r.u32(), ma = r.u32();
    if (mi >= meshes || ma >= materials) return r.ok() ? Error::range : Error::truncated;
    obj[i].mesh = &mesh[mi];
    obj[i].material = &mats[ma];
    obj[i].model = r.affine();
    obj[i].shading = static_cast<fixel::Shading>(r.u32());
    obj[i].cull_backfaces = r.u32() != 0;
  }
  if (r.u32() != kEndMark) return r.ok() ? Error::end_mark : Error::truncated;
  d.scene.objects = obj;
  d.scene.object_count = static_cast<uint16_t>(objects);
  return Error::none;
}

}  // namespace fw::blob
