#include "cli/cli_app.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>

#include "model/errors.hpp"
#include "show/cmd_panel.hpp"
#include "src/commands.hpp"
#include "src/core_scene.hpp"
#include "src/estimate.hpp"

namespace fixel::host {
namespace {

PixelFormat format_from(const std::string& s) {
  PixelFormat f;
  if (!fixel::parse_pixel_format(s.c_str(), f)) {
    std::string list;
    for (int k = 0; k < fixel::kPixelFormatCount; ++k)
      list += std::string(k ? ", " : "") + fixel::pixel_format_name(static_cast<PixelFormat>(k));
    throw InputError("--format: unknown pixel format \"" + s + "\" (expected one of: " + list +
                     ", rgb565, bgr565)");
  }
  return f;
}

ShadingSpec shading_from(const std::string& s) {
  ShadingSpec m;
  if (!parse_shading(s, m))
    throw InputError("--shading: unknown shading \"" + s + "\" (expected flat, gouraud or phong)");
  return m;
}

void common(const std::string& fmt, const std::string& sh, CommonOptions& o) {
  if (!fmt.empty()) o.format = format_from(fmt);
  if (!sh.empty()) o.shading = shading_from(sh);
}

// An output path option given as "" would write "/fixed.png" or nothing sensible.
void not_empty(const std::string& value, const char* option) {
  if (value.empty()) throw InputError(std::string(option) + ": empty path");
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

// "unknown subcommand "rendr" (did you mean "render"? subcommands: ...)", or "" when
// `word` is a subcommand or an option.
std::string unknown_subcommand(const CLI::App& app, const std::string& word) {
  if (word.empty() || word[0] == '-') return "";
  std::string list, best;
  size_t best_d = 3;  // suggest only within two edits
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string& name = sub->get_name();
    if (name == word) return "";
    list += (list.empty() ? "" : ", ") + name;
    const size_t d = edit_distance(word, name);
    if (d < best_d) best_d = d, best = name;
  }
  return "unknown subcommand \"" + word + "\" (" +
         (best.empty() ? "" : "did you mean \"" + best + "\"? ") + "subcommands: " + list + ")";
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "fixel-sim: render fixel scenes on the host, compare the fixed-point core with the double "
      "reference"};
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  fixel-sim compare --scene host_sim/scenes/default.json --outdir out/default\n"
      "  fixel-sim render --scene host_sim/scenes/s1-sphere.json --out s1.png --stats\n"
      "  fixel-sim bench --scene host_sim/scenes/s1-sphere.json --frames 50\n"
      "  fixel-sim estimate --scene host_sim/scenes/s1-sphere.json --cpu cortex-m0plus --mhz 133 --bus-mhz 62.5\n"
      "Run 'fixel-sim <subcommand> --help' for each subcommand's options.");

  std::string fmt, sh, renderer = "fixed";
  RenderOptions ro;
  auto* render = app.add_subcommand("render", "render a scene to a PNG");
  render->add_option("--scene", ro.scene, "scene JSON file")->required();
  render->add_option("--out", ro.out, "output PNG (default render.png)");
  render
      ->add_option("--renderer", renderer, "fixed (the core, default) or float (double reference)")
      ->check(CLI::IsMember({"fixed", "float"}));
  render->add_option(
      "--format", fmt,
      "pixel format: rgb888, rgb565, rgb565_le, bgr565, rgb666, xrgb8888, grey4, mono1 ...");
  render->add_option("--shading", sh, "override every object's shading: flat, gouraud, phong");
  render->add_flag("--stats", ro.stats, "print the render statistics");
  render->add_option("--limit", ro.limits, "a core limit instead of the generous default (repeatable), e.g. max_vertices=1000; a frame it cannot hold fails (exit 3)");
  render->add_flag("--json", ro.json, "print the statistics as one JSON object");
  render->footer(
      "Examples:\n"
      "  fixel-sim render --scene host_sim/scenes/s1-sphere.json --out s1.png\n"
      "  fixel-sim render --scene host_sim/scenes/s1-sphere.json --format rgb565 --shading gouraud "
      "--stats\n"
      "  fixel-sim render --scene host_sim/scenes/default.json --renderer float --json");

  CompareOptions co;
  auto* compare =
      app.add_subcommand("compare", "render with the core and the double reference and compare");
  compare->add_option("--scene", co.scenes, "scene JSON file (repeat for a sweep)")->required();
  compare->add_option(
      "--outdir", co.outdir,
      "directory for fixed.png float.png diff.png sheet.png report.{txt,json} (default out)");
  compare->add_option("--format", fmt,
                      "also count pixels identical to the reference quantised to this format");
  compare->add_option("--shading", sh, "override every object's shading: flat, gouraud, phong");
  compare->add_option("--limit", co.limits, "a core limit instead of the generous default (repeatable), e.g. max_vertices=1000; a frame it cannot hold fails (exit 3)");
  compare->add_flag("--json", co.json,
                    "print the figures as one JSON object (an array for several scenes)");
  compare->footer(
      "Examples:\n"
      "  fixel-sim compare --scene host_sim/scenes/default.json --outdir out/default\n"
      "  fixel-sim compare --scene host_sim/scenes/s1-sphere.json --format rgb565 --json\n"
      "  fixel-sim compare --scene a.json --scene b.json --outdir out/sweep   (one subdirectory "
      "per scene)");

  bool acc_json = false;
  auto* accuracy = app.add_subcommand("accuracy", "lighting and specular-table accuracy figures");
  accuracy->add_flag("--json", acc_json, "print them as one JSON object");
  accuracy->footer("Examples:\n  fixel-sim accuracy\n  fixel-sim accuracy --json");

  BenchOptions bo;
  auto* bench =
      app.add_subcommand("bench", "time N frames per shading mode (ns/frame, ns/covered pixel)");
  bench->add_option("--scene", bo.scenes, "scene JSON file (repeat for a sweep)")->required();
  bench->add_option("--frames", bo.frames, "frames per measurement (default 20)")
      ->check(CLI::Range(1, 100000));
  bench
      ->add_option("--renderer", bo.renderer,
                   "fixed, float or both (default; the ratio is measured in the same run)")
      ->check(CLI::IsMember({"fixed", "float", "both"}));
  bench->add_option("--shading", sh, "measure only this shading mode");
  bench->add_option("--format", fmt, "pixel format of the frames");
  bench->add_flag("--json", bo.json, "print the figures as JSON");
  bench->footer(
      "Examples:\n"
      "  fixel-sim bench --scene host_sim/scenes/s1-sphere.json --frames 50\n"
      "  valgrind --tool=callgrind fixel-sim bench --scene host_sim/scenes/s1-sphere.json "
      "--renderer fixed --shading phong --frames 1");

  EstimateOptions eo;
  auto* estimate = app.add_subcommand(
      "estimate", "run one frame on an emulated MCU core (QEMU -icount; rp2040js cycles for cortex-m0plus) and estimate "
      "its frame rate");
  estimate->add_option("--scene", eo.scene, "scene JSON file")->required();
  estimate->add_option("--cpu", eo.cpu, "core: " + estimate_cpu_list())->required();
  estimate->add_option("--mhz", eo.mhz, "core clock in MHz (default 133)");
  estimate->add_option("--bus-mhz", eo.bus_mhz, "panel bus clock in MHz (default 62.5)");
  estimate->add_option("--format", fmt, "pixel format of the panel (default: the scene's)");
  estimate->add_option("--shading", sh, "override every object's shading: flat, gouraud, phong");
  estimate->add_option("--qemu", eo.qemu, "QEMU program (default qemu-system-arm / qemu-system-riscv32 on PATH)");
  estimate->add_option("--firmware", eo.firmware,
                       "scene runner ELF, or .bin for cortex-m0plus (default: this build tree's, for --cpu)");
  estimate->add_option("--rp2040-dir", eo.rp2040_dir,
                       "cortex-m0plus: the rp2040 tests' work directory with emu/ and pico-runner/ "
                       "(default: this build tree's tests/rp2040)");
  estimate->footer(
      "Exit codes: 0 estimated, 1 the emulated frame differs from the host's (or the run failed),\n"
      "2 bad input, 3 frame incomplete, 4 the emulator (QEMU; node, rp2040js) or the scene runner image is missing.\n"
      "Examples:\n"
      "  fixel-sim estimate --scene host_sim/scenes/s1-sphere.json --cpu cortex-m0plus --mhz 133 --bus-mhz 62.5\n"
      "  fixel-sim estimate --scene host_sim/scenes/default.json --cpu rv32imc --mhz 160 --bus-mhz 40");

  PanelOptions po;
  auto* panel = app.add_subcommand(
      "panel", "push the render through a board's panel driver into its simulator");
  panel->add_option("--scene", po.scene, "scene JSON file")->required();
  panel->add_option("--board", po.board, "board: " + panel_board_list())->required();
  panel->add_option("--out", po.out, "PNG of what the panel shows (default panel.png)");
  panel->add_flag("--json", po.json, "print the transfer statistics as JSON");
  panel->add_option("--limit", po.limits, "a core limit instead of the generous default (repeatable), e.g. max_vertices=1000; a frame it cannot hold fails (exit 3)");
  panel->footer(
      "Examples:\n"
      "  fixel-sim panel --scene host_sim/scenes/s1-sphere.json --board rpi-st7789-240x240 --out "
      "st7789.png\n"
      "  fixel-sim panel --scene host_sim/scenes/default.json --board lm3s6965evb --out oled.png "
      "--json");

  if (args.size() > 1) {
    const std::string unknown = unknown_subcommand(app, args[1]);
    if (!unknown.empty()) {
      err << "fixel-sim: error: " << unknown << "\n";
      return 2;
    }
  }
  std::vector<std::string> rev(args.rbegin(), args.rend());
  if (!rev.empty()) rev.pop_back();  // argv[0]
  try {
    app.parse(rev);
  } catch (const CLI::CallForHelp& e) {
    out << app.help();  // for the subcommand when "sub --help"
    return 0;
  } catch (const CLI::CallForAllHelp& e) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      out << app.help();
      return 0;
    }
    err << "fixel-sim: error: " << e.what() << "\n";
    return 2;
  }

  try {
    if (*render) {
      not_empty(ro.out, "--out");
      common(fmt, sh, ro);
      ro.renderer = renderer == "float" ? RendererKind::reference : RendererKind::fixed;
      return cmd_render(ro, out);
    }
    if (*compare) {
      not_empty(co.outdir, "--outdir");
      common(fmt, sh, co);
      return cmd_compare(co, out, err);
    }
    if (*accuracy) return cmd_accuracy(acc_json, out);
    if (*bench) {
      common(fmt, sh, bo);
      return cmd_bench(bo, out, err);
    }
    if (*estimate) {
      common(fmt, sh, eo);
      return cmd_estimate(eo, out);
    }
    if (*panel) {
      not_empty(po.out, "--out");
      return cmd_panel(po, out);
    }
  } catch (const FrameIncomplete& e) {
    err << "fixel-sim: frame incomplete: " << e.what() << "\n";
    return 3;
  } catch (const InputError& e) {
    err << "fixel-sim: error: " << e.what() << "\n";
    return 2;
  } catch (const ToolMissing& e) {
    err << "fixel-sim: error: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    err << "fixel-sim: failed: " << e.what() << "\n";
    return 1;
  }
  return 1;
}

}  // namespace fixel::host
