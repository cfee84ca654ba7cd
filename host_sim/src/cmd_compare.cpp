// fixel-sim compare: the core against the double reference, in numbers
// (stdout, report.txt, report.json) and pictures (fixed, float, diff, sheet).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "src/commands.hpp"
#include "src/output_files.hpp"
#include "src/pictures.hpp"
#include "src/psf_font.hpp"

namespace fixel::host {
namespace {

struct SceneReport {
  std::string text;
  nlohmann::ordered_json json;
  std::vector<std::string> sheet_lines;
};

std::string pct(double v) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << v << " %";
  return os.str();
}

std::string db(double v) {
  if (std::isinf(v)) return "inf (identical)";
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << v << " dB";
  return os.str();
}

SceneReport report(const std::string& path, const SceneSpec& sc, const CompareStats& s,
                   const RenderOutput& fq, const RenderOutput* qfix, const RenderOutput* qref,
                   long own_geometry_diff) {
  SceneReport r;
  std::ostringstream t;
  t << "scene        " << path << " (" << sc.width << "x" << sc.height << ")\n";
  t << "pixels       " << s.pixels_covered << " covered of " << s.pixels_total
    << ", coverage mismatch " << s.coverage_mismatch << "\n";
  t << "PSNR         " << db(s.psnr_db) << "   (over the " << s.pixels_compared
    << " covered pixels)\n";
  t << "max |error|  R " << s.max_abs_err_rgb[0] << "  G " << s.max_abs_err_rgb[1] << "  B "
    << s.max_abs_err_rgb[2] << "  (LSB of 8 bits)\n";
  t << "within       0 LSB " << pct(s.pct_within_0) << ", 1 LSB " << pct(s.pct_within_1)
    << ", 2 LSB " << pct(s.pct_within_2) << "\n";
  t << "histogram    " << histogram_text(s) << "   (largest channel error: pixels)\n";
  // Coverage the core lost to its limits first (render_fixed throws FrameIncomplete for a
  // frame the core did not complete; a dropped triangle would show here): only then is the
  // reference's own snapping a possible cause of a coverage difference.
  const auto dropped = fq.stats.find("capacity_dropped");
  const long lost = dropped == fq.stats.end() ? 0 : dropped->second;
  if (lost > 0)
    throw std::runtime_error(path + ": the core dropped " + std::to_string(lost) +
                             " triangles (capacity): coverage is incomplete, not a snapping difference");
  t << "limits       the core's frame is complete (no triangle dropped, every line delivered)\n";
  t << "geometry     the reference rasterises the core's snapped vertices; its own double snapping "
       "would cover "
    << own_geometry_diff << " pixels differently\n";
  auto& j = r.json;
  j["scene"] = path;
  j["width"] = sc.width;
  j["height"] = sc.height;
  j["psnr_db"] =
      std::isinf(s.psnr_db) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.psnr_db);
  j["psnr_identical"] = std::isinf(s.psnr_db);
  j["max_abs_err"] = s.max_abs_err;
  j["max_abs_err_rgb"] = s.max_abs_err_rgb;
  j["pct_within_0"] = s.pct_within_0;
  j["pct_within_1"] = s.pct_within_1;
  j["pct_within_2"] = s.pct_within_2;
  j["coverage_mismatch"] = s.coverage_mismatch;
  j["pixels_covered"] = s.pixels_covered;
  j["pixels_compared"] = s.pixels_compared;
  j["pixels_total"] = s.pixels_total;
  j["mse"] = s.mse;
  j["own_geometry_coverage_diff"] = own_geometry_diff;
  {
    auto h = nlohmann::ordered_json::array();
    size_t last = 0;
    for (size_t e = 0; e < s.histogram.size(); ++e)
      if (s.histogram[e]) last = e;
    for (size_t e = 0; e <= last; ++e) h.push_back(s.histogram[e]);
    j["histogram"] = h;
  }
  if (qfix && qref) {
    long same = 0, compared = 0;
    for (size_t i = 0; i < fq.coverage.size(); ++i) {
      if (!qfix->coverage[i] && !qref->coverage[i]) continue;
      ++compared;
      same += qfix->rgb.px[i] == qref->rgb.px[i];
    }
    const double p =
        compared ? 100.0 * static_cast<double>(same) / static_cast<double>(compared) : 100.0;
    const std::string name = fixel::pixel_format_name(qfix->format);
    t << "quantised    " << name << ": " << same << " of " << compared
      << " covered pixels identical to the reference (" << pct(p) << ")\n";
    j["format"] = name;
    j["quantised_identical"] = same;
    j["quantised_compared"] = compared;
    j["pct_quantised_identical"] = p;
    if (qfix->format == PixelFormat::rgb565_be || qfix->format == PixelFormat::rgb565_le) {
      j["rgb565_identical"] = same;
      j["pct_rgb565_identical"] = p;
    }
  }
  for (const char* k : {"triangles_in", "triangles_culled", "triangles_clipped", "triangles_drawn",
                        "pixels_shaded", "ram_bytes"}) {
    auto it = fq.stats.find(k);
    if (it != fq.stats.end()) j["core_stats"][k] = it->second;
  }
  r.text = t.str();
  std::istringstream lines(r.text);
  for (std::string l; std::getline(lines, l);) r.sheet_lines.push_back(l);
  return r;
}

bool low_depth(PixelFormat f) {
  return f != PixelFormat::rgb888 && f != PixelFormat::xrgb8888;
}

}  // namespace

int cmd_compare(const CompareOptions& o, std::ostream& out, std::ostream& err) {
  // Validate every scene first: a bad one fails the sweep before any output exists.
  const std::vector<std::string> folders = sweep_folder_names(o.scenes);
  std::vector<LoadedScene> scenes;
  for (const auto& p : o.scenes) {
    scenes.push_back(load_scene_and_meshes(p));
    apply_overrides(scenes.back(), o);
  }
  std::string why_not;
  const auto font = PsfFont::load_default(&why_not);
  if (!font && o.write_files)
    err << "fixel-sim: warning: no font for the sheet's text: " << why_not << "\n";

  OutputFiles files;
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  std::string text_all;
  Progress progress(err, scenes.size());
  for (size_t i = 0; i < scenes.size(); ++i) {
    const LoadedScene& ls = scenes[i];
    progress.step(i, o.scenes[i]);
    // The 8-bit figures always come from RGB888 frames of both renderers.
    const RenderOutput fx = render_fixed(ls, PixelFormat::rgb888);
    const RenderOutput rf = render_reference(ls, PixelFormat::rgb888);
    const CompareStats st = compare_images(fx.rgb, rf.rgb, fx.coverage, rf.coverage);
    std::optional<RenderOutput> qf, qr;
    if (low_depth(ls.scene.format)) {
      qf = render_fixed(ls, ls.scene.format);
      qr = render_reference(ls, ls.scene.format);
    }
    // How much sharing the core's snapped vertices matters: the reference's own
    // double geometry pass, compared pixel by pixel for coverage.
    const RenderOutput own = render_reference_own_geometry(ls, PixelFormat::rgb888);
    long own_diff = 0;
    for (size_t k = 0; k < own.coverage.size(); ++k)
      own_diff += (own.coverage[k] != 0) != (fx.coverage[k] != 0);
    SceneReport rep =
        report(o.scenes[i], ls.scene, st, fx, qf ? &*qf : nullptr, qr ? &*qr : nullptr, own_diff);
    if (o.write_files) {
      std::string dir = o.outdir;
      if (scenes.size() > 1) dir += "/" + folders[i];
      files.make_dirs(dir);
      const Image diff =
          diff_heat_map(fx.rgb, rf.rgb, fx.coverage, rf.coverage, font ? &*font : nullptr);
      files.write_png(dir + "/fixed.png", fx.rgb);
      files.write_png(dir + "/float.png", rf.rgb);
      files.write_png(dir + "/diff.png", diff);
      const Image bare = diff_heat_map(fx.rgb, rf.rgb, fx.coverage, rf.coverage, nullptr, false);
      files.write_png(dir + "/sheet.png",
                      make_sheet(fx.rgb, rf.rgb, bare, rep.sheet_lines, font ? &*font : nullptr));
      files.write_text(dir + "/report.txt", rep.text);
      files.write_text(dir + "/report.json", rep.json.dump(2) + "\n");
      rep.text +=
          "wrote        " + dir + "/{fixed,float,diff,sheet}.png, report.txt, report.json\n";
    }
    text_all += (i ? "\n" : "") + rep.text;
    all.push_back(rep.json);
  }
  progress.done();
  files.commit();
  if (o.json)
    out << (all.size() == 1 ? all[0].dump() : all.dump()) << "\n";
  else
    out << text_all;
  return 0;
}

}  // namespace fixel::host
