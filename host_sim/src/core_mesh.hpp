// Host meshes converted to the core's mesh formats (fixel/mesh.hpp): positions
// Q4.12 with a power-of-two scale that goes into the model matrix, unit
// normals Q1.15, 16-bit indices. Also the exact double view of what the core
// receives, which the double reference renders, so that both renderers start
// from the same input and compare measures arithmetic, not input rounding.
#pragma once

#include <vector>

#include "fixel/mesh.hpp"
#include "model/mesh.hpp"

namespace fixel::host {

struct CoreMesh {
  std::vector<fixel::MeshPosition> positions;  // Q4.12, model position / 2^scale_log2
  std::vector<fixel::MeshNormal> normals;      // Q1.15
  std::vector<fixel::MeshTriangle> triangles;
  int scale_log2 = 0;  // model position = Q4.12 value * 2^scale_log2

  fixel::Mesh view() const;
};

// Picks scale_log2 so that the largest coordinate lands in [4, 8) of Q4.12,
// rounds every value to nearest (saturating at the format's ends).
// Throws InputError for more than 65535 vertices or non-finite values.
CoreMesh to_core_mesh(const Mesh& m, const std::string& what);

// What the core sees, in double: positions q * 2^scale_log2, normals q / 2^15.
Mesh dequantised(const CoreMesh& c);

}  // namespace fixel::host
