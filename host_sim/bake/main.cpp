// fixel-bake: OBJ files -> one C++ header of const core mesh data (docs/bake.md).
//   fixel-bake house.obj -o house.h --name house [--crease 30] [--view 240x240@30,20 ...]
// Exit codes: 0 written, 1 an I/O error, 2 bad input (the message names the file and line
// or the option), 3 a view's frame could not be completed. No header is left on failure.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "model/errors.hpp"
#include "src/bake.hpp"
#include "src/core_scene.hpp"

int main(int argc, char** argv) {
  fixel::host::BakeOptions opt;
  std::string out, format;
  std::vector<std::string> views;
  CLI::App app{"fixel-bake: Wavefront OBJ meshes as a C++ header of constant core data"};
  app.add_option("objs", opt.inputs, "OBJ files (each becomes its own mesh)")->required();
  app.add_option("-o,--out", out, "header to write")->required();
  app.add_option("--name", opt.name, "C++ namespace of the meshes")->required();
  app.add_option("--crease", opt.crease_deg,
                 "crease angle in degrees, 0..180: sharper edges split their vertices (30)");
  app.add_option("--view", views,
                 "WxH or WxH@YAW,PITCH to size the renderer limits for; repeatable (240x240@30,20)");
  app.add_option("--fov", opt.fov_deg, "vertical field of view of every view, degrees (45)");
  app.add_option("--format", format, "pixel format of the views (rgb565_be)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!format.empty() && !fixel::parse_pixel_format(format.c_str(), opt.format))
      throw fixel::host::InputError("--format: unknown pixel format '" + format + "'");
    if (!views.empty()) {
      opt.views.clear();
      for (const auto& v : views) opt.views.push_back(fixel::host::parse_bake_view(v));
    }
    const fixel::host::BakeResult r = fixel::host::bake(opt);
    fixel::host::write_generated(out, r.header);
    std::fputs(fixel::host::bake_report(opt, r, out).c_str(), stdout);
  } catch (const fixel::host::InputError& e) {
    std::fprintf(stderr, "fixel-bake: %s\n", e.what());
    return 2;
  } catch (const fixel::host::FrameIncomplete& e) {
    std::fprintf(stderr, "fixel-bake: frame incomplete: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fixel-bake: %s\n", e.what());
    return 1;
  }
  return 0;
}
