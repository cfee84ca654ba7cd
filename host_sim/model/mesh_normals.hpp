// Crease-angle vertex normals for host meshes (shared by the scene loader, fixel-sim,
// fixel-scenegen and fixel-bake).
// Owns: crease_normals. Vertices at equal positions are welded first; then, around each
// welded vertex, two triangles that share an edge through it are in one smooth
// neighbourhood when they are in the same smoothing group and the angle between their
// face normals is at most the crease angle. Each neighbourhood becomes one output vertex
// whose normal is the normalised, area-weighted sum of its triangles' face normals, so an
// edge sharper than the crease splits its vertices and each face is shaded by its smooth
// neighbours only. Faces in smoothing group 0 ("s off") are flat: they join only
// coplanar neighbours in group 0.
#pragma once

#include "model/mesh.hpp"

namespace fixel::host {

// fixel-bake's default crease angle: a cube's 90-degree edges and a house's roof stay hard,
// a 32-segment sphere (11-degree steps) stays smooth.
inline constexpr double kDefaultCreaseDeg = 30;

// A new mesh with crease-split vertices and normals; m.smoothing (one id per triangle, or
// empty for one group) is kept per triangle. crease_deg in [0, 180]: 180 smooths every edge
// within a group, 0 keeps only coplanar faces together. Triangles keep their order.
Mesh crease_normals(const Mesh& m, double crease_deg);

}  // namespace fixel::host
