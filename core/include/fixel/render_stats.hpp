// Render statistics and diagnostics of one frame.
// Owns: RenderStats. The first seven names are the ones every tool prints (issue 4);
// the diagnostics count bad input that was skipped or refused, never undefined behaviour.
#pragma once

#include <stdint.h>

namespace fixel {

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
  uint32_t capacity_dropped = 0;   // active list full: triangle skipped
  uint32_t active_peak = 0;        // largest number of active triangles on one line
  bool frame_refused = false;      // too many vertices/triangles for the arena, bad target,
                                   // bad camera: nothing was rendered or sent
  bool sink_aborted = false;       // the line sink returned false
};

}  // namespace fixel
