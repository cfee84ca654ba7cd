// See stats_out.hpp.
#include "stats_out.hpp"

#include "semihost.hpp"

namespace fw {
namespace {
void kv(const char* k, uint32_t v) { fw::semihost::write_field(k, v); }
}  // namespace

void report_stats(const char* name, const fixel::RenderStats& s, bool ok) {
  fw::semihost::write("FIXEL STATS ");
  fw::semihost::write(name);
  kv("triangles_in", s.triangles_in);
  kv("triangles_culled", s.triangles_culled);
  kv("triangles_clipped", s.triangles_clipped);
  kv("triangles_drawn", s.triangles_drawn);
  kv("pixels_covered", s.pixels_covered);
  kv("pixels_shaded", s.pixels_shaded);
  kv("ram_bytes", s.ram_bytes);
  kv("capacity_dropped", s.capacity_dropped);
  kv("bad_index", s.bad_index);
  kv("active_peak", s.active_peak);
  kv("refused", s.frame_refused ? 1u : 0u);
  kv("aborted", s.sink_aborted ? 1u : 0u);
  kv("ok", ok ? 1u : 0u);
  fw::semihost::write("\n");
}
int render_and_report(const fixel::Scene& scene, const fixel::RendererLimits& limits,
                      const fixel::RenderTarget& target, fixel::LineSink& sink, void* arena,
                      size_t arena_bytes, const char* name) {
  fixel::Renderer renderer(limits, arena, arena_bytes);
  if (!renderer.ok()) {
    fw::semihost::write("FIXEL arena too small\n");
    return 11;
  }
  fixel::RenderStats stats;
  const bool ok = renderer.render(scene, target, sink, &stats);
  report_stats(name, stats, ok);
  return ok ? 0 : 12;
}

}  // namespace fw
