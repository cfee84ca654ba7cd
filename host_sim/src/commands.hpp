// The subcommands behind fixel-sim, one function each (cmd_*.cpp), taking
// parsed options. They throw InputError for bad input; run_cli maps that to
// exit code 2. (panel, which needs the boards, is host_sim/show/cmd_panel.hpp.)
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "model/scene.hpp"
#include "src/renderers.hpp"

namespace fixel::host {

struct CommonOptions {
  std::optional<PixelFormat> format;  // --format
  std::optional<ShadingSpec> shading;     // --shading
  std::vector<std::string> limits;    // --limit NAME=VALUE (the core's RendererLimits)
  bool json = false;
};

struct RenderOptions : CommonOptions {
  std::string scene, out = "render.png";
  RendererKind renderer = RendererKind::fixed;
  bool stats = false;
};
int cmd_render(const RenderOptions& o, std::ostream& out);

struct CompareOptions : CommonOptions {
  std::vector<std::string> scenes;
  std::string outdir = "out";
  bool write_files = true;
};
int cmd_compare(const CompareOptions& o, std::ostream& out, std::ostream& err);

struct BenchOptions : CommonOptions {
  std::vector<std::string> scenes;
  int frames = 20;
  std::string renderer = "both";  // fixed | float | both
};
int cmd_bench(const BenchOptions& o, std::ostream& out, std::ostream& err);

int cmd_accuracy(bool json, std::ostream& out);

struct EstimateOptions : CommonOptions {
  std::string scene, cpu, qemu, firmware, rp2040_dir;
  double mhz = 133, bus_mhz = 62.5;
};
// Throws ToolMissing (src/estimate.hpp) when QEMU or the firmware image is missing and
// FrameDiffers when the emulated frame is not the host's.
int cmd_estimate(const EstimateOptions& o, std::ostream& out);

// A progress line for sweeps over several scenes: drawn on stderr only when it
// is a terminal, so logs and pipes stay quiet.
class Progress {
 public:
  // Active when `total` > 1 and `terminal` (default: err is std::cerr on a tty).
  Progress(std::ostream& err, size_t total);
  Progress(std::ostream& err, size_t total, bool terminal);
  void step(size_t index, const std::string& what);
  void done();

 private:
  std::ostream& err_;
  size_t total_;
  bool active_;
};

// Applies --format / --shading / --limit to a loaded scene.
void apply_overrides(LoadedScene& ls, const CommonOptions& o);
// Applies --limit NAME=VALUE options (throws InputError for a bad one).
void apply_limits(LoadedScene& ls, const std::vector<std::string>& limits);

}  // namespace fixel::host
