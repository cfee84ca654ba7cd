// fixel-sim panel: the core's render pushed through a board's panel driver
// (core/include/fixel/display/) into that panel's device simulator
// (host_sim/devsim/), and what the glass shows written as PNG, turned back
// into the render's orientation. The transport (spidev, FT232H...) is
// simulated away: the driver's bytes go straight to the controller model.
// The scene is rendered at the panel's size and pixel format.
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "devsim/dcs_panel_sim.hpp"
#include "devsim/spi_device.hpp"
#include "devsim/ssd0323_sim.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel/display/ssd0323.hpp"
#include "src/commands.hpp"
#include "src/core_scene.hpp"
#include "src/errors.hpp"
#include "src/output_files.hpp"

namespace fixel::host {
namespace {

struct PanelRun {
  Image shown;         // the glass, in the render's orientation, 8-bit
  long identical = 0;  // pixels equal to the direct render at the panel's depth
  long pixels = 0;
  devsim::WireCounts wire;
  std::vector<std::string> errors;
  std::string problem;  // why the glass shows nothing (display off, asleep...)
  int width = 0, height = 0;
  PixelFormat format = PixelFormat::rgb565_be;
};

// Position on a glass of native size gw x gh of render pixel (x, y) for a
// rotation r (r * 90 degrees clockwise), render size w x h.
void glass_xy(int r, int w, int h, int x, int y, int& gx, int& gy) {
  switch (r & 3) {
    case 0:
      gx = x, gy = y;
      break;
    case 1:
      gx = h - 1 - y, gy = x;
      break;
    case 2:
      gx = w - 1 - x, gy = h - 1 - y;
      break;
    default:
      gx = y, gy = w - 1 - x;
      break;
  }
}

std::uint8_t six_to8(std::uint8_t v) {
  return static_cast<std::uint8_t>((v << 2) | (v >> 4));
}

PanelRun run_dcs(LoadedScene ls, const fixel::display::DcsPanelDesc& desc, devsim::DcsGlass glass,
                 std::uint8_t rot) {
  devsim::DcsPanelSim sim(glass);
  devsim::SimBus bus(sim);
  fixel::display::DcsPanel panel(bus, desc, rot, PixelFormat::rgb565_be);
  if (panel.init() != fixel::display::BusStatus::ok)
    throw std::runtime_error("panel init failed on the simulated bus");
  ls.scene.width = panel.width(), ls.scene.height = panel.height();
  const auto cs = make_core_scene(ls, panel.format());
  render_core_to(*cs, panel);
  PanelRun r;
  r.width = panel.width(), r.height = panel.height(), r.format = panel.format();
  const auto vis = sim.visible();
  const RenderOutput direct = render_fixed(ls, panel.format());
  r.shown = Image(r.width, r.height);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      int gx, gy;
      glass_xy(rot, r.width, r.height, x, y, gx, gy);
      const devsim::Rgb666 c = vis[static_cast<size_t>(gy) * glass.w + static_cast<size_t>(gx)];
      r.shown.at(x, y) = {six_to8(c.r), six_to8(c.g), six_to8(c.b)};
      const size_t at =
          (static_cast<size_t>(y) * static_cast<size_t>(r.width) + static_cast<size_t>(x)) * 2;
      const std::uint16_t v =
          static_cast<std::uint16_t>(direct.packed[at] << 8 | direct.packed[at + 1]);
      r.identical += devsim::rgb565_to_666(v) == c;
      ++r.pixels;
    }
  r.wire = bus.counts();
  r.errors = sim.errors();
  r.problem = sim.display_problem();
  return r;
}

PanelRun run_ssd0323(LoadedScene ls) {
  devsim::Ssd0323Sim sim;
  devsim::SimBus bus(sim);
  fixel::display::Ssd0323Panel panel(bus);
  if (panel.init() != fixel::display::BusStatus::ok)
    throw std::runtime_error("panel init failed on the simulated bus");
  ls.scene.width = panel.width(), ls.scene.height = panel.height();
  const auto cs = make_core_scene(ls, panel.format());
  render_core_to(*cs, panel);
  PanelRun r;
  r.width = panel.width(), r.height = panel.height(), r.format = panel.format();
  const auto vis = sim.visible();  // 64 rows x 64 bytes, high nibble left
  const RenderOutput direct = render_fixed(ls, panel.format());
  r.shown = Image(r.width, r.height);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const size_t at = static_cast<size_t>(y) * 64 + static_cast<size_t>(x / 2);
      const int g = (x % 2 == 0 ? vis[at] >> 4 : vis[at]) & 0xF;
      const int d = (x % 2 == 0 ? direct.packed[at] >> 4 : direct.packed[at]) & 0xF;
      const auto v = static_cast<std::uint8_t>(g * 17);
      r.shown.at(x, y) = {v, v, v};
      r.identical += g == d;
      ++r.pixels;
    }
  r.wire = bus.counts();
  r.errors = sim.errors();
  r.problem = sim.display_problem();
  return r;
}

struct Board {
  const char* name;
  const char* what;
  std::function<PanelRun(const LoadedScene&)> run;
};

const std::vector<Board>& boards() {
  static const std::vector<Board> b = {
      {"rpi-st7789-240x240", "ST7789 1.3\" 240x240 IPS (240x320 RAM), RGB565",
       [](const LoadedScene& ls) {
         return run_dcs(ls, fixel::display::kSt7789_240x240, devsim::glass_st7789_240x240(), 0);
       }},
      {"rpi-ili9341-320x240", "ILI9341 240x320 TFT turned to landscape, RGB565",
       [](const LoadedScene& ls) {
         return run_dcs(ls, fixel::display::kIli9341_240x320, devsim::glass_ili9341_240x320(), 1);
       }},
      {"ft232h-ili9341", "ILI9341 behind an FT232H (the bridge simulated away), portrait, RGB565",
       [](const LoadedScene& ls) {
         return run_dcs(ls, fixel::display::kIli9341_240x320, devsim::glass_ili9341_240x320(), 0);
       }},
      {"lm3s6965evb", "SSD0323 128x64 4-bit grey OLED (the QEMU board's)",
       [](const LoadedScene& ls) { return run_ssd0323(ls); }},
  };
  return b;
}

}  // namespace

std::string panel_board_list() {
  std::string s;
  for (const auto& b : boards()) s += std::string(s.empty() ? "" : ", ") + b.name;
  return s;
}

int cmd_panel(const PanelOptions& o, std::ostream& out) {
  const Board* board = nullptr;
  for (const auto& b : boards())
    if (o.board == b.name) board = &b;
  if (!board)
    throw InputError("--board: unknown board \"" + o.board + "\" (known: " + panel_board_list() +
                     ")");
  const LoadedScene ls = load_scene_and_meshes(o.scene);
  const PanelRun r = board->run(ls);
  OutputFiles files;
  write_png(files.stage(o.out), r.shown);
  files.commit();
  const bool same = r.identical == r.pixels;
  if (o.json) {
    nlohmann::ordered_json j;
    j["board"] = o.board;
    j["width"] = r.width;
    j["height"] = r.height;
    j["format"] = fixel::pixel_format_name(r.format);
    j["identical_to_render"] = same;
    j["identical_pixels"] = r.identical;
    j["bytes_command"] = r.wire.command_bytes;
    j["bytes_parameters"] = r.wire.data_bytes;
    j["bytes_pixels"] = r.wire.pixel_bytes;
    j["simulator_errors"] = r.errors;
    j["display_problem"] = r.problem;
    out << j.dump() << "\n";
  } else {
    out << "panel " << o.board << " (" << board->what << "): " << r.width << "x" << r.height << " "
        << fixel::pixel_format_name(r.format) << "\n"
        << "  bytes on the wire: " << r.wire.command_bytes << " command, " << r.wire.data_bytes
        << " parameter, " << r.wire.pixel_bytes << " pixel\n"
        << "  glass equals the direct render: " << (same ? "yes" : "no") << " (" << r.identical
        << " of " << r.pixels << " pixels)\n";
    if (!r.problem.empty()) out << "  display: " << r.problem << "\n";
    for (const auto& e : r.errors) out << "  simulator: " << e << "\n";
    out << "  wrote " << o.out << "\n";
  }
  return same && r.errors.empty() && r.problem.empty() ? 0 : 1;
}

}  // namespace fixel::host
