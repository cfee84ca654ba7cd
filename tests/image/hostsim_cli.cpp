// fixel-sim end to end through run_cli: the bad-input corpus (exit 2, one
// error line naming the file and field or line, no output left behind), and
// compare's outputs and JSON keys on a good scene.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_app.hpp"
#include "cli_support.hpp"
#include "fixel_catch.hpp"

using fixel::host::run_cli;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = FIXEL_SOURCE_DIR;
const fs::path kBad = kSource / "tests" / "data" / "bad_scenes";

using Run = fixel::testing::CliRun;

Run cli(std::vector<std::string> args) { return fixel::testing::run_fixel_sim(std::move(args)); }

fs::path fresh_dir(const std::string& name) { return fixel::testing::fresh_dir("fixel-hostsim", name); }

bool empty_dir(const fs::path& d) {
  return !fs::exists(d) || fs::is_empty(d);
}

int lines(const std::string& s) { return fixel::testing::count_lines(s); }

}  // namespace

TEST_CASE("every bad scene fails with exit 2, one precise line and no output") {
  std::ifstream manifest(kBad / "expected.txt");
  REQUIRE(manifest);
  int cases = 0;
  const fs::path out = fresh_dir("bad");
  for (std::string line; std::getline(manifest, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    REQUIRE(tab != std::string::npos);
    const std::string file = line.substr(0, tab), expect = line.substr(tab + 1);
    const std::string scene = (kBad / file).string();
    for (const std::string cmd : {"render", "compare"}) {
      INFO(cmd << " " << file);
      const Run r = cmd == std::string("render")
                        ? cli({"render", "--scene", scene, "--out", (out / "x.png").string()})
                        : cli({"compare", "--scene", scene, "--outdir", (out / "cmp").string()});
      CHECK(r.rc == 2);
      CHECK(lines(r.err) == 1);
      CHECK(r.err.rfind("fixel-sim: error: ", 0) == 0);
      // Names the file: the scene, or for OBJ content errors the OBJ file.
      const bool names_file =
          r.err.find(file) != std::string::npos || r.err.find(".obj:") != std::string::npos;
      CHECK(names_file);
      CHECK(r.err.find(expect) != std::string::npos);
      CHECK(r.out.empty());
      CHECK(empty_dir(out));
    }
    ++cases;
  }
  CHECK(cases >= 15);
  fs::remove_all(out);
}

TEST_CASE("bad options and a missing scene file exit 2 with one line") {
  const fs::path out = fresh_dir("badopt");
  const std::string s1 = (kSource / "host_sim" / "scenes" / "s1-sphere.json").string();
  Run r = cli({"render", "--scene", s1, "--format", "rgb999", "--out", (out / "x.png").string()});
  CHECK(r.rc == 2);
  CHECK(r.err.find("--format: unknown pixel format \"rgb999\"") != std::string::npos);
  r = cli({"render", "--scene", (out / "nope.json").string(), "--out", (out / "x.png").string()});
  CHECK(r.rc == 2);
  CHECK(r.err.find("nope.json: scene file not found") != std::string::npos);
  r = cli({"render", "--scene", s1, "--shading", "toon"});
  CHECK(r.rc == 2);
  r = cli({"panel", "--scene", s1, "--board", "no-such-board", "--out", (out / "p.png").string()});
  CHECK(r.rc == 2);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find("no-such-board") != std::string::npos);
  r = cli({"frobnicate"});
  CHECK(r.rc == 2);
  CHECK(empty_dir(out));
  fs::remove_all(out);
}

TEST_CASE("every subcommand's --help shows examples") {
  for (const std::string sub : {"render", "compare", "accuracy", "bench", "panel"}) {
    INFO(sub);
    const Run r = cli({sub, "--help"});
    CHECK(r.rc == 0);
    CHECK(r.out.find("Examples:") != std::string::npos);
    CHECK(r.out.find("fixel-sim " + sub) != std::string::npos);
  }
}

TEST_CASE("compare writes the images and the report, and --json has the keys") {
  const fs::path out = fresh_dir("cmp");
  const std::string scene = (kSource / "host_sim" / "scenes" / "coloured-lights.json").string();
  const Run r =
      cli({"compare", "--scene", scene, "--outdir", out.string(), "--json", "--format", "rgb565"});
  REQUIRE(r.rc == 0);
  CHECK(r.err.empty());  // not a terminal: no progress line
  for (const char* f :
       {"fixed.png", "float.png", "diff.png", "sheet.png", "report.txt", "report.json"})
    CHECK(fs::exists(out / f));
  CHECK(std::distance(fs::directory_iterator(out), fs::directory_iterator()) ==
        6);  // no temporaries left
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"psnr_db", "max_abs_err", "pct_within_0", "pct_within_1", "pct_within_2",
                        "coverage_mismatch", "pixels_covered", "histogram", "rgb565_identical",
                        "pct_rgb565_identical"})
    CHECK(j.contains(k));
  CHECK(j["pixels_covered"].get<long>() > 1000);
  const auto file = nlohmann::json::parse(std::ifstream(out / "report.json"));
  CHECK(file["max_abs_err"] == j["max_abs_err"]);
  fs::remove_all(out);
}

TEST_CASE("a sweep over two scenes stays quiet off a terminal and writes one directory each") {
  const fs::path out = fresh_dir("sweep");
  const std::string a = (kSource / "host_sim" / "scenes" / "spec-sweep.json").string();
  const std::string b = (kSource / "host_sim" / "scenes" / "obj-model.json").string();
  const Run r = cli({"compare", "--scene", a, "--scene", b, "--outdir", out.string()});
  REQUIRE(r.rc == 0);
  CHECK(r.err.empty());
  CHECK(fs::exists(out / "spec-sweep" / "sheet.png"));
  CHECK(fs::exists(out / "obj-model" / "report.json"));
  CHECK(r.out.find("PSNR") != std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("render --json prints the core's statistics") {
  const fs::path out = fresh_dir("render");
  const std::string s1 = (kSource / "host_sim" / "scenes" / "s1-sphere.json").string();
  const Run r = cli({"render", "--scene", s1, "--out", (out / "s1.png").string(), "--json",
                     "--shading", "gouraud"});
  REQUIRE(r.rc == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["stats"]["triangles_in"] == 2208);
  CHECK(j["stats"]["pixels_shaded"] == j["stats"]["pixels_covered"]);
  CHECK(j["format"] == "rgb565_be");
  CHECK(fs::exists(out / "s1.png"));
  fs::remove_all(out);
}

TEST_CASE("bench reports every shading mode for both renderers") {
  const std::string s1 = (kSource / "host_sim" / "scenes" / "spec-sweep.json").string();
  const Run r = cli({"bench", "--scene", s1, "--frames", "1", "--json"});
  REQUIRE(r.rc == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["modes"].size() == 3);
  for (const auto& m : j["modes"]) {
    CHECK(m["fixed_ns_per_frame"].get<double>() > 0);
    CHECK(m["float_ns_per_frame"].get<double>() > 0);
    CHECK(m.contains("float_over_fixed"));
  }
  const Run f = cli({"bench", "--scene", s1, "--frames", "1", "--renderer", "fixed", "--shading",
                     "phong", "--json"});
  REQUIRE(f.rc == 0);
  const auto jf = nlohmann::json::parse(f.out);
  REQUIRE(jf["modes"].size() == 1);
  CHECK_FALSE(jf["modes"][0].contains("float_ns_per_frame"));
}

TEST_CASE("panel: every board's simulated glass shows exactly the direct render") {
  const fs::path out = fresh_dir("panel");
  const std::string s1 = (kSource / "host_sim" / "scenes" / "s1-sphere.json").string();
  for (const std::string board :
       {"rpi-st7789-240x240", "rpi-ili9341-320x240", "ft232h-ili9341", "lm3s6965evb"}) {
    INFO(board);
    const Run r = cli({"panel", "--scene", s1, "--board", board, "--out",
                       (out / (board + ".png")).string(), "--json"});
    CHECK(r.rc == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["identical_to_render"] == true);
    CHECK(j["simulator_errors"].empty());
    CHECK(j["wire_bytes"].get<long>() > 0);
    CHECK(fs::exists(out / (board + ".png")));
  }
  fs::remove_all(out);
}

TEST_CASE("an unknown subcommand suggests the nearest one") {
  Run r = cli({"rendr", "--scene", "x.json"});
  CHECK(r.rc == 2);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find("unknown subcommand \"rendr\" (did you mean \"render\"?") != std::string::npos);
  r = cli({"compar"});
  CHECK(r.err.find("did you mean \"compare\"?") != std::string::npos);
  r = cli({"frobnicate"});
  CHECK(r.rc == 2);
  CHECK(r.err.find("unknown subcommand \"frobnicate\"") != std::string::npos);
  CHECK(r.err.find("did you mean") == std::string::npos);  // nothing is near
  CHECK(r.err.find("render, compare, accuracy, bench, estimate, panel") != std::string::npos);
}
