// Golden images: tiny scenes in every shading mode, compared byte for byte (fixed point is
// deterministic, so any difference is a behaviour change).
//
// Regenerate (only after a deliberate change of the arithmetic, the fill rule or the scene
// below, never to make a failing test pass unexplained; say why in the commit):
//   FIXEL_REGEN_GOLDEN=1 build/<dir>/tests/test_image_raster_golden
// which rewrites tests/image/golden/raster_*.ppm (binary PPM, 40 x 32, RGB888).
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fixel_catch.hpp"
#include "../unit/raster_support.hpp"

using namespace rtest;

namespace {

constexpr int kW = 40, kH = 32;

std::string golden_path(const std::string& name) {
  return std::string(FIXEL_SOURCE_DIR) + "/tests/image/golden/raster_" + name + ".ppm";
}

std::vector<uint8_t> ppm(const Frame& f) {
  std::ostringstream h;
  h << "P6\n" << kW << " " << kH << "\n255\n";
  const std::string head = h.str();
  std::vector<uint8_t> out(head.begin(), head.end());
  out.insert(out.end(), f.pixels.begin(), f.pixels.end());
  return out;
}

std::vector<uint8_t> read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A 16 x 8 sphere and a torus-free second object (a tilted quad behind it), two lights,
// Blinn on the quad: small, but it exercises depth, both specular forms and clipping-free
// perspective interpolation.
Frame render_mode(Shading mode) {
  auto sphere = core_of(fixel::host::make_sphere(16, 8, 1.0));
  auto quad = mesh_of({{-2, -1.5, 0}, {2, -1.5, 0}, {2, 1.5, 0}, {-2, 1.5, 0}}, {{0, 1, 2}, {0, 2, 3}});
  auto m1 = make_material(rgb(0.6, 0.3, 0.1), rgb(0.6, 0.3, 0.1), rgb(0.6, 0.6, 0.6), 24);
  auto m2 = make_material(rgb(0.1, 0.3, 0.5), rgb(0.2, 0.5, 0.7), rgb(0.4, 0.4, 0.4), 60, true);
  SceneObject objs[2];
  objs[0].mesh = &sphere->mesh;
  objs[0].model = translate_scale(0, 0, 0, sphere->scale);
  objs[0].material = &m1->m;
  objs[0].shading = mode;
  objs[1].mesh = &quad->mesh;
  objs[1].model = translate_scale(0, 0, -1.2, quad->scale);
  objs[1].model.m[2][0] = q16(0.3 * quad->scale);  // a slight tilt
  objs[1].material = &m2->m;
  objs[1].shading = mode;
  Scene s;
  s.objects = objs;
  s.object_count = 2;
  const LookAt la = look_at({0.4, 0.5, 3.2}, {0, 0, 0}, {0, 1, 0});
  s.camera = make_camera(la, kH, 50, 0.1, 50);
  s.lighting = lighting(rgb(0.1, 0.1, 0.1), {directional(la, {1, 1, 1}), directional(la, {-1, 0.2, 0.5}, 0.4)});
  s.background = {10, 20, 30};
  RenderTarget t;
  t.width = kW;
  t.height = kH;
  t.format = PixelFormat::rgb888;
  return render(s, t);
}

}  // namespace

TEST_CASE("golden images, every shading mode, byte-exact") {
  const bool regen = std::getenv("FIXEL_REGEN_GOLDEN") != nullptr;
  const std::pair<Shading, const char*> modes[] = {
      {Shading::flat, "flat"}, {Shading::gouraud, "gouraud"}, {Shading::phong, "phong"}};
  std::vector<std::vector<uint8_t>> images;
  for (const auto& [mode, name] : modes) {
    const Frame f = render_mode(mode);
    REQUIRE(f.ok);
    CHECK(f.stats.pixels_covered > 300u);
    const auto img = ppm(f);
    images.push_back(img);
    const std::string path = golden_path(name);
    if (regen) {
      std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(img.data()),
                                                  static_cast<std::streamsize>(img.size()));
      WARN("regenerated " << path);
      continue;
    }
    const auto want = read_all(path);
    INFO(path);
    REQUIRE(want.size() == img.size());
    size_t diff = 0;
    for (size_t i = 0; i < img.size(); ++i) diff += img[i] != want[i];
    CHECK(diff == 0);
  }
  // The three modes really differ (a broken mode switch would make them equal).
  CHECK(images[0] != images[1]);
  CHECK(images[1] != images[2]);
}
