// Meshes as the core reads them: indexed triangles in const memory (MCU flash).
// Owns: Mesh (positions Q4.12, optional unit normals Q1.15, 16-bit indices) and the
// area-weighted normal generator for meshes without normals.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "fixel/vec.hpp"

namespace fixel {

// Model-space position, Q4.12: [-8, 8) in steps of 1/4096. Larger models are scaled
// down into this range and the scale goes into the object's model matrix.
using MeshPosition = Vec3<Q4_12>;
// Unit normal, Q1.15 (1.0 is represented as 32767/32768; the renderer renormalises).
using MeshNormal = Vec3<Q1_15>;

struct MeshTriangle {
  uint16_t v[3];  // counter-clockwise seen from the front (outside), as OpenGL
};

struct Mesh {
  const MeshPosition* positions = nullptr;
  const MeshNormal* normals = nullptr;  // one per position; nullptr: faces use their own
                                        // geometric normal (flat look even in Phong mode)
  const MeshTriangle* triangles = nullptr;
  uint16_t vertex_count = 0;            // indices >= vertex_count are counted and skipped
  uint32_t triangle_count = 0;
};

// Area-weighted vertex normals: each vertex gets the normalised sum of the (unnormalised,
// hence area-weighted) face normals of the triangles that use it. Triangles with an
// out-of-range index are ignored; a vertex no valid triangle touches gets (0, 0, 0), which
// the renderer treats as "zero normal" (counted, shaded with the face normal).
// `out` holds mesh.vertex_count entries; `scratch` holds 3 * vertex_count int64 values.
// Returns the number of vertices left with a zero normal.
uint32_t compute_vertex_normals(const Mesh& mesh, MeshNormal* out, int64_t* scratch) noexcept;

}  // namespace fixel
