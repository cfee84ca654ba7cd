// fixel-sim's output files: written through a symlink to its target, never over a fifo,
// a device or a directory; a sweep's scenes with the same file name get folders of their
// own; a set of files is all-or-nothing (a failure during the final renames restores
// the old files, a failed write leaves no file and no folder it created); write
// errors name the user's path and the OS's reason.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_support.hpp"
#include "fixel_catch.hpp"
#include "src/output_files.hpp"

namespace fs = std::filesystem;
using fixel::testing::CliRun;

namespace {

const fs::path kSource = FIXEL_SOURCE_DIR;

CliRun cli(std::vector<std::string> a) { return fixel::testing::run_fixel_sim(std::move(a)); }

struct Dir {
  fs::path path;
  explicit Dir(const std::string& name) : path(fixel::testing::fresh_dir("fixel-output", name)) {}
  ~Dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// A tiny scene (fast to render twice), written into `dir` as `name`.
std::string tiny_scene(const fs::path& dir, const std::string& name = "scene.json", int width = 16) {
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << R"({ "output": { "width": )" << width << R"(, "height": 16 },
    "lights": [ { "type": "directional", "direction": [1, 1, 1] } ],
    "materials": { "m": { "kd": 0.7 } },
    "objects": [ { "mesh": { "type": "sphere", "segments": 8, "rings": 4 }, "material": "m" } ] })";
  return p.string();
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream os;
  os << f.rdbuf();
  return os.str();
}

// Every entry below `d`, as relative paths (files and folders).
std::vector<std::string> listing(const fs::path& d) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(d)) v.push_back(e.path().lexically_relative(d).string());
  std::sort(v.begin(), v.end());
  return v;
}

// A character device node of our own (never the system's: a regression must not replace
// /dev/null); false where mknod is not permitted (not root).
bool make_char_device(const fs::path& p, unsigned minor) {
  return ::mknod(p.c_str(), S_IFCHR | 0600, makedev(1, minor)) == 0;
}

struct FaultGuard {
  ~FaultGuard() { fixel::host::output_faults() = {}; }
};

}  // namespace

TEST_CASE("an output path through a symlink replaces the link's target, and the link stays") {
  Dir d("symlink");
  const std::string s = tiny_scene(d.path);
  std::ofstream(d.path / "target.png") << "old";
  fs::create_symlink("target.png", d.path / "link.png");
  const CliRun r = cli({"render", "--scene", s, "--out", (d.path / "link.png").string()});
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK(fs::is_symlink(d.path / "link.png"));
  CHECK(fs::read_symlink(d.path / "link.png") == "target.png");
  CHECK(slurp(d.path / "target.png").substr(1, 3) == "PNG");
  // A dangling link creates its target.
  fs::create_symlink("new.png", d.path / "dangling.png");
  REQUIRE(cli({"render", "--scene", s, "--out", (d.path / "dangling.png").string()}).rc == 0);
  CHECK(fs::is_symlink(d.path / "dangling.png"));
  CHECK(fs::is_regular_file(d.path / "new.png"));
  CHECK(listing(d.path) == std::vector<std::string>{"dangling.png", "link.png", "new.png", "scene.json", "target.png"});
}

TEST_CASE("an output path naming a fifo, a device or a directory is refused and left alone") {
  Dir d("special");
  const std::string s = tiny_scene(d.path);
  REQUIRE(::mkfifo((d.path / "fifo.png").c_str(), 0600) == 0);
  fs::create_directory(d.path / "dir.png");
  fs::create_symlink("fifo.png", d.path / "to-fifo.png");
  struct Case {
    std::string path, says;
  };
  std::vector<Case> cases{{(d.path / "fifo.png").string(), "is a fifo"},
                          {(d.path / "to-fifo.png").string(), "is a fifo"},
                          {(d.path / "dir.png").string(), "is a directory"}};
  const bool dev = make_char_device(d.path / "null.png", 3);  // like /dev/null
  if (dev)
    cases.push_back({(d.path / "null.png").string(), "is a character device"});
  else
    WARN("mknod not permitted: the device case was not run");
  for (const Case& c : cases) {
    INFO(c.path);
    const CliRun r = cli({"render", "--scene", s, "--out", c.path});
    CHECK(r.rc == 2);
    CHECK(fixel::testing::count_lines(r.err) == 1);
    CHECK(r.err.find(c.path + ": " + c.says) != std::string::npos);
    CHECK(r.err.find("not a regular file") != std::string::npos);
  }
  struct stat st {};
  REQUIRE(::lstat((d.path / "fifo.png").c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));
  if (dev) {
    REQUIRE(::lstat((d.path / "null.png").c_str(), &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
    fs::remove(d.path / "null.png");
  }
  CHECK(listing(d.path) == std::vector<std::string>{"dir.png", "fifo.png", "scene.json", "to-fifo.png"});
}

TEST_CASE("an empty --out or --outdir is refused as such") {
  Dir d("empty");
  const std::string s = tiny_scene(d.path);
  CliRun r = cli({"render", "--scene", s, "--out", ""});
  CHECK(r.rc == 2);
  CHECK(r.err.find("--out: empty path") != std::string::npos);
  r = cli({"compare", "--scene", s, "--outdir", ""});
  CHECK(r.rc == 2);
  CHECK(r.err.find("--outdir: empty path") != std::string::npos);
  r = cli({"panel", "--scene", s, "--board", "lm3s6965evb", "--out", ""});
  CHECK(r.rc == 2);
  CHECK(r.err.find("--out: empty path") != std::string::npos);
}

TEST_CASE("compare: two scenes with the same file name get a folder each") {
  Dir d("samename");
  const std::string a = tiny_scene(d.path / "a", "scene.json", 16);
  const std::string b = tiny_scene(d.path / "b", "scene.json", 24);
  const fs::path out = d.path / "out";
  const CliRun r = cli({"compare", "--scene", a, "--scene", b, "--outdir", out.string()});
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK(slurp(out / "a-scene" / "report.txt").find("(16x16)") != std::string::npos);
  CHECK(slurp(out / "b-scene" / "report.txt").find("(24x16)") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "scene"));
  // The same scene twice is refused: its results would be one folder.
  const CliRun twice = cli({"compare", "--scene", a, "--scene", a, "--outdir", (d.path / "o2").string()});
  CHECK(twice.rc == 2);
  CHECK(twice.err.find("given twice") != std::string::npos);
  CHECK_FALSE(fs::exists(d.path / "o2"));
}

TEST_CASE("compare: a failure during the final renames leaves the old files, all of them") {
  Dir d("rollback");
  FaultGuard guard;
  const std::string a = tiny_scene(d.path / "a", "one.json", 16);
  const std::string b = tiny_scene(d.path / "b", "two.json", 24);
  const fs::path out = d.path / "out";
  REQUIRE(cli({"compare", "--scene", a, "--scene", b, "--outdir", out.string()}).rc == 0);
  const auto before = listing(out);
  std::map<std::string, std::string> old;
  for (const auto& f : before)
    if (fs::is_regular_file(out / f)) old[f] = slurp(out / f);
  REQUIRE(old.size() == 12);
  // New content this time (another size), and the 9th of the 12 renames fails.
  tiny_scene(d.path / "a", "one.json", 20);
  fixel::host::output_faults().rename_at = 9;
  const CliRun r = cli({"compare", "--scene", a, "--scene", b, "--outdir", out.string()});
  CHECK(r.rc == 1);
  CHECK(r.err.find("No space left on device") != std::string::npos);
  CHECK(listing(out) == before);  // no temporaries, no backups
  for (const auto& [f, text] : old) CHECK(slurp(out / f) == text);
}

TEST_CASE("a failed write (ENOSPC) leaves no file and no folder, and names the user's path") {
  Dir d("enospc");
  FaultGuard guard;
  const std::string s = tiny_scene(d.path);
  const fs::path out = d.path / "deep" / "out";
  fixel::host::output_faults().write_at = 3;
  CliRun r = cli({"compare", "--scene", s, "--outdir", out.string()});
  CHECK(r.rc == 1);
  CHECK(fixel::testing::count_lines(r.err) == 1);
  CHECK(r.err.find("cannot write " + (out / "diff.png").string() + ": No space left on device") != std::string::npos);
  CHECK(r.err.find(".tmp-") == std::string::npos);
  CHECK_FALSE(fs::exists(d.path / "deep"));
  fixel::host::output_faults() = {};
  fixel::host::output_faults().write_at = 1;
  r = cli({"render", "--scene", s, "--out", (d.path / "r.png").string()});
  CHECK(r.rc == 1);
  CHECK(r.err.find("cannot write " + (d.path / "r.png").string() + ": No space left on device") != std::string::npos);
  CHECK(listing(d.path) == std::vector<std::string>{"scene.json"});
}

TEST_CASE("a device like /dev/full behind a symlink is refused, not replaced") {
  Dir d("devfull");
  const std::string s = tiny_scene(d.path);
  if (!make_char_device(d.path / "full", 7)) {
    WARN("mknod not permitted: not run");
    return;
  }
  fs::create_symlink("full", d.path / "full.png");
  const CliRun r = cli({"render", "--scene", s, "--out", (d.path / "full.png").string()});
  CHECK(r.rc == 2);
  CHECK(r.err.find((d.path / "full.png").string() + ": is a character device") != std::string::npos);
  struct stat st {};
  REQUIRE(::lstat((d.path / "full").c_str(), &st) == 0);
  CHECK(S_ISCHR(st.st_mode));
  CHECK(fs::is_symlink(d.path / "full.png"));
}

TEST_CASE("a missing output folder names the path and the reason") {
  Dir d("nodir");
  const std::string s = tiny_scene(d.path);
  const std::string p = (d.path / "no" / "such" / "x.png").string();
  const CliRun r = cli({"render", "--scene", s, "--out", p});
  CHECK(r.rc == 1);
  CHECK(r.err.find("cannot write " + p + ": No such file or directory") != std::string::npos);
}
