// Reads a serialized fixed-point scene (what fixel-sim estimate writes: host_sim/src/scene_blob.hpp,
// the format in docs/estimate.md) into the core's Scene, RenderTarget and RendererLimits.
// Freestanding, no heap: meshes, materials, specular tables and objects are placed in a
// caller-given pool. Used by firmware/scene_runner and by the host test of the format.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/renderer.hpp"

namespace fw::blob {

constexpr uint32_t kMagic = 0x31535846u;  // "FXS1", little-endian
constexpr uint32_t kVersion = 1;
constexpr uint32_t kEndMark = 0x21444E45u;  // "END!"

struct Decoded {
  fixel::Scene scene{};
  fixel::RenderTarget target{};
  fixel::RendererLimits limits{};
};

enum class Error : uint8_t { none, magic, version, truncated, pool, range, end_mark };
const char* error_name(Error e);

// Decodes `size` bytes at `data` into *out, allocating from `pool` (pool_size bytes).
// The pointers in *out point into the pool, which must outlive the scene.
Error decode(const uint8_t* data, size_t size, uint8_t* pool, size_t pool_size, Decoded* out);

}  // namespace fw::blob
