// fixel-sim panel on the board table (boards/boards.json): every board with a
// simulated path shows exactly the direct render through its own link, the
// table's firmware-only boards and unknown names are input errors (exit 2, one
// line) that name the board and list the boards that can be used.
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_app.hpp"
#include "cli_support.hpp"
#include "common/board_desc.hpp"
#include "fixel_catch.hpp"
#include "show/simulated_board.hpp"

namespace fs = std::filesystem;

namespace {

using Run = fixel::testing::CliRun;

Run cli(std::vector<std::string> args) { return fixel::testing::run_fixel_sim(std::move(args)); }

fs::path fresh_dir(const std::string& name) { return fixel::testing::fresh_dir("fixel-simpanel", name); }

int lines(const std::string& s) { return fixel::testing::count_lines(s); }

const std::string kS1 = std::string(FIXEL_SOURCE_DIR) + "/host_sim/scenes/s1-sphere.json";

}  // namespace

TEST_CASE("panel: every board of boards.json with a simulated path shows the direct render",
          "[panel]") {
  const auto table = fixel::boards::load_boards(fixel::boards::default_boards_path());
  const fs::path out = fresh_dir("all");
  int run = 0;
  for (const auto& [name, d] : table) {
    if (!fixel::boards::has_simulated_path(d)) continue;  // firmware-only
    INFO("board " << name);
    const Run r = cli({"panel", "--scene", kS1, "--board", name, "--out",
                       (out / (name + ".png")).string(), "--json"});
    INFO(r.err);
    REQUIRE(r.rc == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["identical_to_render"] == true);
    CHECK(j["identical_pixels"] == j["pixels"]);
    CHECK(j["simulator_errors"].empty());
    CHECK(j["display_problem"] == "");
    CHECK(j["transport"] == d.transport);
    if (d.transport != "fbdev") CHECK(j["wire_bytes"].get<long>() >= j["frame_bytes"].get<long>());
    if (d.width) CHECK(j["width"] == d.width);
    CHECK(fs::file_size(out / (name + ".png")) > 100);
    ++run;
  }
  CHECK(run >= 13);  // the table has 16 boards, 3 of them firmware-only
  fs::remove_all(out);
}

TEST_CASE("panel: unknown and firmware-only boards are input errors listing the usable ones",
          "[panel]") {
  const fs::path out = fresh_dir("bad");
  Run r =
      cli({"panel", "--scene", kS1, "--board", "no-such-board", "--out", (out / "p.png").string()});
  CHECK(r.rc == 2);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find("unknown board \"no-such-board\"") != std::string::npos);
  CHECK(r.err.find("boards.json") != std::string::npos);
  for (const char* b :
       {"rpi-st7789-240x240", "gud-display", "linux-fbdev", "ft232h-ili9341", "lm3s6965evb"})
    CHECK(r.err.find(b) != std::string::npos);
  CHECK(r.err.find("microbit") == std::string::npos);

  r = cli({"panel", "--scene", kS1, "--board", "microbit", "--out", (out / "p.png").string()});
  CHECK(r.rc == 2);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find("--board microbit") != std::string::npos);
  CHECK(r.err.find("firmware-only") != std::string::npos);
  CHECK(r.err.find("gud-display") != std::string::npos);
  CHECK(fs::is_empty(out));  // no PNG for a refused board
  fs::remove_all(out);

  r = cli({"panel", "--help"});
  CHECK(r.rc == 0);
  CHECK(r.out.find("sim-ssd1351-128x128") !=
        std::string::npos);  // the help lists the table's boards
}
