// fixel-bake's work (host_sim/bake/main.cpp is its command line; docs/bake.md the manual):
// OBJ files -> crease-angle normals (model/mesh_normals.hpp) -> the core's mesh formats
// (core_mesh.hpp) -> one C++ header of const arrays (header_emit.hpp), plus the flash size
// and the RendererLimits each view needs (limits_for.hpp), measured by rendering the meshes
// centred and framed in that view.
// Owns: BakeOptions, BakeView and its text form, bake, bake_report.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fixel/renderer.hpp"
#include "model/mesh_normals.hpp"
#include "src/core_mesh.hpp"
#include "src/header_emit.hpp"

namespace fixel::host {

// A view to size the renderer for: the meshes (together) centred at the origin and scaled
// to a unit bounding sphere, seen from yaw_deg around +Y (0: from +Z) and pitch_deg above
// the horizon, framed so the sphere fits the frame at the vertical field of view.
struct BakeView {
  int width = 240, height = 240;
  double yaw_deg = 30, pitch_deg = 20;
};
// "WxH" or "WxH@YAW,PITCH" (degrees), e.g. "128x64@-45,30". Throws InputError naming --view.
BakeView parse_bake_view(const std::string& text);
std::string to_string(const BakeView& v);

struct BakeOptions {
  std::vector<std::string> inputs;  // OBJ files; each becomes its own mesh
  std::string name;                 // the header's namespace, a C++ identifier
  double crease_deg = kDefaultCreaseDeg;
  std::vector<BakeView> views{BakeView{}};
  double fov_deg = 45;
  PixelFormat format = PixelFormat::rgb565_be;
};

struct BakedMesh {
  std::string file;
  CoreMesh core;
  bool normals_from_file = false;
  size_t smoothing_groups = 0;  // distinct "s" ids (0 when the file has none)
};

struct BakedView {
  BakeView view;
  fixel::RendererLimits limits{};
  std::uint32_t frame_hash = 0;  // ChecksumSink over the view's frame (the host path)
};

struct BakeResult {
  std::vector<BakedMesh> meshes;
  std::vector<BakedView> views;
  fixel::RendererLimits limits{};  // every field the largest over the views
  std::string header;
};

// Throws InputError (naming the file and line, or the option) on bad input, FrameIncomplete
// when a view cannot be rendered.
BakeResult bake(const BakeOptions& opt);

// The printed report: per mesh and array the bytes, the total, each view's limits and hash.
std::string bake_report(const BakeOptions& opt, const BakeResult& r, const std::string& out);

}  // namespace fixel::host
