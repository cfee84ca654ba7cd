// fixel-sim panel: the core's render through a board's panel driver into its
// device simulators (cmd_panel.cpp). It sits above fixel_host with the boards,
// so that fixel_host itself links no transport.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace fixel::host {

struct PanelOptions {
  std::string scene, board, out = "panel.png";
  std::vector<std::string> limits;  // --limit NAME=VALUE
  bool json = false;
};
int cmd_panel(const PanelOptions& o, std::ostream& out);
// The boards of boards.json that have a simulated path, for --help.
std::string panel_board_list();

}  // namespace fixel::host
