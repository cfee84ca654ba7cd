// See header_emit.hpp.
#include "src/header_emit.hpp"

#include <filesystem>
#include <sstream>

#include "src/output_files.hpp"

namespace fixel::host {

static_assert(sizeof(fixel::MeshPosition) == 6 && sizeof(fixel::MeshNormal) == 6 &&
                  sizeof(fixel::MeshTriangle) == 6,
              "mesh_flash_bytes assumes three 16-bit members per element");

std::string emit_value_helpers() {
  return "constexpr fixel::Q16_16 Q16(int32_t v) { return fixel::Q16_16::from_raw(v); }\n"
         "constexpr fixel::Q2_30 Q30(int32_t v) { return fixel::Q2_30::from_raw(v); }\n"
         "constexpr fixel::MeshPosition P(int16_t x, int16_t y, int16_t z) {\n"
         "  return {fixel::Q4_12::from_raw(x), fixel::Q4_12::from_raw(y), fixel::Q4_12::from_raw(z)};\n}\n"
         "constexpr fixel::MeshNormal N(int16_t x, int16_t y, int16_t z) {\n"
         "  return {fixel::Q1_15::from_raw(x), fixel::Q1_15::from_raw(y), fixel::Q1_15::from_raw(z)};\n}\n\n";
}

std::string emit_mesh(const fixel::Mesh& m, const std::string& k, const std::string& comment) {
  std::ostringstream o;
  o << "// " << comment << "\n";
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
    << "  m.normals = " << (m.normals ? "kNormals" + k : std::string("nullptr")) << ";\n"
    << "  m.triangles = kTriangles" << k << ";\n  m.vertex_count = " << m.vertex_count << ";\n"
    << "  m.triangle_count = " << m.triangle_count << ";\n  return m;\n}\n"
    << "inline constexpr fixel::Mesh kMesh" << k << " = make_mesh" << k << "();\n\n";
  return o.str();
}

std::string emit_limits(const fixel::RendererLimits& l, const std::string& comment) {
  std::ostringstream o;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) o << "// " << line << "\n";
  o << "constexpr fixel::RendererLimits make_limits() {\n  fixel::RendererLimits l{};\n"
    << "  l.max_width = " << l.max_width << ";\n  l.max_height = " << l.max_height << ";\n"
    << "  l.max_band_lines = " << l.max_band_lines << ";\n  l.max_bytes_per_pixel = " << unsigned{l.max_bytes_per_pixel}
    << ";\n  l.max_vertices = " << l.max_vertices << ";\n  l.max_triangles = " << l.max_triangles
    << ";\n  l.max_active = " << l.max_active << ";\n  l.max_pending = " << l.max_pending
    << ";\n  l.max_objects = " << l.max_objects << ";\n  return l;\n}\n"
    << "inline constexpr fixel::RendererLimits kLimits = make_limits();\n";
  return o.str();
}

MeshFlashBytes mesh_flash_bytes(const fixel::Mesh& m) {
  MeshFlashBytes b;
  b.positions = sizeof(fixel::MeshPosition) * m.vertex_count;
  b.normals = m.normals ? sizeof(fixel::MeshNormal) * m.vertex_count : 0;
  b.triangles = sizeof(fixel::MeshTriangle) * m.triangle_count;
  return b;
}

void write_generated(const std::string& out, const std::string& text) {
  const std::string dir = std::filesystem::path(out).parent_path().string();
  OutputFiles files;  // no half-written header is left behind, nor a folder made for it
  if (!dir.empty()) files.make_dirs(dir);
  files.write_text(out, text);
  files.commit();
}

}  // namespace fixel::host
