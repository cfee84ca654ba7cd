// The fixed-point scene after host conversion (CoreScene), serialized for the scene runner
// firmware (firmware/scene_runner, which reads it with firmware/common/scene_blob.hpp):
// target, limits, background, camera, eye-space lights, materials (the specular table is
// rebuilt by the guest from the exponent, with the core's own builder), meshes and objects.
// Little-endian 32-bit words, mesh arrays as 16-bit values; the layout is in docs/estimate.md.
#pragma once

#include <string>

#include "src/core_scene.hpp"

namespace fixel::host {

// The bytes of `cs` in the scene runner's format (version 1).
std::string serialize_core_scene(const CoreScene& cs);

}  // namespace fixel::host
