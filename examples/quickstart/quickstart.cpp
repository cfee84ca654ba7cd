// fixel quick start: a lit cube, rendered a line at a time into a PPM image on stdout.
#include <stdio.h>
#include "fixel/renderer.hpp"
#include "fixel/transform.hpp"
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
  const Material mat = Material::phong({c(100), c(50), c(50)}, {c(800), c(300), c(200)}, {c(500), c(500), c(500)}, spec);
  const SceneObject obj{&mesh, compose(rotation_x(Turn::degrees(25)), rotation_y(Turn::degrees(35))), &mat, Shading::flat, true};  // 35 deg about y, then 25 about x
  Scene scene{&obj, 1, Camera{}, LightingEnv::with_ambient({c(1000), c(1000), c(1000)}), {20, 20, 40}};
  const Vec3<Q16_16> eye{{}, {}, Q16_16::from_int(2)}, up{{}, Q16_16::one(), {}};  // the camera 2 units up the z axis
  scene.camera = perspective(look_at(eye, {}, up), Turn::degrees(90), 240, c(100), Q16_16::from_int(100));  // 90 deg fov
  scene.lighting.add(Light::directional({c(1000), c(1000), c(1000)}, {c(-360), c(480), c(800)}, LightSpace::world));  // a world-space sun
  RendererLimits limits; limits.max_vertices = 8; limits.max_triangles = 12;  // 240 x 240, a line at a time
  static uint8_t arena[16384]; Renderer renderer(limits, arena, sizeof arena); PpmSink sink;
  return renderer.ok() && renderer.render(scene, RenderTarget{240, 240, PixelFormat::rgb888}, sink, nullptr) ? 0 : 1;
}
