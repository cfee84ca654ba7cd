// fixel-sim bench: N frames per shading mode in one process; ns per frame and
// per covered pixel, and the fixed/float ratio measured in the same run.
// (Wall-clock figures are for ratios; deterministic counts come from running
// this under callgrind with --renderer fixed, which renders nothing else.)
#include <chrono>
#include <iomanip>
#include <nlohmann/json.hpp>

#include "src/commands.hpp"

namespace fixel::host {
namespace {

struct Timing {
  double ns_per_frame = 0, ns_per_pixel = 0;
  long pixels = 0;
};

Timing time_frames(RendererKind k, const LoadedScene& ls, int frames) {
  auto loop = make_frame_loop(k, ls, ls.scene.format);
  loop->frame();  // warm-up: tables, caches
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) loop->frame();
  const auto t1 = std::chrono::steady_clock::now();
  Timing t;
  t.pixels = loop->pixels_covered();
  t.ns_per_frame = std::chrono::duration<double, std::nano>(t1 - t0).count() / frames;
  t.ns_per_pixel = t.pixels ? t.ns_per_frame / static_cast<double>(t.pixels) : 0;
  return t;
}

}  // namespace

int cmd_bench(const BenchOptions& o, std::ostream& out, std::ostream& err) {
  std::vector<LoadedScene> scenes;
  for (const auto& p : o.scenes) {
    scenes.push_back(load_scene_and_meshes(p));
    if (o.format) scenes.back().scene.format = *o.format;
  }
  std::vector<ShadingSpec> modes = {ShadingSpec::flat, ShadingSpec::gouraud, ShadingSpec::phong};
  if (o.shading) modes = {*o.shading};
  const bool do_fixed = o.renderer != "float", do_float = o.renderer != "fixed";
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  Progress progress(err, scenes.size() * modes.size());
  size_t step = 0;
  for (size_t si = 0; si < scenes.size(); ++si) {
    nlohmann::ordered_json js;
    js["scene"] = o.scenes[si];
    js["frames"] = o.frames;
    js["width"] = scenes[si].scene.width;
    js["height"] = scenes[si].scene.height;
    js["format"] = fixel::pixel_format_name(scenes[si].scene.format);
    if (!o.json) {
      out << o.scenes[si] << ": " << o.frames << " frames, " << scenes[si].scene.width << "x"
          << scenes[si].scene.height << " " << fixel::pixel_format_name(scenes[si].scene.format)
          << "\n";
      out << "  shading   covered px   fixed ns/frame  ns/px    float ns/frame  ns/px    "
             "float/fixed\n";
    }
    for (ShadingSpec m : modes) {
      progress.step(step++, o.scenes[si] + " " + to_string(m));
      LoadedScene ls = scenes[si];
      override_shading(ls.scene, m);
      Timing f, r;
      if (do_fixed) f = time_frames(RendererKind::fixed, ls, o.frames);
      if (do_float) r = time_frames(RendererKind::reference, ls, o.frames);
      nlohmann::ordered_json jm;
      jm["shading"] = to_string(m);
      jm["pixels_covered"] = do_fixed ? f.pixels : r.pixels;
      if (do_fixed)
        jm["fixed_ns_per_frame"] = f.ns_per_frame, jm["fixed_ns_per_pixel"] = f.ns_per_pixel;
      if (do_float)
        jm["float_ns_per_frame"] = r.ns_per_frame, jm["float_ns_per_pixel"] = r.ns_per_pixel;
      if (do_fixed && do_float && f.ns_per_frame > 0)
        jm["float_over_fixed"] = r.ns_per_frame / f.ns_per_frame;
      js["modes"].push_back(jm);
      if (!o.json) {
        out << std::fixed << "  " << std::left << std::setw(9) << to_string(m) << std::right
            << std::setw(11) << (do_fixed ? f.pixels : r.pixels);
        if (do_fixed)
          out << std::setw(17) << std::setprecision(0) << f.ns_per_frame << std::setw(8)
              << std::setprecision(1) << f.ns_per_pixel;
        else
          out << std::setw(25) << "-";
        if (do_float)
          out << std::setw(18) << std::setprecision(0) << r.ns_per_frame << std::setw(8)
              << std::setprecision(1) << r.ns_per_pixel;
        else
          out << std::setw(26) << "-";
        if (do_fixed && do_float && f.ns_per_frame > 0)
          out << std::setw(12) << std::setprecision(2) << r.ns_per_frame / f.ns_per_frame;
        out << "\n";
      }
    }
    all.push_back(js);
  }
  progress.done();
  if (o.json) out << (all.size() == 1 ? all[0].dump() : all.dump()) << "\n";
  return 0;
}

}  // namespace fixel::host
