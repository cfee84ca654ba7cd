// An OBJ model turning about its vertical axis, rendered by the fixed-point core into PNGs.
//   rotate_obj SCENE.json FRAMES OUTDIR   (the scene's first object turns; see obj-model.json)
#include <cstdio>
#include <string>

#include "fixel/transform.hpp"
#include "model/errors.hpp"
#include "src/core_scene.hpp"

int main(int argc, char** argv) {
  using namespace fixel;
  if (argc != 4) return std::fprintf(stderr, "usage: rotate_obj SCENE.json FRAMES OUTDIR\n"), 2;
  try {
    const host::LoadedScene loaded = host::load_scene_and_meshes(argv[1]);
    const auto cs = host::make_core_scene(loaded, PixelFormat::rgb888);
    const Mat4<Q16_16> base = cs->objects[0].model;
    host::CoreFrame frame(*cs);
    const int frames = std::stoi(argv[2]);
    for (int f = 0; f < frames; ++f) {
      // This frame's model: f/frames of a turn about the model's y axis, then the scene's own.
      cs->objects[0].model = compose(base, rotation_y(Turn::ratio(f, frames)));
      const RenderStats stats = frame.render(cs->scene.background);
      const std::string path = std::string(argv[3]) + "/frame-" + std::to_string(f) + ".png";
      host::write_png(path, host::unpack_frame(frame.pixels(), cs->target.width, cs->target.height,
                                               PixelFormat::rgb888));
      std::printf("%s: %ld pixels covered\n", path.c_str(), static_cast<long>(stats.pixels_covered));
    }
  } catch (const std::exception& e) {
    return std::fprintf(stderr, "rotate_obj: %s\n", e.what()), 1;
  }
}
