// fixel quick start: a lit cube, rendered a line at a time into a PPM image on stdout.
#include <stdio.h>
#include "fixel/renderer.hpp"
using namespace fixel;
struct PpmSink final : LineSink {  // gets each finished line; a panel driver would send it on
  bool begin_frame(const FrameInfo& f) noexcept override { return printf("P6 %d %d 255\n", f.width, f.height) > 0; }
  bool write_lines(uint16_t, uint16_t n, const uint8_t* px) noexcept override { return fwrite(px, 3 * 240, n, stdout) == n; }
  void end_frame(bool) noexcept override {}
};
int main() {
  constexpr auto h = Q4_12::from_raw(2048);  // 0.5 in Q4.12: the cube spans [-0.5, 0.5]
  static const MeshPosition pos[8] = {{-h,-h,-h},{h,-h,-h},{h,h,-h},{-h,h,-h},{-h,-h,h},{h,-h,h},{h,h,h},{-h,h,h}};
  static const MeshTriangle tri[12] = {{{0,3,2}},{{0,2,1}},{{4,5,6}},{{4,6,7}},{{0,1,5}},{{0,5,4}},
                                       {{3,7,6}},{{3,6,2}},{{0,4,7}},{{0,7,3}},{{1,2,6}},{{1,6,5}}};
  const Mesh mesh{pos, nullptr, tri, 8, 12};
  static constexpr SpecTable spec = make_spec_table(32 << 16);  // exponent 32, built at compile time
  const auto c = [](int32_t per_mille) { return Q16_16::ratio(per_mille, 1000); };
  const Material mat{{c(100), c(50), c(50)}, {c(800), c(300), c(200)}, {c(500), c(500), c(500)}, {}, 32 << 16, SpecularModel::phong, &spec};
  SceneObject obj{&mesh, Mat4<Q16_16>::identity(), &mat, Shading::flat, true};
  const int16_t rot[3][3] = {{819, 0, 574}, {243, 906, -347}, {-520, 423, 742}};  // 35 deg about y, then 25 about x
  for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) obj.model.m[i][j] = c(rot[i][j]);
  obj.model.m[2][3] = Q16_16::from_int(-2);  // 2 units in front of the camera, which looks down -z
  Scene scene{&obj, 1, Camera{}, LightingEnv{}, {20, 20, 40}};
  scene.lighting.ambient = {c(1000), c(1000), c(1000)};
  scene.lighting.lights[0] = Light{LightType::directional, {c(1000), c(1000), c(1000)}, {Q2_30::ratio(-36, 100), Q2_30::ratio(48, 100), Q2_30::ratio(80, 100)}, {}, {}, {}, {}, {}, 0};
  scene.lighting.light_count = 1; scene.lighting.view_dir = {{}, {}, Q2_30::one()};  // eye space, like the light
  RendererLimits limits; limits.max_vertices = 8; limits.max_triangles = 12;  // 240 x 240, a line at a time
  static uint8_t arena[16384]; Renderer renderer(limits, arena, sizeof arena); PpmSink sink;
  return renderer.ok() && renderer.render(scene, RenderTarget{240, 240, PixelFormat::rgb888}, sink, nullptr) ? 0 : 1;
}
