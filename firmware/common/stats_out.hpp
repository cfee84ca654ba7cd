// Prints a frame's render statistics on the semihosting console as one line:
// "FIXEL STATS <name> triangles_in=.. triangles_culled=.. triangles_clipped=..
//  triangles_drawn=.. pixels_covered=.. pixels_shaded=.. ram_bytes=..
//  capacity_dropped=.. bad_index=.. active_peak=.. refused=0|1 aborted=0|1 ok=0|1"
//
// render_and_report: the one-frame body the scene apps share (renderer in a static arena,
// one frame into a sink, the stats line). Returns the app's exit status: 0, 11 when the
// arena is too small for the limits, 12 when the frame was not delivered.
#pragma once
#include <stddef.h>

#include "fixel/render_stats.hpp"
#include "fixel/renderer.hpp"

namespace fw {
void report_stats(const char* name, const fixel::RenderStats& s, bool ok);

int render_and_report(const fixel::Scene& scene, const fixel::RendererLimits& limits,
                      const fixel::RenderTarget& target, fixel::LineSink& sink, void* arena,
                      size_t arena_bytes, const char* name);
}
