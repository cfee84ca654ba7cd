// The baked header with nothing but the core: it must compile on its own (included first),
// and its arrays must agree with the Mesh it defines.
#include "house_baked.h"

static_assert(house::kMeshCount == 1, "one OBJ gives one mesh");
static_assert(house::kMesh.vertex_count == sizeof(house::kPositions) / sizeof(house::kPositions[0]),
              "vertex_count matches the positions array");
static_assert(house::kMesh.triangle_count == sizeof(house::kTriangles) / sizeof(house::kTriangles[0]),
              "triangle_count matches the triangles array");
static_assert(house::kFlashBytes == sizeof(house::kPositions) + sizeof(house::kNormals) + sizeof(house::kTriangles),
              "kFlashBytes is the arrays' size");
static_assert(house::kLimits.max_vertices >= house::kMesh.vertex_count, "limits cover the mesh");

int main() {
  // Every index in range (the core would skip the others silently).
  for (uint32_t t = 0; t < house::kMesh.triangle_count; ++t)
    for (uint16_t v : house::kTriangles[t].v)
      if (v >= house::kMesh.vertex_count) return 1;
  return house::kMeshes[0] == &house::kMesh ? 0 : 1;
}
