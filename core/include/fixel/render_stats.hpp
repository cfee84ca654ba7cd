// Render statistics and diagnostics of one frame.
// Owns: RenderStats, FrameLimit (why a frame was not completed) and describe_failure. The
// first seven names are the ones every tool prints; the diagnostics count bad input that
// was skipped or refused, never undefined behaviour.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace fixel {

// Why Renderer::render returned false (none when it returned true). The limits are
// RendererLimits' fields; RenderStats::limit_value is the field's value and ::needed what
// the frame needs.
enum class FrameLimit : uint8_t {
  none,
  arena,            // the arena is limit_value bytes, the limits need `needed`
  max_width,        // target width
  max_height,       // target height
  max_band_lines,   // target band_lines
  max_bytes_per_pixel,  // bytes per pixel of the target's format
  max_objects,      // scene objects
  max_vertices,     // sum of vertex_count
  max_triangles,    // sum of triangle_count (at most 65534 in any case)
  target,           // zero width, height or band_lines, or an unknown format
  scene,            // a null mesh, material or array, or an object of over 65534 triangles
  camera,           // the camera (focal length, near/far) is outside the safe ranges
  sink,             // the line sink refused the frame or a line
  // Options of fixel/config.hpp this build leaves out:
  shading_compiled_out,  // an object's shading mode; `needed` is its Shading value
  format_compiled_out,   // the target's format; `needed` is its PixelFormat value
  max_lights,            // light_count over FIXEL_CONFIG_MAX_LIGHTS (limit_value) when below 8
  lighting_compiled_out,      // an object needs the general lighting model; `needed`: its index
  world_lights_compiled_out,  // a LightSpace::world light; `needed`: its index
  clipping_compiled_out,      // a vertex needs the clipper; `needed`: its scene vertex index
  band_split_compiled_out,    // the target sets RenderTarget::bands or ::vertices
  // Without FIXEL_CONFIG_CROWDED_ROWS: a row crossed by more entries than max_active
  // (limit_value; `needed` is at least one more). The frame ends early, end_frame(false).
  max_active,
};

// The name of a FrameLimit ("max_vertices", ...).
const char* frame_limit_name(FrameLimit l) noexcept;

struct RenderStats {
  uint32_t triangles_in = 0;       // triangles submitted (all objects)
  uint32_t triangles_culled = 0;   // back-facing, zero-area, off-screen or outside near/far
  uint32_t triangles_clipped = 0;  // crossed near/far or the guard band and were clipped
  uint32_t triangles_drawn = 0;    // rasterised (clipped ones once, however many pieces)
  uint32_t pixels_covered = 0;     // pixels some triangle won
  uint32_t pixels_shaded = 0;      // illumination evaluations in the span loop (== covered)
  uint32_t ram_bytes = 0;          // renderer RAM: object + arena actually used (not stack)

  // Diagnostics (bad input). Every skipped triangle is in exactly one of
  // triangles_culled, triangles_drawn, bad_index, capacity_dropped.
  uint32_t bad_index = 0;          // triangle with an index >= vertex_count: skipped
  uint32_t degenerate = 0;         // zero screen area (subset of triangles_culled)
  uint32_t zero_normals = 0;       // vertex normal of length 0: face normal used instead
  uint32_t capacity_dropped = 0;   // always 0: rows that overflow the active list are
                                   // rendered in groups (kept for the tools that print it)
  uint32_t active_peak = 0;        // most active-list entries one row needs (triangles and
                                   // clip pieces crossing it; max_active >= this: no row is
                                   // rendered in groups)
  bool frame_refused = false;      // too many vertices/triangles for the arena, bad target,
                                   // bad camera: nothing was rendered or sent
  bool sink_aborted = false;       // the line sink returned false
  FrameLimit failed_limit = FrameLimit::none;  // why render() returned false
  uint32_t limit_value = 0;        // that limit's value (arena: its bytes)
  uint32_t needed = 0;             // what the frame needs of it
};

// One line (no newline) for a frame that failed, into buf (always terminated when n > 0),
// e.g. "max_vertices is 1000, the scene needs 1106". Returns its length (truncated to n - 1).
size_t describe_failure(const RenderStats& s, char* buf, size_t n) noexcept;

}  // namespace fixel
