// See emit.hpp.
#include "emit.hpp"

#include <map>
#include <sstream>
#include <filesystem>
#include <stdexcept>

#include "src/limits_for.hpp"
#include "src/output_files.hpp"

namespace fixel::scenegen {
namespace {

// The renderer limits the scene needs on its target (host::limits_for, measured on the
// host), as a constexpr builder like the other structs.
std::string limits(const host::CoreScene& cs) {
  const RendererLimits l = host::limits_for(cs);
  std::ostringstream o;
  o << "// The renderer limits this scene needs on its target (fixel-scenegen, host_sim's limits_for):\n"
    << "// exact for the sizes and counts, measured for max_active (the frame's active_peak) and\n"
    << "// max_pending (every triangle in one pass). An app short of RAM may lower max_pending (more\n"
    << "// passes) or max_active (crowded rows in groups); the frame stays the same.\n"
    << "constexpr fixel::RendererLimits make_limits() {\n  fixel::RendererLimits l{};\n"
    << "  l.max_width = " << l.max_width << ";\n  l.max_height = " << l.max_height << ";\n"
    << "  l.max_band_lines = " << l.max_band_lines << ";\n  l.max_bytes_per_pixel = " << unsigned{l.max_bytes_per_pixel}
    << ";\n  l.max_vertices = " << l.max_vertices << ";\n  l.max_triangles = " << l.max_triangles
    << ";\n  l.max_active = " << l.max_active << ";\n  l.max_pending = " << l.max_pending
    << ";\n  l.max_objects = " << l.max_objects << ";\n  return l;\n}\n"
    << "inline constexpr fixel::RendererLimits kLimits = make_limits();\n";
  return o.str();
}

std::string q16(Q16_16 v) { return "Q16(" + std::to_string(v.raw) + ")"; }
std::string q30(Q2_30 v) { return "Q30(" + std::to_string(v.raw) + ")"; }
std::string rgb(const RgbQ16& c) { return "{" + q16(c.r) + ", " + q16(c.g) + ", " + q16(c.b) + "}"; }
std::string v16(const Vec3<Q16_16>& v) { return "{" + q16(v.x) + ", " + q16(v.y) + ", " + q16(v.z) + "}"; }
std::string v30(const Vec3<Q2_30>& v) { return "{" + q30(v.x) + ", " + q30(v.y) + ", " + q30(v.z) + "}"; }

std::string mat4(const Mat4<Q16_16>& m) {
  std::string s = "fixel::Mat4<fixel::Q16_16>{{";
  for (int i = 0; i < 4; ++i) {
    s += i ? ", {" : "{";
    for (int j = 0; j < 4; ++j) s += (j ? ", " : "") + q16(m.m[i][j]);
    s += "}";
  }
  return s + "}}";
}

const char* light_type(LightType t) {
  switch (t) {
    case LightType::directional: return "directional";
    case LightType::point: return "point";
    case LightType::spot: break;
  }
  return "spot";
}
const char* shading(Shading s) {
  switch (s) {
    case Shading::flat: return "flat";
    case Shading::gouraud: return "gouraud";
    case Shading::phong: break;
  }
  return "phong";
}

void emit_mesh(std::ostringstream& o, const Mesh& m, int k) {
  o << "// mesh " << k << ": " << m.vertex_count << " vertices, " << m.triangle_count << " triangles\n";
  o << "inline constexpr fixel::MeshPosition kPositions" << k << "[] = {\n";
  for (uint32_t i = 0; i < m.vertex_count; ++i)
    o << "  P(" << m.positions[i].x.raw << ", " << m.positions[i].y.raw << ", " << m.positions[i].z.raw << "),\n";
  o << "};\n";
  if (m.normals) {
    o << "inline constexpr fixel::MeshNormal kNormals" << k << "[] = {\n";
    for (uint32_t i = 0; i < m.vertex_count; ++i)
      o << "  N(" << m.normals[i].x.raw << ", " << m.normals[i].y.raw << ", " << m.normals[i].z.raw << "),\n";
    o << "};\n";
  }
  o << "inline constexpr fixel::MeshTriangle kTriangles" << k << "[] = {\n";
  for (uint32_t i = 0; i < m.triangle_count; ++i)
    o << "  {{" << m.triangles[i].v[0] << ", " << m.triangles[i].v[1] << ", " << m.triangles[i].v[2] << "}},\n";
  o << "};\n";
  o << "constexpr fixel::Mesh make_mesh" << k << "() {\n  fixel::Mesh m{};\n  m.positions = kPositions" << k << ";\n"
    << "  m.normals = " << (m.normals ? "kNormals" + std::to_string(k) : std::string("nullptr")) << ";\n"
    << "  m.triangles = kTriangles" << k << ";\n  m.vertex_count = " << m.vertex_count << ";\n"
    << "  m.triangle_count = " << m.triangle_count << ";\n  return m;\n}\n"
    << "inline constexpr fixel::Mesh kMesh" << k << " = make_mesh" << k << "();\n\n";
}

void emit_table(std::ostringstream& o, const SpecTable& t, int k) {
  o << "// x^n table, n = " << t.n_q16 / 65536.0 << " (fixel/spec_table.hpp, built by host_sim's scene conversion)\n";
  o << "constexpr fixel::SpecTable make_spec" << k << "() {\n  fixel::SpecTable t{};\n"
    << "  constexpr uint16_t v[fixel::SpecTable::kEntries] = {";
  for (int i = 0; i < SpecTable::kEntries; ++i) o << (i == 0 ? "\n    " : (i % 16 ? ", " : ",\n    ")) << t.v[i];
  o << "};\n  for (int i = 0; i < fixel::SpecTable::kEntries; ++i) t.v[i] = v[i];\n"
    << "  t.n_q16 = " << t.n_q16 << "u;\n  t.up_limit = " << t.up_limit << "u;\n  t.m = " << t.m << "u;\n"
    << "  t.sh = " << unsigned{t.sh} << ";\n  return t;\n}\n"
    << "inline constexpr fixel::SpecTable kSpec" << k << " = make_spec" << k << "();\n\n";
}

}  // namespace

std::string emit_scene_header(const host::CoreScene& cs, const std::string& id, const std::string& source_name) {
  const Scene& s = cs.scene;
  std::ostringstream o;
  o << "// Generated by fixel-scenegen from " << source_name << ". Do not edit: edit the scene and rebuild.\n"
    << "// Constant core data (flash on an MCU), converted by host_sim exactly as fixel-sim renders it.\n"
    << "#pragma once\n#include <stdint.h>\n\n#include \"fixel/renderer.hpp\"\n#include \"fixel/scene.hpp\"\n\n"
    << "namespace fw::scenes::" << id << " {\n\n"
    << "constexpr fixel::Q16_16 Q16(int32_t v) { return fixel::Q16_16::from_raw(v); }\n"
    << "constexpr fixel::Q2_30 Q30(int32_t v) { return fixel::Q2_30::from_raw(v); }\n"
    << "constexpr fixel::MeshPosition P(int16_t x, int16_t y, int16_t z) {\n"
    << "  return {fixel::Q4_12::from_raw(x), fixel::Q4_12::from_raw(y), fixel::Q4_12::from_raw(z)};\n}\n"
    << "constexpr fixel::MeshNormal N(int16_t x, int16_t y, int16_t z) {\n"
    << "  return {fixel::Q1_15::from_raw(x), fixel::Q1_15::from_raw(y), fixel::Q1_15::from_raw(z)};\n}\n\n";

  // Render target.
  const RenderTarget& t = cs.target;
  o << "inline constexpr uint16_t kWidth = " << t.width << ", kHeight = " << t.height << ";\n"
    << "inline constexpr fixel::PixelFormat kFormat = fixel::PixelFormat::" << pixel_format_name(t.format) << ";\n"
    << "inline constexpr bool kDither = " << (t.dither ? "true" : "false") << ";\n\n";

  // Meshes (shared by pointer), tables (shared by pointer).
  std::map<const MeshPosition*, int> mesh_k;
  std::map<const SpecTable*, int> table_k;
  uint32_t vertices = 0, triangles = 0;
  for (const SceneObject& ob : cs.objects) {
    vertices += ob.mesh->vertex_count;
    triangles += ob.mesh->triangle_count;
    if (!mesh_k.count(ob.mesh->positions)) {
      const int k = static_cast<int>(mesh_k.size());
      mesh_k[ob.mesh->positions] = k;
      emit_mesh(o, *ob.mesh, k);
    }
    if (ob.material->spec && !table_k.count(ob.material->spec)) {
      const int k = static_cast<int>(table_k.size());
      table_k[ob.material->spec] = k;
      emit_table(o, *ob.material->spec, k);
    }
  }

  // Materials and objects.
  for (size_t i = 0; i < cs.objects.size(); ++i) {
    const Material& m = *cs.objects[i].material;
    o << "constexpr fixel::Material make_material" << i << "() {\n  fixel::Material m{};\n"
      << "  m.ka = " << rgb(m.ka) << ";\n  m.kd = " << rgb(m.kd) << ";\n  m.ks = " << rgb(m.ks) << ";\n"
      << "  m.ie = " << rgb(m.ie) << ";\n  m.shininess_q16 = " << m.shininess_q16 << "u;\n"
      << "  m.model = fixel::SpecularModel::" << (m.model == SpecularModel::blinn ? "blinn" : "phong") << ";\n"
      << "  m.spec = " << (m.spec ? "&kSpec" + std::to_string(table_k.at(m.spec)) : std::string("nullptr")) << ";\n"
      << "  return m;\n}\ninline constexpr fixel::Material kMaterial" << i << " = make_material" << i << "();\n";
  }
  o << "\nconstexpr fixel::SceneObject make_object(int i) {\n  fixel::SceneObject ob{};\n  switch (i) {\n";
  for (size_t i = 0; i < cs.objects.size(); ++i) {
    const SceneObject& ob = cs.objects[i];
    o << "    case " << i << ":\n      ob.mesh = &kMesh" << mesh_k.at(ob.mesh->positions) << ";\n"
      << "      ob.model = " << mat4(ob.model) << ";\n      ob.material = &kMaterial" << i << ";\n"
      << "      ob.shading = fixel::Shading::" << shading(ob.shading) << ";\n"
      << "      ob.cull_backfaces = " << (ob.cull_backfaces ? "true" : "false") << ";\n      break;\n";
  }
  o << "    default: break;\n  }\n  return ob;\n}\n";
  o << "inline constexpr int kObjectCount = " << cs.objects.size() << ";\n";
  o << "inline constexpr fixel::SceneObject kObjects[kObjectCount] = {";
  for (size_t i = 0; i < cs.objects.size(); ++i) o << (i ? ", " : "") << "make_object(" << i << ")";
  o << "};\n";
  // The same objects with every shading mode forced, also in flash, so that an
  // app can render one scene in several modes without a RAM copy.
  o << "constexpr fixel::SceneObject shaded(fixel::SceneObject ob, fixel::Shading m) {\n  ob.shading = m;\n  return ob;\n}\n";
  for (const char* m : {"flat", "gouraud", "phong"}) {
    o << "inline constexpr fixel::SceneObject kObjects_" << m << "[kObjectCount] = {";
    for (size_t i = 0; i < cs.objects.size(); ++i)
      o << (i ? ", " : "") << "shaded(make_object(" << i << "), fixel::Shading::" << m << ")";
    o << "};\n";
  }
  o << "inline constexpr uint32_t kVertexCount = " << vertices << ", kTriangleCount = " << triangles << ";\n\n";
  o << limits(cs) << "\n";

  // Camera, lighting (eye space), scene.
  o << "constexpr fixel::Scene make_scene(const fixel::SceneObject* objects) {\n  fixel::Scene s{};\n  s.objects = objects;\n"
    << "  s.object_count = " << s.object_count << ";\n"
    << "  s.camera.view = " << mat4(s.camera.view) << ";\n  s.camera.focal_px = " << q16(s.camera.focal_px) << ";\n"
    << "  s.camera.near_plane = " << q16(s.camera.near_plane) << ";\n  s.camera.far_plane = " << q16(s.camera.far_plane)
    << ";\n  s.lighting.ambient = " << rgb(s.lighting.ambient) << ";\n";
  for (int i = 0; i < s.lighting.light_count; ++i) {
    const Light& l = s.lighting.lights[i];
    const std::string p = "  s.lighting.lights[" + std::to_string(i) + "].";
    o << p << "type = fixel::LightType::" << light_type(l.type) << ";\n"
      << p << "intensity = " << rgb(l.intensity) << ";\n" << p << "direction = " << v30(l.direction) << ";\n"
      << p << "position = " << v16(l.position) << ";\n" << p << "kc = " << q16(l.kc) << ";\n"
      << p << "kl = " << q16(l.kl) << ";\n" << p << "kq = " << q16(l.kq) << ";\n"
      << p << "spot_cos_cutoff = " << q30(l.spot_cos_cutoff) << ";\n"
      << p << "spot_exponent = " << unsigned{l.spot_exponent} << ";\n";
  }
  o << "  s.lighting.light_count = " << unsigned{s.lighting.light_count} << ";\n"
    << "  s.lighting.viewer = fixel::Viewer::" << (s.lighting.viewer == Viewer::local ? "local" : "infinite") << ";\n"
    << "  s.lighting.view_dir = " << v30(s.lighting.view_dir) << ";\n"
    << "  s.background = {" << unsigned{s.background.r} << ", " << unsigned{s.background.g} << ", "
    << unsigned{s.background.b} << "};\n  return s;\n}\n"
    << "inline constexpr fixel::Scene kScene = make_scene(kObjects);\n"
    << "inline constexpr fixel::Scene kScene_flat = make_scene(kObjects_flat);\n"
    << "inline constexpr fixel::Scene kScene_gouraud = make_scene(kObjects_gouraud);\n"
    << "inline constexpr fixel::Scene kScene_phong = make_scene(kObjects_phong);\n"
    << "// The scene with every object in shading mode m.\n"
    << "constexpr const fixel::Scene& scene_with(fixel::Shading m) {\n"
    << "  return m == fixel::Shading::flat ? kScene_flat : m == fixel::Shading::gouraud ? kScene_gouraud : kScene_phong;\n}\n";
  o << "\n}  // namespace fw::scenes::" << id << "\n";
  return o.str();
}

void write_generated(const std::string& out, const std::string& text) {
  const std::string dir = std::filesystem::path(out).parent_path().string();
  if (!dir.empty()) host::make_dirs(dir);
  host::OutputFiles files;  // no half-written header is left behind
  files.write_text(out, text);
  files.commit();
}

}  // namespace fixel::scenegen
