// fixel-fbdev-scenegen: a host_sim scene file, resized to a frame buffer's
// size and pixel format, as a header of constant core data for
// fixel-fbdev-demo (the static guest of the real-kernel fbdev test), which has
// no JSON or file system of its own to load a scene from. The conversion is
// host_sim's (make_core_scene, exactly what `fixel-sim render` renders) and
// the writer is fixel-scenegen's (firmware/scenegen/emit.cpp), so the guest,
// the QEMU test's host side and tests/driver/fbdev_scene.cpp render the same
// input:
//   fixel-fbdev-scenegen --scene host_sim/scenes/default.json --width 800 --height 600
//                        --format rgb565_le --name fbdev_default --out fb_scene_data.hpp
// Writes to a temporary name and renames, so a failed run leaves no header.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "emit.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"

int main(int argc, char** argv) {
  std::string scene, name, out, format;
  int width = 0, height = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--scene")
      scene = v;
    else if (k == "--name")
      name = v;
    else if (k == "--out")
      out = v;
    else if (k == "--format")
      format = v;
    else if (k == "--width")
      width = std::atoi(v.c_str());
    else if (k == "--height")
      height = std::atoi(v.c_str());
    else {
      std::fprintf(stderr, "fixel-fbdev-scenegen: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  fixel::PixelFormat fmt{};
  if (scene.empty() || name.empty() || out.empty() || width <= 0 || height <= 0 ||
      !fixel::parse_pixel_format(format.c_str(), fmt)) {
    std::fprintf(stderr,
                 "usage: fixel-fbdev-scenegen --scene S.json --width W --height H --format F "
                 "--name ID --out F.hpp\n");
    return 2;
  }
  try {
    auto ls = fixel::host::load_scene_and_meshes(scene);
    ls.scene.width = width;
    ls.scene.height = height;
    ls.scene.format = fmt;
    const auto cs = fixel::host::make_core_scene(ls, fmt);
    const std::string text = fixel::scenegen::emit_scene_header(
        *cs, name,
        std::filesystem::path(scene).filename().string() + " at " + std::to_string(width) + "x" +
            std::to_string(height) + " " + format);
    fixel::scenegen::write_generated(out, text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fixel-fbdev-scenegen: %s: %s\n", scene.c_str(), e.what());
    return 1;
  }
  return 0;
}
