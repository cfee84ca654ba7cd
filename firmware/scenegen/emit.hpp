// fixel-scenegen's writer (the mesh arrays, value helpers and limits come from
// host_sim/src/header_emit.hpp, which fixel-bake shares): serialises host_sim's CoreScene (the host scene
// converted for the fixed-point core by host_sim/src/core_scene.cpp, exactly
// as `fixel-sim render` renders it) into C++ source text of constant core
// data: meshes, specular tables, materials, lights, camera, objects, the scene
// and its render target. On an MCU all of it lands in flash. Structs are
// written through constexpr builder functions that assign fields by name, so
// a change to a core struct breaks the build loudly instead of shifting
// values. The firmware and the host checks (tests/qemu/) compile the same
// header, so both render bit-identical input.
#pragma once
#include <string>

#include "src/core_scene.hpp"

namespace fixel::scenegen {

// The whole header for scene `id` (a C++ identifier).
std::string emit_scene_header(const host::CoreScene& cs, const std::string& id, const std::string& source_name);

}  // namespace fixel::scenegen
