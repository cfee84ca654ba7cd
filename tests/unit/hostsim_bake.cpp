// fixel-bake, the program: its header and report for the test cube, and its refusals
// (missing file, bad face index): exit non-zero, the message names file:line, no output left.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixel_catch.hpp"
#include "temp_dir.hpp"
#include "src/bake.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kData = std::string(FIXEL_SOURCE_DIR) + "/tests/data/bake/";

struct BakeDir : TempDir {
  BakeDir() : TempDir("fixel-bake-") {}
  size_t entries() const { return static_cast<size_t>(std::distance(fs::directory_iterator(path), {})); }
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs fixel-bake with `args`; returns its exit code, stdout and stderr in out/err.
int bake(const BakeDir& d, const std::string& args, std::string& out, std::string& err) {
  const fs::path o = d.path / "stdout.txt", e = d.path / "stderr.txt";
  const std::string cmd = std::string(FIXEL_BAKE_EXE) + " " + args + " >" + o.string() + " 2>" + e.string();
  const int status = std::system(cmd.c_str());
  out = slurp(o), err = slurp(e);
  fs::remove(o), fs::remove(e);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The message f throws, or "" when it does not throw.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("fixel-bake: the cube at 30 degrees, its header and report") {
  BakeDir d;
  std::string out, err;
  const fs::path h = d.path / "cube.h";
  REQUIRE(bake(d, kData + "cube.obj -o " + h.string() + " --name cube --view 240x240 --view 64x32@90,10", out,
               err) == 0);
  const std::string text = slurp(h);
  CHECK(text.find("namespace cube {") != std::string::npos);
  CHECK(text.find("inline constexpr fixel::Mesh kMesh = make_mesh();") != std::string::npos);
  CHECK(text.find("m.vertex_count = 24;") != std::string::npos);
  CHECK(text.find("m.triangle_count = 12;") != std::string::npos);
  // 24 positions, 24 normals, 12 triangles, 6 bytes each.
  CHECK(text.find("kFlashBytes = " + std::to_string((24 + 24 + 12) * 6) + ";") != std::string::npos);
  CHECK(out.find("flash: 360 B") != std::string::npos);
  CHECK(out.find("view 240x240@30,20 ") != std::string::npos);  // "240x240": the default angles
  CHECK(out.find("view 64x32@90,10 ") != std::string::npos);
  size_t views = 0;
  for (size_t at = 0; (at = out.find("\nview ", at)) != std::string::npos; ++at) ++views;
  CHECK(views == 2);  // the given views replace the default one
  CHECK(out.find("limits: max_width=240 max_height=240") != std::string::npos);
  CHECK(err.empty());
  CHECK(d.entries() == 1);  // the header only: no temporary left
}

TEST_CASE("fixel-bake: two OBJ files are two meshes of one header") {
  BakeDir d;
  std::string out, err;
  const fs::path h = d.path / "two.h";
  REQUIRE(bake(d, kData + "cube.obj " + kData + "cube-groups.obj --crease 180 -o " + h.string() + " --name two",
               out, err) == 0);
  const std::string text = slurp(h);
  CHECK(text.find("kMesh0 = make_mesh0();") != std::string::npos);
  CHECK(text.find("kMesh1 = make_mesh1();") != std::string::npos);
  CHECK(text.find("kMeshes[kMeshCount] = {&kMesh0, &kMesh1};") != std::string::npos);
  CHECK(text.find("m.vertex_count = 8;") != std::string::npos);   // the cube, smooth
  CHECK(text.find("m.vertex_count = 16;") != std::string::npos);  // its groups kept apart
  CHECK(out.find("view 240x240@30,20") != std::string::npos);    // the default view
}

TEST_CASE("fixel-bake: a missing file exits non-zero, names it, writes nothing") {
  BakeDir d;
  std::string out, err;
  const std::string missing = (d.path / "nothing.obj").string();
  CHECK(bake(d, missing + " -o " + (d.path / "x.h").string() + " --name x", out, err) == 2);
  CHECK(err.find(missing) != std::string::npos);
  CHECK(d.entries() == 0);
}

TEST_CASE("fixel-bake: a bad face index exits non-zero with file:line, no header, old header kept") {
  BakeDir d;
  std::string out, err;
  const fs::path h = d.path / "bad.h";
  { std::ofstream(h) << "previous\n"; }
  CHECK(bake(d, kData + "bad-face.obj -o " + h.string() + " --name bad", out, err) == 2);
  CHECK(err.find("bad-face.obj:6:") != std::string::npos);
  CHECK(err.find("vertex index") != std::string::npos);
  CHECK(slurp(h) == "previous\n");
  CHECK(d.entries() == 1);
  CHECK(out.empty());
}

TEST_CASE("fixel-bake: bad options are refused by name") {
  CHECK(error_of([] { fixel::host::parse_bake_view("240"); }).find("--view 240:") == 0);
  CHECK(error_of([] { fixel::host::parse_bake_view("240x240@0,90"); }).find("pitch") != std::string::npos);
  CHECK(error_of([] { fixel::host::parse_bake_view("240x240@0,10x"); }).find("--view") == 0);
  CHECK(fixel::host::parse_bake_view("128x64@-45,30").yaw_deg == -45);
  fixel::host::BakeOptions o;
  o.inputs = {kData + "cube.obj"};
  o.name = "not an identifier";
  CHECK(error_of([&] { fixel::host::bake(o); }).find("--name") == 0);
  o.name = "ok";
  o.crease_deg = 200;
  CHECK(error_of([&] { fixel::host::bake(o); }).find("--crease") == 0);
}
