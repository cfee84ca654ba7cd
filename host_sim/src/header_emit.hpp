// C++ source text of constant core data, shared by the header generators fixel-scenegen
// (firmware/scenegen/emit.cpp: whole scenes) and fixel-bake (src/bake.cpp: meshes).
// Owns: the constexpr value helpers (Q16, Q30, P, N), a core mesh as const arrays plus its
// fixel::Mesh, a RendererLimits builder, the arrays' flash size, and the all-or-nothing
// write of a generated header. Structs are written through constexpr builder functions
// that assign fields by name, so a change to a core struct breaks the build loudly
// instead of shifting values.
#pragma once

#include <cstddef>
#include <string>

#include "fixel/mesh.hpp"
#include "fixel/renderer.hpp"

namespace fixel::host {

// constexpr Q16 (Q16.16), Q30 (Q2.30), P (a Q4.12 MeshPosition) and N (a Q1.15 MeshNormal)
// from raw values, for use inside the generated namespace.
std::string emit_value_helpers();

// "// <comment>" then kPositions<suffix>[], kNormals<suffix>[] (when m.normals is set),
// kTriangles<suffix>[], make_mesh<suffix>() and kMesh<suffix>.
std::string emit_mesh(const fixel::Mesh& m, const std::string& suffix, const std::string& comment);

// "// <comment lines>" then make_limits() and kLimits.
std::string emit_limits(const fixel::RendererLimits& l, const std::string& comment);

// Bytes of a mesh's const arrays (the same on every target: 16-bit members, no padding).
struct MeshFlashBytes {
  size_t positions = 0, normals = 0, triangles = 0;
  size_t total() const { return positions + normals + triangles; }
};
MeshFlashBytes mesh_flash_bytes(const fixel::Mesh& m);

// Writes a generated header to `out` (creating its directory), all or nothing.
void write_generated(const std::string& out, const std::string& text);

}  // namespace fixel::host
