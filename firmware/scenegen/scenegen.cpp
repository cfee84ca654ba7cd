// fixel-scenegen: scene JSON (host_sim's format, host_sim/README.md) -> a C++
// header of const core data (meshes, camera, materials, lights, objects) for
// the firmware. Runs in the host build (firmware/scenegen/host.cmake):
//   fixel-scenegen --scene firmware/scenes/s1-sphere.json --name s1_sphere --out scene_s1_sphere.hpp
// Writes to a temporary name and renames, so a failed run leaves no header.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "emit.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"

int main(int argc, char** argv) {
  std::string scene, name, out;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--scene") scene = argv[i + 1];
    else if (k == "--name") name = argv[i + 1];
    else if (k == "--out") out = argv[i + 1];
    else {
      std::fprintf(stderr, "fixel-scenegen: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  if (scene.empty() || name.empty() || out.empty()) {
    std::fprintf(stderr, "usage: fixel-scenegen --scene S.json --name ID --out scene_ID.hpp\n");
    return 2;
  }
  try {
    const auto ls = fixel::host::load_scene_and_meshes(scene);
    const auto cs = fixel::host::make_core_scene(ls, ls.scene.format);
    const std::string text =
        fixel::scenegen::emit_scene_header(*cs, name, std::filesystem::path(scene).filename().string());
    fixel::scenegen::write_generated(out, text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fixel-scenegen: %s: %s\n", scene.c_str(), e.what());
    return 1;
  }
  return 0;
}
