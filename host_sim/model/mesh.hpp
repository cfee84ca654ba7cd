// Host meshes: indexed triangles with per-vertex unit normals, in double, as
// the scene loader builds them from procedural generators or Wavefront OBJ
// files. Winding: counter-clockwise seen from the front (outside), right-handed
// world, as OpenGL. The fixed-point adapter converts these to the core's mesh
// (16-bit indices), so a mesh may have at most kMaxMeshVertices vertices.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/scene.hpp"

namespace fixel::host {

inline constexpr long kMaxMeshVertices = 65535;      // the core's 16-bit indices
inline constexpr long kMaxMeshTriangles = 1L << 20;  // per mesh
inline constexpr long kMaxObjBytes = 64L << 20;  // OBJ files larger than this are refused unread
// Corners of one OBJ face: tinyobjloader's triangulation takes time quadratic in them
// (16k corners: 0.65 s; the 1M a 2 MB file can hold: most of an hour).
inline constexpr long kMaxFaceCorners = 1024;

struct Mesh {
  std::vector<Vec3d> positions;
  std::vector<Vec3d> normals;  // unit, one per position
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // OBJ smoothing group of each triangle ("s N"; 0 = "s off", flat), or empty when the
  // file has no "s" statement (one group). Read by crease_normals (mesh_normals.hpp).
  std::vector<std::uint32_t> smoothing;
  bool normals_from_file = false;  // every OBJ face corner had a "vn": kept as written

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return triangles.size(); }
};

// Procedural meshes (centred at the origin).
//  sphere: UV sphere, `segments` around Y, `rings` from pole to pole; one vertex per
//          pole, so 2 + (rings-1)*segments vertices and 2*segments*(rings-1) triangles.
//  torus:  around Y, major radius `radius`, tube radius `minor`.
//  cube:   edge `size`, each face a segments x segments grid with flat normals.
//  plane:  in XZ at y = 0, facing +Y, `size` wide, segments x segments grid.
//  cylinder: axis Y, `height` tall, side plus optional flat caps.
Mesh make_sphere(int segments, int rings, double radius = 1);
Mesh make_torus(int segments, int rings, double radius, double minor);
Mesh make_cube(double size, int segments = 1);
Mesh make_plane(double size, int segments = 1);
Mesh make_cylinder(int segments, double radius, double height, bool caps);

// Checks the counts a generator would produce against the limits before it allocates.
void check_mesh_limits(long vertices, long triangles, const std::string& what);

// Loads a Wavefront OBJ: polygons triangulated, every group merged into one mesh.
// Validates before parsing: bad or out-of-range indices and NaN/Inf coordinates
// are refused as "file:line: ..." (InputError). Missing normals (any face
// corner without one) make the loader compute area-weighted vertex normals
// (crease_normals, mesh_normals.hpp, replaces them where a crease angle is asked for).
Mesh load_obj(const std::string& path);

// Builds the mesh an object names (procedural or OBJ). With crease_deg >= 0 the normals
// are crease_normals' (mesh_normals.hpp), except an OBJ's own (every corner with a "vn").
Mesh build_mesh(const MeshSpec& spec, double crease_deg = -1);

// Area-weighted vertex normals from the triangles (replaces mesh.normals).
void compute_normals(Mesh& mesh);

}  // namespace fixel::host
