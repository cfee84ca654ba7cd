// fixel-sim render: one scene, one renderer, one PNG (+ statistics, and the renderer limits
// the scene needs: limits_for).
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "src/commands.hpp"
#include "src/core_scene.hpp"
#include "src/limits_for.hpp"
#include "src/output_files.hpp"

namespace fixel::host {
namespace {

// limits_for's result by field name, in RendererLimits' order.
std::vector<std::pair<const char*, long>> needed_limits(const LoadedScene& ls) {
  const fixel::RendererLimits l = limits_for(*make_core_scene(ls, ls.scene.format));
  return {{"max_width", l.max_width},         {"max_height", l.max_height},
          {"max_band_lines", l.max_band_lines}, {"max_bytes_per_pixel", l.max_bytes_per_pixel},
          {"max_vertices", l.max_vertices},   {"max_triangles", l.max_triangles},
          {"max_active", l.max_active},       {"max_pending", l.max_pending},
          {"max_objects", l.max_objects},     {"arena_bytes", static_cast<long>(fixel::Renderer::arena_bytes(l))}};
}

}  // namespace

int cmd_render(const RenderOptions& o, std::ostream& out) {
  LoadedScene ls = load_scene_and_meshes(o.scene);
  apply_overrides(ls, o);
  const RenderOutput r = render_with(o.renderer, ls, ls.scene.format);
  OutputFiles files;
  files.write_png(o.out, r.rgb);
  files.commit();
  if (o.json) {
    nlohmann::ordered_json j;
    j["scene"] = o.scene;
    j["renderer"] = o.renderer == RendererKind::fixed ? "fixed" : "float";
    j["width"] = r.width;
    j["height"] = r.height;
    j["format"] = fixel::pixel_format_name(r.format);
    j["out"] = o.out;
    for (const auto& [k, v] : r.stats) j["stats"][k] = v;
    if (o.renderer == RendererKind::fixed)
      for (const auto& [k, v] : needed_limits(ls)) j["limits_needed"][k] = v;
    out << j.dump() << "\n";
  } else if (o.stats) {
    out << "wrote " << o.out << " (" << r.width << "x" << r.height << ", "
        << fixel::pixel_format_name(r.format) << ", "
        << (o.renderer == RendererKind::fixed ? "fixed" : "float") << ")\n";
    for (const auto& [k, v] : r.stats) out << "  " << k << " " << v << "\n";
    if (o.renderer == RendererKind::fixed) {
      out << "limits the scene needs (limits_for):\n";
      for (const auto& [k, v] : needed_limits(ls)) out << "  " << k << " " << v << "\n";
    }
  }
  return 0;
}

}  // namespace fixel::host
