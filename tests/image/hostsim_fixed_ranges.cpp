// The scene format's float fields at the edges of the core's fixed-point formats
// (Q16.16 matrices, colours and attenuation, Q2.30 directions, Q4.12 meshes): for
// each field, a value just inside what the core represents renders like the double
// reference (compare's bounds: max error <= 2 LSB, no coverage mismatch), and a
// value just outside is refused with exit 2 and one line naming the file, the field,
// the value and the range. Values that would have rounded to zero, overflowed or
// lost their direction inside the core used to render wrongly with exit 0.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "fixel_catch.hpp"
#include "src/image.hpp"

namespace fs = std::filesystem;
using fixel::testing::CliRun;

namespace {

// One small scene; each @PART@ is replaced per case.
const char* kBase = R"({
  "output": @OUTPUT@,
  "camera": @CAMERA@,
  "background": @BACKGROUND@,
  "ambient": @AMBIENT@,
  "lights": [ @LIGHT@ ],
  "materials": { "m": @MATERIAL@ },
  "objects": [ { "mesh": @MESH@, "transform": @TRANSFORM@, "material": "m" } ]
})";

struct Parts {
  std::string output = R"({ "width": 32, "height": 32 })";
  std::string camera = R"({ "eye": [0, 0, 3] })";
  std::string light = R"({ "type": "point", "position": [1, 1, 2], "intensity": 0.9 })";
  std::string mesh = R"({ "type": "sphere", "segments": 12, "rings": 6 })";
  std::string transform = R"({ "scale": 1 })";
  std::string material = R"({ "ka": 0.5, "kd": 0.7, "ks": 0.4, "n": 16 })";
  std::string background = "0.1", ambient = "0.1";
};

void replace(std::string& s, const std::string& what, const std::string& with) {
  s.replace(s.find(what), what.size(), with);
}

std::string scene_text(const Parts& p) {
  std::string s = kBase;
  replace(s, "@OUTPUT@", p.output);
  replace(s, "@CAMERA@", p.camera);
  replace(s, "@LIGHT@", p.light);
  replace(s, "@MESH@", p.mesh);
  replace(s, "@TRANSFORM@", p.transform);
  replace(s, "@MATERIAL@", p.material);
  replace(s, "@BACKGROUND@", p.background);
  replace(s, "@AMBIENT@", p.ambient);
  return s;
}

struct Dir {
  fs::path path = fixel::testing::fresh_dir("fixel-ranges", "d");
  ~Dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string write_scene(const Dir& d, const std::string& name, const Parts& p) {
  const fs::path f = d.path / (name + ".json");
  std::ofstream(f) << scene_text(p);
  return f.string();
}

struct Row {
  const char* field;  // the JSON field the refusal must name
  std::function<void(Parts&, bool inside)> set;
};

std::string light(const std::string& rest) {
  return R"({ "type": "point", "position": [1, 1, 2], "intensity": 0.9, )" + rest + "}";
}
std::string spot(const std::string& rest) {
  return R"({ "type": "spot", "position": [0, 0, 3], "intensity": 0.9, )" + rest + "}";
}
std::string cam(const std::string& rest) { return "{ " + rest + " }"; }

// Each row: the field and how to set it just inside (true) or just outside (false).
const std::vector<Row>& rows() {
  static const std::vector<Row> r = {
      // Attenuation is Q16.16 (steps of 2^-16): a non-zero coefficient below 2^-10 would
      // round by more than 1/128 (2 LSB at full scale) or to zero.
      {"lights[0].attenuation",
       [](Parts& p, bool in) { p.light = light(in ? R"("attenuation": [0.0009765625, 0.5, 0])" : R"("attenuation": [1e-6, 0, 0])"); }},
      {"lights[0].attenuation",
       [](Parts& p, bool in) { p.light = light(in ? R"("attenuation": [0.5, 0.0009765625, 0])" : R"("attenuation": [0.5, 0.0009, 0])"); }},
      {"lights[0].attenuation",
       [](Parts& p, bool in) { p.light = light(in ? R"("attenuation": [0.2, 0, 0.0009765625])" : R"("attenuation": [0, 0, 7e-6])"); }},
      {"lights[0].attenuation",
       [](Parts& p, bool in) { p.light = light(in ? R"("attenuation": [32767, 0, 0])" : R"("attenuation": [32768, 0, 0])"); }},
      // Light positions in eye space are Q16.16.
      {"lights[0].position",
       [](Parts& p, bool in) {
         p.light = in ? R"({ "type": "point", "position": [0, 0, -32000], "attenuation": [0, 0.0009765625, 0] })"
                      : R"({ "type": "point", "position": [0, 0, -32800], "attenuation": [0, 0.0009765625, 0] })";
       }},
      {"lights[0].intensity",
       [](Parts& p, bool in) { p.light = in ? R"({ "type": "directional", "direction": [1, 1, 1], "intensity": 16 })"
                                            : R"({ "type": "directional", "direction": [1, 1, 1], "intensity": 16.01 })"; }},
      // Directions are normalised in double before Q2.30: any non-zero finite vector keeps
      // its direction, even when its square underflows.
      {"lights[0].direction",
       [](Parts& p, bool in) {
         p.light = std::string(R"({ "type": "directional", "direction": )") + (in ? "[1e-200, 1e-200, 4e-324]" : "[0, 0, 0]") + "}";
       }},
      {"lights[0].direction",
       [](Parts& p, bool in) { p.light = spot(std::string(R"("direction": )") + (in ? "[0, 0, -1e-300]" : "[0, 0, 0]")); }},
      {"lights[0].cutoff_deg",
       [](Parts& p, bool in) { p.light = spot(std::string(R"("direction": [0, 0, -1], "cutoff_deg": )") + (in ? "0.1" : "0.09")); }},
      // The camera: up is normalised (denormals included); zero or parallel is refused.
      {"camera.up", [](Parts& p, bool in) { p.camera = cam(in ? R"("eye": [0, 0, 3], "up": [0, 1e-320, 0])" : R"("eye": [0, 0, 3], "up": [0, 0, 0])"); }},
      {"camera.up", [](Parts& p, bool in) { p.camera = cam(in ? R"("eye": [0, 0, 3], "up": [0, 1e-8, 1])" : R"("eye": [0, 0, 3], "up": [0, 1e-10, 1])"); }},
      // The view matrix is Q16.16: the eye in camera axes must fit.
      {"camera.eye",
       [](Parts& p, bool in) { p.camera = cam(in ? R"("eye": [0, 0, 32000], "far": 32767)" : R"("eye": [0, 0, 32800], "far": 32767)"); }},
      {"camera.target",
       [](Parts& p, bool in) {
         p.camera = cam(in ? R"("eye": [0, 0, 3], "target": [0, 0, 2.9999847412109375])" : R"("eye": [0, 0, 3], "target": [0, 0, 2.99999])");
       }},
      {"camera.near", [](Parts& p, bool in) { p.camera = cam(in ? R"("eye": [0, 0, 3], "near": 0.0009765625)" : R"("eye": [0, 0, 3], "near": 0.00097)"); }},
      {"camera.far", [](Parts& p, bool in) { p.camera = cam(in ? R"("eye": [0, 0, 3], "far": 32767)" : R"("eye": [0, 0, 3], "far": 32767.5)"); }},
      {"camera.fov_deg",
       [](Parts& p, bool in) {
         p.output = R"({ "width": 16, "height": 240 })";
         // focal length (240 / 2) / tan(fov / 2) <= 4096 px: fov >= 3.3566 degrees
         p.camera = cam(in ? R"("eye": [0, 0, 3], "fov_deg": 3.357)" : R"("eye": [0, 0, 3], "fov_deg": 3.356)");
       }},
      // Model matrices are Q16.16: each model axis (scale times the mesh's power-of-two
      // scale) at least 2^-8 long, and the object within the core's eye-space range.
      {"objects[0].transform.scale",
       [](Parts& p, bool in) {
         // radius 1 -> the mesh is stored x4 (Q4.12 in [4, 8)), so the axis is scale / 4
         p.camera = cam(R"("eye": [0, 0, 0.025], "near": 0.001)");
         p.transform = in ? R"({ "scale": [0.015625, 0.015625, 0.015625] })" : R"({ "scale": [0.015625, 0.0156, 0.015625] })";
       }},
      {"objects[0].transform.translate",
       [](Parts& p, bool in) {
         p.camera = cam(R"("eye": [0, 0, 3], "far": 32767)");
         p.transform = in ? R"({ "translate": [0, 0, -32760] })" : R"({ "translate": [0, 0, -32770] })";
       }},
      // Colours: Q16.16 rounding is at most 2^-17 (below 0.03 LSB at intensity 16): the
      // scene's own ranges are the limits.
      {"background", [](Parts& p, bool in) { p.background = in ? "[1, 0, 1]" : "[1, 0, 1.01]"; }},
      {"ambient", [](Parts& p, bool in) { p.ambient = in ? "16" : "16.01"; }},
      {"materials.m.kd",
       [](Parts& p, bool in) { p.material = in ? R"({ "kd": [1, 0.5, 1e-9] })" : R"({ "kd": [1, 0.5, 1.001] })"; }},
      {"materials.m.ks", [](Parts& p, bool in) { p.material = in ? R"({ "ks": 1, "n": 16 })" : R"({ "ks": -1e-9, "n": 16 })"; }},
      {"materials.m.n", [](Parts& p, bool in) { p.material = in ? R"({ "ks": 0.5, "n": 2000 })" : R"({ "ks": 0.5, "n": 2000.01 })"; }},
      {"objects[0].transform.rotate_deg",
       [](Parts& p, bool in) { p.transform = in ? R"({ "rotate_deg": [3600, -3600, 1e-300] })" : R"({ "rotate_deg": [3600.5, 0, 0] })"; }},
      // Procedural sizes: the Q4.12 copy is scaled to its largest extent, so only the
      // model axes above limit them.
      {"objects[0].transform.scale",
       [](Parts& p, bool in) {
         // radius 0.01 -> stored x512; the axis is scale / 512 >= 2^-8 for scale >= 2
         p.mesh = R"({ "type": "sphere", "segments": 12, "rings": 6, "radius": 0.01 })";
         p.camera = cam(R"("eye": [0, 0, 0.06], "near": 0.001)");
         p.transform = in ? R"({ "scale": 2 })" : R"({ "scale": 1.99 })";
       }},
      {"objects[0].mesh.size",
       [](Parts& p, bool in) { p.mesh = in ? R"({ "type": "cube", "size": 1000 })" : R"({ "type": "cube", "size": 0.0009 })"; }},
      // Q4.12 meshes: the smallest feature at least 1/1024 of the largest.
      {"objects[0].mesh.minor_radius",
       [](Parts& p, bool in) {
         p.mesh = in ? R"({ "type": "torus", "segments": 12, "rings": 6, "radius": 4, "minor_radius": 0.00390625 })"
                     : R"({ "type": "torus", "segments": 12, "rings": 6, "radius": 4, "minor_radius": 0.0039 })";
       }},
      {"objects[0].mesh.radius",
       [](Parts& p, bool in) {
         p.mesh = in ? R"({ "type": "cylinder", "segments": 12, "radius": 0.00390625, "height": 8 })"
                     : R"({ "type": "cylinder", "segments": 12, "radius": 0.0039, "height": 8 })";
       }},
      {"objects[0].mesh.height",
       [](Parts& p, bool in) {
         p.mesh = in ? R"({ "type": "cylinder", "segments": 12, "radius": 2, "height": 0.00390625 })"
                     : R"({ "type": "cylinder", "segments": 12, "radius": 2, "height": 0.0039 })";
       }},
  };
  return r;
}

}  // namespace

TEST_CASE("every float field: just inside the core's formats renders like the reference, just outside is refused") {
  Dir d;
  int i = 0;
  for (const Row& row : rows()) {
    INFO("row " << i << ": " << row.field);
    Parts in, out;
    row.set(in, true);
    row.set(out, false);
    const std::string good = write_scene(d, "in" + std::to_string(i), in);
    const std::string bad = write_scene(d, "out" + std::to_string(i), out);
    const CliRun r = fixel::testing::run_fixel_sim(
        {"compare", "--scene", good, "--outdir", (d.path / ("cmp" + std::to_string(i))).string(), "--json"});
    INFO(r.err);
    REQUIRE(r.rc == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["max_abs_err"].get<int>() <= 2);
    CHECK(j["coverage_mismatch"].get<long>() == 0);
    const CliRun e = fixel::testing::run_fixel_sim(
        {"render", "--scene", bad, "--out", (d.path / ("x" + std::to_string(i) + ".png")).string()});
    INFO(e.err);
    CHECK(e.rc == 2);
    CHECK(fixel::testing::count_lines(e.err) == 1);
    CHECK(e.err.find(bad + ": " + row.field) != std::string::npos);
    CHECK(e.err.find("value") != std::string::npos);
    CHECK(e.err.find("[") != std::string::npos);  // the representable range
    CHECK_FALSE(fs::exists(d.path / ("x" + std::to_string(i) + ".png")));
    ++i;
  }
}

namespace {
fixel::host::Image render(const Dir& d, const std::string& name, const Parts& p) {
  const std::string s = write_scene(d, name, p);
  const std::string png = (d.path / (name + ".png")).string();
  const CliRun r = fixel::testing::run_fixel_sim({"render", "--scene", s, "--out", png});
  INFO(r.err);
  REQUIRE(r.rc == 0);
  return fixel::host::read_png(png);
}
}  // namespace

TEST_CASE("a denormal camera up and an underflowing light direction keep their direction") {
  Dir d;
  Parts want, got;
  want.camera = cam(R"("eye": [0, 0, 3], "up": [0, 1, 0])");
  got.camera = cam(R"("eye": [0, 0, 3], "up": [0, 1e-320, 0])");
  CHECK(render(d, "up-unit", want).px == render(d, "up-denormal", got).px);
  want.light = R"({ "type": "directional", "direction": [1, 0, 0] })";
  got.light = R"({ "type": "directional", "direction": [1e-200, 0, 0] })";
  const auto a = render(d, "dir-unit", want), b = render(d, "dir-tiny", got);
  CHECK(a.px == b.px);
  long lit = 0;
  for (const auto& px : a.px) lit += px.r > 100;
  CHECK(lit > 20);  // the light does reach the sphere
}
