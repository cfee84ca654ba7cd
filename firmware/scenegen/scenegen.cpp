// fixel-scenegen: scene JSON (host_sim's format, host_sim/README.md) -> a C++
// header of const core data (meshes, camera, materials, lights, objects) for
// code with no JSON or file system of its own: the firmware (firmware/scenegen/
// host.cmake) and the static guest of the real-kernel fbdev test (boards/fbdev),
// which renders the scene resized to its frame buffer:
//   fixel-scenegen --scene firmware/scenes/s1-sphere.json --name s1_sphere --out scene_s1_sphere.hpp
//   fixel-scenegen --scene host_sim/scenes/default.json --width 800 --height 600
//                  --format rgb565_le --name fbdev_default --out fb_scene_data.hpp
// The conversion is host_sim's (make_core_scene, exactly what `fixel-sim render`
// renders). Writes to a temporary name and renames, so a failed run leaves no header.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "emit.hpp"
#include "src/core_scene.hpp"
#include "src/header_emit.hpp"
#include "src/renderers.hpp"

int main(int argc, char** argv) {
  std::string scene, name, out, format;
  int width = 0, height = 0;
  CLI::App app{"fixel-scenegen: a scene file as a C++ header of constant core data"};
  app.add_option("--scene", scene, "scene JSON file")->required();
  app.add_option("--name", name, "C++ identifier of the scene")->required();
  app.add_option("--out", out, "header to write")->required();
  app.add_option("--width", width, "render width instead of the scene's")->check(CLI::Range(1, 4096));
  app.add_option("--height", height, "render height instead of the scene's")->check(CLI::Range(1, 4096));
  app.add_option("--format", format, "pixel format instead of the scene's (e.g. rgb565_le)");
  CLI11_PARSE(app, argc, argv);
  fixel::PixelFormat fmt{};
  if (!format.empty() && !fixel::parse_pixel_format(format.c_str(), fmt)) {
    std::fprintf(stderr, "fixel-scenegen: --format: unknown pixel format '%s'\n", format.c_str());
    return 2;
  }
  try {
    auto ls = fixel::host::load_scene_and_meshes(scene);
    std::string what = std::filesystem::path(scene).filename().string();
    if (width > 0) ls.scene.width = width;
    if (height > 0) ls.scene.height = height;
    if (!format.empty()) ls.scene.format = fmt;
    if (width > 0 || height > 0 || !format.empty())
      what += " at " + std::to_string(ls.scene.width) + "x" + std::to_string(ls.scene.height) +
              (format.empty() ? "" : " " + format);
    const auto cs = fixel::host::make_core_scene(ls, ls.scene.format);
    fixel::host::write_generated(out, fixel::scenegen::emit_scene_header(*cs, name, what));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fixel-scenegen: %s\n", e.what());  // the message names the file
    return 1;
  }
  return 0;
}
