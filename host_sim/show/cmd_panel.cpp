// fixel-sim panel: the core's render pushed through a board's panel driver
// (core/include/fixel/display/) over the board's simulated link into its
// device simulators, and what the viewer sees written as PNG, turned back into
// the render's orientation. Every board of boards/boards.json (or
// $FIXEL_BOARDS) that has a simulated path is available: the boards loader
// (boards/common/board_desc) reads the table and show/simulated_board
// builds the driver on its link (spidev boards on a perfect wire, FT232H boards
// through the MPSSE simulator, GUD boards on the GUD device simulator, fbdev on
// an 800x600x16 memory frame buffer, lm3s6965evb's SSD0323). The scene is
// rendered at the panel's size and pixel format, and the shown frame is
// compared byte for byte with render_fixed's frame.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/board_desc.hpp"
#include "model/errors.hpp"
#include "show/cmd_panel.hpp"
#include "show/simulated_board.hpp"
#include "src/commands.hpp"
#include "src/core_scene.hpp"
#include "src/output_files.hpp"

namespace fixel::host {
namespace {

// The boards of the table that have a simulated path, by name (without building any).
std::vector<std::string> simulated_names(const std::map<std::string, boards::BoardDesc>& table) {
  std::vector<std::string> names;
  for (const auto& [name, d] : table)
    if (boards::has_simulated_path(d)) names.push_back(name);
  return names;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::map<std::string, boards::BoardDesc> board_table() {
  const std::string path = boards::default_boards_path();
  try {
    return boards::load_boards(path);
  } catch (const boards::BoardError& e) {
    throw InputError(e.what());
  }
}

}  // namespace

std::string panel_board_list() {
  try {
    return joined(simulated_names(boards::load_boards(boards::default_boards_path())));
  } catch (const std::exception& e) {
    return std::string("(board table not readable: ") + e.what() + ")";
  }
}

int cmd_panel(const PanelOptions& o, std::ostream& out) {
  const auto table = board_table();
  const auto it = table.find(o.board);
  if (it == table.end())
    throw InputError(
        "--board: unknown board \"" + o.board + "\" in " +
        std::filesystem::path(boards::default_boards_path()).lexically_normal().string() +
        " (known: " + joined(simulated_names(table)) + ")");
  const boards::BoardDesc& d = it->second;
  std::unique_ptr<boards::SimulatedBoard> sb;
  try {
    sb = boards::make_simulated_board(d);
  } catch (const boards::BoardError& e) {
    throw InputError("--board " + o.board + ": " + e.what() +
                     " (boards with a simulated path: " + joined(simulated_names(table)) + ")");
  }
  display::Panel& panel = sb->panel();
  if (panel.init() != display::BusStatus::ok)
    throw std::runtime_error("board " + o.board + ": panel init failed on the simulated link");

  LoadedScene ls = load_scene_and_meshes(o.scene);
  apply_limits(ls, o.limits);
  ls.scene.width = panel.width();
  ls.scene.height = panel.height();
  ls.scene.format = panel.format();
  const auto cs = make_core_scene(ls, panel.format());
  const std::uint64_t wire0 = sb->wire_bytes();
  render_core_to(*cs, panel);
  const std::uint64_t wire = sb->wire_bytes() - wire0;

  const int w = panel.width(), h = panel.height();
  const PixelFormat f = panel.format();
  const std::vector<std::uint8_t> shown = sb->shown_frame();
  const RenderOutput direct = render_fixed(ls, f);
  if (shown.size() != direct.packed.size())
    throw std::runtime_error("board " + o.board + ": the shown frame has " +
                             std::to_string(shown.size()) + " bytes, the render " +
                             std::to_string(direct.packed.size()));
  const Image glass = unpack_frame(shown, w, h, f);
  long identical = 0;
  for (size_t i = 0; i < glass.px.size(); ++i) identical += glass.px[i] == direct.rgb.px[i];
  const bool same = shown == direct.packed;
  const auto errors = sb->errors();
  const std::string problem = sb->display_problem();
  const std::uint64_t frame_bytes = std::uint64_t(line_bytes(f, panel.width())) * panel.height();

  OutputFiles files;
  files.write_png(o.out, glass);
  files.commit();
  if (o.json) {
    nlohmann::ordered_json j;
    j["board"] = o.board;
    j["panel"] = d.panel;
    j["transport"] = d.transport;
    j["width"] = w;
    j["height"] = h;
    j["format"] = fixel::pixel_format_name(f);
    j["identical_to_render"] = same;
    j["identical_pixels"] = identical;
    j["pixels"] = long(w) * h;
    j["wire_bytes"] = wire;  // SPI bytes, or USB bytes (FT232H, GUD); 0 for a memory frame buffer
    j["frame_bytes"] = frame_bytes;
    j["simulator_errors"] = errors;
    j["display_problem"] = problem;
    out << j.dump() << "\n";
  } else {
    out << "panel " << o.board << " (" << d.description << "): " << w << "x" << h << " "
        << fixel::pixel_format_name(f) << " over " << d.transport << " (simulated)\n"
        << "  bytes on the link: " << wire << " for a frame of " << frame_bytes << " pixel bytes\n"
        << "  shown frame equals the direct render: " << (same ? "yes" : "no") << " (" << identical
        << " of " << long(w) * h << " pixels)\n";
    if (!problem.empty()) out << "  display: " << problem << "\n";
    for (const auto& e : errors) out << "  simulator: " << e << "\n";
    out << "  wrote " << o.out << "\n";
  }
  return same && errors.empty() && problem.empty() ? 0 : 1;
}

}  // namespace fixel::host
