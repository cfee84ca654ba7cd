// An OBJ model turning about its vertical axis, rendered by the fixed-point core into PNGs.
//   rotate_obj SCENE.json FRAMES OUTDIR   (the scene's first object turns; see obj-model.json)
#include <cmath>
#include <cstdio>
#include <string>

#include "model/errors.hpp"
#include "model/fixed_convert.hpp"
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
      const double a = 2 * M_PI * f / frames;  // this frame's angle about the model's y axis
      Mat4<Q16_16> turn = Mat4<Q16_16>::identity();
      turn.m[0][0] = turn.m[2][2] = to_fixed_sat<Q16_16>(std::cos(a));
      turn.m[0][2] = to_fixed_sat<Q16_16>(std::sin(a));
      turn.m[2][0] = to_fixed_sat<Q16_16>(-std::sin(a));
      cs->objects[0].model = mul<Q16_16>(base, turn);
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
