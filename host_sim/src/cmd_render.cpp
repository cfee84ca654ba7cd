// fixel-sim render: one scene, one renderer, one PNG (+ statistics).
#include <nlohmann/json.hpp>

#include "src/commands.hpp"
#include "src/output_files.hpp"

namespace fixel::host {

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
    out << j.dump() << "\n";
  } else if (o.stats) {
    out << "wrote " << o.out << " (" << r.width << "x" << r.height << ", "
        << fixel::pixel_format_name(r.format) << ", "
        << (o.renderer == RendererKind::fixed ? "fixed" : "float") << ")\n";
    for (const auto& [k, v] : r.stats) out << "  " << k << " " << v << "\n";
  }
  return 0;
}

}  // namespace fixel::host
