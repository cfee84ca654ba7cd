// Prints a frame's render statistics on the semihosting console as one line:
// "FIXEL STATS <name> triangles_in=.. triangles_culled=.. triangles_clipped=..
//  triangles_drawn=.. pixels_covered=.. pixels_shaded=.. ram_bytes=..
//  capacity_dropped=.. bad_index=.. active_peak=.. refused=0|1 aborted=0|1 ok=0|1"
#pragma once
#include "fixel/render_stats.hpp"

namespace fw {
void report_stats(const char* name, const fixel::RenderStats& s, bool ok);
}
