// Scene JSON loader: a full scene round-trips into the struct, defaults apply,
// and every kind of bad input names the field. The JSON layer: duplicate keys are
// errors (with the key and its line), integers past 64 bits are reported as written,
// deep nesting is refused quickly by a depth limit, and a scene path that is a
// directory or a device says so.
#include <chrono>
#include <random>
#include <string>

#include "fixel_catch.hpp"
#include "model/errors.hpp"
#include "model/scene.hpp"

using namespace fixel::host;

namespace {
const char* kScene = R"({
  "output": { "width": 320, "height": 200, "format": "rgb565", "dither": true },
  "background": [0.1, 0.2, 0.3],
  "camera": { "eye": [1, 2, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 50, "near": 0.5, "far": 50 },
  "ambient": [0.2, 0.1, 0.05],
  "viewer": "local",
  "lights": [
    { "type": "directional", "direction": [0, 0, 1], "intensity": [1, 0.5, 0.25] },
    { "type": "point", "position": [2, 2, 2], "attenuation": [1, 0.1, 0.01] },
    { "type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "cutoff_deg": 30, "exponent": 8 }
  ],
  "materials": {
    "red": { "ka": 0.1, "kd": [0.8, 0.1, 0.1], "ks": [1, 1, 1], "ie": 0, "n": 1500.5, "model": "blinn" }
  },
  "objects": [
    { "mesh": { "type": "torus", "segments": 12, "rings": 6, "radius": 1.5, "minor_radius": 0.3 },
      "transform": { "translate": [1, 0, 0], "rotate_deg": [10, 20, 30], "scale": 2 },
      "material": "red", "shading": "gouraud", "cull": false }
  ]
})";

// The rest of a minimal valid scene, after the fields a case sets.
const char* kTail = R"(
  "materials": { "m": { "kd": 0.7 } },
  "objects": [ { "mesh": { "type": "sphere" }, "material": "m" } ] })";

std::string load_error(const std::string& path) {
  try {
    load_scene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a complete scene parses into every field") {
  const SceneSpec s = parse_scene(kScene, "dir/t.json");
  CHECK(s.width == 320);
  CHECK(s.height == 200);
  CHECK(s.format == PixelFormat::rgb565_be);
  CHECK(s.dither);
  CHECK(s.background[2] == 0.3);
  CHECK(s.camera.eye[2] == 5);
  CHECK(s.camera.fov_y_deg == 50);
  CHECK(s.camera.near_plane == 0.5);
  CHECK(s.viewer == Viewer::local);
  REQUIRE(s.lights.size() == 3);
  CHECK(s.lights[0].intensity[1] == 0.5);
  CHECK(s.lights[1].type == LightType::point);
  CHECK(s.lights[1].kq == 0.01);
  CHECK(s.lights[2].spot_cutoff_deg == 30);
  const MaterialSpec& m = s.materials.at("red");
  CHECK(m.n == 1500.5);
  CHECK(m.model == SpecularModel::blinn);
  CHECK(m.ka[1] == 0.1);
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].mesh.kind == "torus");
  CHECK(s.objects[0].mesh.minor_radius == 0.3);
  CHECK(s.objects[0].transform.scale[1] == 2);
  CHECK(s.objects[0].shading == ShadingSpec::gouraud);
  CHECK_FALSE(s.objects[0].cull);
}

TEST_CASE("defaults fill what a minimal scene leaves out") {
  const SceneSpec s = parse_scene(
      R"({"materials": {"m": {}}, "objects": [{"mesh": {"type": "cube"}, "material": "m"}]})",
      "t.json");
  CHECK(s.width == 240);
  CHECK(s.format == PixelFormat::rgb888);
  CHECK(s.objects[0].shading == ShadingSpec::phong);
  CHECK(s.objects[0].cull);
  CHECK(s.materials.at("m").n == 1);
}

TEST_CASE("errors name the file and the JSON field path") {
  CHECK(error_of(R"({"materials": {"m": {"n": 0}}, "objects": []})") ==
        "t.json: materials.m.n: value 0 is outside [1, 2000]");
  CHECK(
      error_of(
          R"({"materials": {}, "objects": [{"mesh": {"type": "cube", "sides": 6}, "material": "m"}]})")
          .find("t.json: objects[0].mesh.sides: unknown field") == 0);
  CHECK(error_of(R"({"materials": {}, "objects": [], "lights": [{"type": "area"}]})")
            .find("t.json: lights[0].type: unknown value \"area\"") == 0);
  CHECK(error_of(R"({"materials": {}, "objects": [], "camera": {"eye": [0, 0]}})")
            .find("t.json: camera.eye: expected an array of 3 numbers") == 0);
  CHECK(error_of(R"({"materials": {}, "objects": [], "camera": {"eye": [0, 0, 0]}})")
            .find("t.json: camera: eye and target must differ") == 0);
  CHECK(error_of(R"({"materials": {}, "objects": [], "camera": {"near": 2, "far": 1}})")
            .find("t.json: camera: far must be greater than near") == 0);
  CHECK(error_of(R"({"materials": {}, "objects": [], "output": {"height": 5000}})")
            .find("t.json: output.height: value 5000 is outside [1, 1920]") == 0);
  CHECK(error_of(R"({"objects": []})") == "t.json: missing field \"materials\"");
}

TEST_CASE("syntax errors give line and column") {
  const std::string e = error_of("{\n  \"materials\": {},\n  \"objects\": [\n}\n");
  CHECK(e.find("t.json:4:1: JSON syntax error") == 0);
}

TEST_CASE("more than eight lights are refused") {
  std::string lights;
  for (int i = 0; i < 9; ++i)
    lights += std::string(i ? "," : "") + R"({"type": "directional", "direction": [0, 0, 1]})";
  const std::string e = error_of(R"({"materials": {}, "objects": [], "lights": [)" + lights + "]}");
  CHECK(e.find("t.json: lights: at most 8 lights") == 0);
}

TEST_CASE("mutated scenes either load or fail with InputError, nothing else") {
  std::mt19937 rng(2026);
  const std::string base = kScene;
  const std::string alphabet = "{}[],:\"0123456789.-eE abcxyz";
  int parsed = 0, rejected = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string s = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      const size_t at = rng() % s.size();
      switch (rng() % 3) {
        case 0:
          s.erase(at, 1 + rng() % 8);
          break;
        case 1:
          s.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          s[at] = alphabet[rng() % alphabet.size()];
          break;
      }
    }
    try {
      parse_scene(s, "m.json");
      ++parsed;
    } catch (const InputError& e) {
      ++rejected;
      const std::string msg = e.what();
      CHECK(msg.rfind("m.json", 0) == 0);  // every message names the file first
      CHECK(msg.find('\n') == std::string::npos);
    }
  }
  CHECK(rejected > 1000);
  CHECK(parsed + rejected == 2000);
}

TEST_CASE("a duplicate key is an error naming the key and its line") {
  const std::string e = error_of(std::string("{\n  \"output\": { \"width\": 48,\n   \"width\": 16 },") + kTail);
  CHECK(e.find("t.json:3: output.width: duplicate key \"width\"") != std::string::npos);
  CHECK(e.find("line 2") != std::string::npos);  // where the first one is
  // Also in arrays of objects, and keys written with escapes are the same key.
  const std::string l = error_of(std::string(R"({ "lights": [ { "type": "point", "typ\u0065": "spot" } ],)") + kTail);
  CHECK(l.find("t.json:1: lights[0].type: duplicate key \"type\"") != std::string::npos);
  // The same key in two different objects is fine.
  CHECK(error_of(std::string(R"({ "output": { "width": 8 }, "camera": { "eye": [0, 0, 3] }, "background": 0,)") + kTail) == "");
  CHECK(error_of(std::string(R"({ "lights": [ { "type": "point", "position": [0, 1, 0] }, { "type": "point", "position": [1, 0, 0] } ],)") + kTail) == "");
}

TEST_CASE("an integer past 64 bits is reported as written") {
  CHECK(error_of(std::string(R"({ "output": { "width": 18446744073709551615 },)") + kTail)
            .find("output.width: value 18446744073709551615 is outside [1, 1920]") != std::string::npos);
  CHECK(error_of(std::string(R"({ "output": { "width": 9223372036854775808 },)") + kTail)
            .find("value 9223372036854775808 is outside") != std::string::npos);
  CHECK(error_of(std::string(R"({ "lights": [ { "type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "exponent": -9223372036854775808 } ],)") + kTail)
            .find("value -9223372036854775808 is outside [0, 128]") != std::string::npos);
}

TEST_CASE("deep nesting is refused quickly by a depth limit") {
  const std::string deep(16u << 20, '[');
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = error_of(deep);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(e.find("t.json:1:65: nesting deeper than 64 levels") != std::string::npos);
  CHECK(s < 2.0);  // was up to 15 s and 623 MB
  std::string ok = "{ \"output\": ";
  for (int i = 0; i < 60; ++i) ok += "[";
  CHECK(error_of(ok).find("nesting deeper") == std::string::npos);
}

TEST_CASE("a directory or a device given as the scene says so") {
  CHECK(load_error("/tmp").find("/tmp: is a directory, not a scene file") != std::string::npos);
  CHECK(load_error("/dev/null").find("/dev/null: is a character device, not a scene file") != std::string::npos);
  CHECK(load_error("/no/such/scene.json").find("/no/such/scene.json: scene file not found") != std::string::npos);
}
