// Fuzz target obj: the Wavefront OBJ loader (host_sim/model/mesh_obj.cpp: our validation pass,
// then tinyobjloader, then the (position, normal) remap and the normal generator).
// The loader reads from a path, so each input goes through one temporary file per process.
// Oracles on an accepted mesh: at least one triangle, every index in range, one finite unit
// normal per position, finite positions, and the limits of model/mesh.hpp respected.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fuzz_target.hpp"
#include "model/errors.hpp"
#include "model/mesh.hpp"
#include "src/core_mesh.hpp"

namespace {

struct TempFile {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("fixel-fuzz-obj-" + std::to_string(::getpid()) + ".obj");
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

}  // namespace

FIXEL_FUZZ_TARGET(obj) {
  static const TempFile tmp;
  {
    std::ofstream out(tmp.path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fixel::host::Mesh m;
  try {
    m = fixel::host::load_obj(tmp.path.string());
  } catch (const fixel::host::InputError& e) {
    FUZZ_CHECK(std::string(e.what()).find(tmp.path.string()) == 0, "error does not name the file");
    return;
  }
  FUZZ_CHECK(!m.triangles.empty(), "accepted a mesh without triangles");
  FUZZ_CHECK(static_cast<long>(m.positions.size()) <= fixel::host::kMaxMeshVertices, "vertex limit exceeded");
  FUZZ_CHECK(static_cast<long>(m.triangles.size()) <= fixel::host::kMaxMeshTriangles, "triangle limit exceeded");
  FUZZ_CHECK(m.normals.size() == m.positions.size(), "not one normal per position");
  for (const auto& t : m.triangles)
    for (auto i : t) FUZZ_CHECK(i < m.positions.size(), "triangle index out of range");
  for (const auto& p : m.positions)
    for (double c : p) FUZZ_CHECK(std::isfinite(c), "non-finite position");
  for (const auto& n : m.normals) {
    for (double c : n) FUZZ_CHECK(std::isfinite(c), "non-finite normal");
    const double len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    // model/mesh.hpp: unit normals (the generator gives +Z to a vertex on no proper face).
    FUZZ_CHECK(std::fabs(len2 - 1) < 1e-9, "normal is not unit length");
  }

  // The float API boundary for meshes: conversion to Q4.12 positions with a power-of-two
  // scale and Q1.15 normals. Either a clean refusal or a mesh that converts back to within
  // half a Q4.12 step of every coordinate (saturation aside, which the scale must prevent).
  fixel::host::CoreMesh cm;
  try {
    cm = fixel::host::to_core_mesh(m, tmp.path.string());
  } catch (const fixel::host::InputError&) {
    return;
  }
  FUZZ_CHECK(cm.positions.size() == m.positions.size() && cm.triangles.size() == m.triangles.size(),
             "conversion changed the counts");
  const fixel::host::Mesh back = fixel::host::dequantised(cm);
  const double step = std::ldexp(1.0, cm.scale_log2 - 12);
  for (size_t i = 0; i < m.positions.size(); ++i)
    for (size_t k = 0; k < 3; ++k)
      FUZZ_CHECK(std::fabs(back.positions[i][k] - m.positions[i][k]) <= step * 0.5 * (1 + 1e-9),
                 "a position moved by more than half a Q4.12 step");
}
