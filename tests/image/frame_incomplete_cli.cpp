// fixel-sim and a frame the core cannot complete (--limit below what the scene needs):
// render, compare and panel exit 3 with exactly one line naming the limit, its value and what
// the scene needs, and write nothing. A crowded max_active still renders, the same picture.
#include <filesystem>
#include <fstream>
#include <iterator>

#include "cli_support.hpp"
#include "fixel_catch.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kS1 = fs::path(FIXEL_SOURCE_DIR) / "host_sim" / "scenes" / "s1-sphere.json";
const char* const kLine = "fixel-sim: frame incomplete: max_vertices is 1000, the scene needs 1106\n";

fixel::testing::CliRun cli(std::vector<std::string> args) { return fixel::testing::run_fixel_sim(std::move(args)); }

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("an incomplete frame: exit 3, one line naming the limit, no output") {
  const fs::path out = fixel::testing::fresh_dir("fixel-incomplete", "limits");
  const std::string lim = "max_vertices=1000";
  auto r = cli({"render", "--scene", kS1.string(), "--out", (out / "r.png").string(), "--limit", lim});
  CHECK(r.rc == 3);
  CHECK(r.err == kLine);
  r = cli({"compare", "--scene", kS1.string(), "--outdir", (out / "cmp").string(), "--limit", lim});
  CHECK(r.rc == 3);
  CHECK(r.err == kLine);
  r = cli({"panel", "--scene", kS1.string(), "--board", "rpi-st7789-240x240", "--out", (out / "p.png").string(),
           "--limit", lim});
  CHECK(r.rc == 3);
  CHECK(r.err == kLine);
  CHECK(fs::is_empty(out));
  r = cli({"render", "--scene", kS1.string(), "--out", (out / "r.png").string(), "--limit", "max_speed=3"});
  CHECK(r.rc == 2);
  CHECK(fixel::testing::count_lines(r.err) == 1);
  CHECK(fs::is_empty(out));
}

TEST_CASE("a crowded max_active renders the same picture, and --stats prints the limits needed") {
  const fs::path out = fixel::testing::fresh_dir("fixel-incomplete", "crowded");
  auto r = cli({"render", "--scene", kS1.string(), "--out", (out / "a.png").string(), "--stats"});
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("limits the scene needs (limits_for):") != std::string::npos);
  CHECK(r.out.find("  max_active 42\n") != std::string::npos);  // S1's busiest row
  CHECK(r.out.find("  max_vertices 1106\n") != std::string::npos);
  r = cli({"render", "--scene", kS1.string(), "--out", (out / "b.png").string(), "--limit", "max_active=8"});
  REQUIRE(r.rc == 0);
  CHECK(bytes_of(out / "a.png") == bytes_of(out / "b.png"));
}
