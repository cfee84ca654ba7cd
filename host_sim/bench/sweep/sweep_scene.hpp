// The scenes of the scaling sweeps, built in code from the standard scene S1 (a UV
// sphere of radius 1 at the origin, camera at (0, 0, 3), fov 45, one directional light along
// (1, 1, 1), Ia = 0.1, Kd = Ka = 0.7 (1, 0.5, 0.2), Ks = 0.5, n = 32) with one parameter
// changed. Owns: SweepPoint and make_sweep_scene().
#pragma once

#include "src/renderers.hpp"

namespace fixel::bench {

struct SweepPoint {
  int side = 240;          // output width = height
  int segments = 48, rings = 24;
  int lights = 1;          // directional lights, spread around (1, 1, 1), total intensity 1
  host::ShadingSpec shading = host::ShadingSpec::phong;
};

// Sphere tessellation with about `triangles` triangles (segments = 2 rings).
SweepPoint with_triangles(SweepPoint p, long triangles);

// The scene with its meshes built and converted exactly as fixel-sim loads a file.
host::LoadedScene make_sweep_scene(const SweepPoint& p);

}  // namespace fixel::bench
