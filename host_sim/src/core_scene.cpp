#include "src/core_scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "fixel/framebuffer.hpp"
#include "model/errors.hpp"
#include "model/eye_lights.hpp"
#include "model/fixed_convert.hpp"
#include "model/view.hpp"
#include "src/limits_for.hpp"

namespace fixel::host {
namespace {

// Shortest round-trip text of a number or vector, as the scene loader prints values.
std::string text_of(double v) { return shortest(v); }
std::string text_of(const Vec3d& v) {
  return "[" + shortest(v[0]) + ", " + shortest(v[1]) + ", " + shortest(v[2]) + "]";
}

template <typename T>
T fixed_or_fail(double v, const std::string& file, const std::string& field) {
  T out{};
  if (!fixel::to_fixed(v, out))
    throw InputError(located(file, field,
                             "value " + text_of(v) + " is outside the core's Q" +
                                 std::to_string(31 - T::frac_bits) + "." +
                                 std::to_string(T::frac_bits) + " range [" +
                                 text_of(fixel::to_double(T::min())) + ", " +
                                 text_of(fixel::to_double(T::max())) + "]"));
  return out;
}

// Q16.16 limits of the core's matrices and eye space: coordinates up to 32767, and model
// axes at least 2^-8 long. A shorter axis has Q16.16 entries of fewer than 9 significant
// bits, and the positions and the normal matrix built from them lose precision: a unit
// sphere filling a 64 px frame, scaled to axes of 2^-8, 2^-9 and 2^-10, is 1, 2 and
// 4 LSB from the reference (100, 98.7 and 88 % within 1 LSB; compare's bounds are 2 LSB
// and 99.9 %).
constexpr double kEyeMax = 32767;
constexpr double kMinModelAxis = 1.0 / 256;
// The largest |coordinate| of a Q4.12 mesh position.
constexpr double kMeshMax = 8;

// The view matrix's translation is the eye in camera axes: it must fit Q16.16.
void check_view(const Mat4d& view, const SceneSpec& sc) {
  for (size_t i = 12; i < 15; ++i)
    if (!(std::fabs(view[i]) <= kEyeMax))
      throw InputError(located(
          sc.path, "camera.eye",
          "value " + text_of(sc.camera.eye) + " puts the world origin " + text_of(view[i]) +
              " from the eye along a camera axis; the core's Q16.16 view matrix needs [-32767, 32767]"));
}

// An object's model axes (transform.scale times the mesh's power-of-two scale) must keep
// their precision in Q16.16, and the whole object must lie within the core's eye space.
void check_model(const Mat4d& model, const Mat4d& view, const Object& ob,
                 double mesh_scale, const std::string& file, size_t i) {
  const std::string field = "objects[" + std::to_string(i) + "].transform.";
  for (size_t c = 0; c < 3; ++c) {
    const double axis = std::fabs(ob.transform.scale[c]) * mesh_scale;
    if (axis < kMinModelAxis)
      throw InputError(located(
          file, field + "scale",
          "value " + text_of(ob.transform.scale) + " is outside [" +
              text_of(kMinModelAxis / mesh_scale) + ", " + text_of(kEyeMax / mesh_scale) +
              "] for this mesh (its Q4.12 copy is scaled by " + text_of(mesh_scale) +
              "; a model axis shorter than 2^-8 loses precision in Q16.16)"));
  }
  const Mat4d mv = mul(view, model);
  for (size_t r = 0; r < 3; ++r) {
    double reach = std::fabs(mv[12 + r]);
    for (size_t c = 0; c < 3; ++c) reach += kMeshMax * std::fabs(mv[c * 4 + r]);
    if (!(reach <= kEyeMax))
      throw InputError(located(
          file, field + "translate",
          "value " + text_of(ob.transform.translate) + " puts the object up to " +
              text_of(std::ceil(reach)) +
              " from the eye along a camera axis; the core's Q16.16 eye space is [-32767, 32767]"));
  }
}

// Column-major double 4x4 -> the core's row-major Q16.16.
fixel::Mat4<fixel::Q16_16> to_q16(const Mat4d& d, const std::string& file,
                                  const std::string& field) {
  fixel::Mat4<fixel::Q16_16> m = fixel::Mat4<fixel::Q16_16>::identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      m.m[r][c] = fixed_or_fail<fixel::Q16_16>(d[static_cast<size_t>(c * 4 + r)], file, field);
  return m;
}

fixel::RgbQ16 rgb_q16(const Rgbd& c, const std::string& file, const std::string& field) {
  return {fixed_or_fail<fixel::Q16_16>(c[0], file, field),
          fixed_or_fail<fixel::Q16_16>(c[1], file, field),
          fixed_or_fail<fixel::Q16_16>(c[2], file, field)};
}

fixel::Vec3<fixel::Q2_30> unit_q30(const Vec3d& v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  fixel::Vec3<fixel::Q2_30> out{};
  (void)fixel::to_fixed(v[0] / l, v[1] / l, v[2] / l, out);  // |component| <= 1 always fits Q2.30
  return out;
}

std::uint8_t to8(double c) {
  return static_cast<std::uint8_t>(std::floor(std::clamp(c, 0.0, 1.0) * 255 + 0.5));
}

}  // namespace

std::unique_ptr<CoreScene> make_core_scene(const LoadedScene& ls, PixelFormat format) {
  const SceneSpec& sc = ls.scene;
  const std::string& file = sc.path;
  auto cs = std::make_unique<CoreScene>();
  const Mat4d view = look_at(sc.camera);

  check_view(view, sc);
  fixel::Camera cam;
  cam.view = to_q16(view, file, "camera");
  const double focal = 0.5 * sc.height / std::tan(sc.camera.fov_y_deg * kPi / 360);
  if (!(focal > 0 && focal <= 4096))  // camera.hpp: focal length in (0, 4096] pixels
    throw InputError(located(
        file, "camera.fov_deg",
        "value " + text_of(sc.camera.fov_y_deg) + " gives a focal length of " + text_of(focal) +
            " px (height / 2 / tan(fov / 2)); the core needs at most 4096 px: fov_deg in [" +
            text_of(360 / kPi * std::atan(0.5 * sc.height / 4096)) + ", 170] at height " +
            std::to_string(sc.height)));
  cam.focal_px = fixed_or_fail<fixel::Q16_16>(
      0.5 * sc.height / std::tan(sc.camera.fov_y_deg * kPi / 360), file, "camera.fov_deg");
  cam.near_plane = fixed_or_fail<fixel::Q16_16>(sc.camera.near_plane, file, "camera.near");
  cam.far_plane = fixed_or_fail<fixel::Q16_16>(sc.camera.far_plane, file, "camera.far");
  cs->scene.camera = cam;

  fixel::LightingEnv& env = cs->scene.lighting;
  env = {};
  env.ambient = rgb_q16(sc.ambient, file, "ambient");
  env.viewer = sc.viewer == Viewer::local ? fixel::Viewer::local : fixel::Viewer::infinite;
  env.view_dir = {fixel::Q2_30::zero(), fixel::Q2_30::zero(), fixel::Q2_30::one()};
  env.light_count = static_cast<std::uint8_t>(sc.lights.size());
  const std::vector<EyeLight> eye = eye_lights(sc, view);  // the reference uses the same
  for (size_t i = 0; i < sc.lights.size(); ++i) {
    const LightSpec& l = sc.lights[i];
    const EyeLight& e = eye[i];
    const std::string field = "lights[" + std::to_string(i) + "]";
    fixel::Light& c = env.lights[i];
    c.type = l.type == LightType::directional ? fixel::LightType::directional
             : l.type == LightType::point     ? fixel::LightType::point
                                              : fixel::LightType::spot;
    c.intensity = rgb_q16(l.intensity, file, field + ".intensity");
    c.direction = unit_q30(e.direction);
    c.position = {fixed_or_fail<fixel::Q16_16>(e.position[0], file, field + ".position"),
                  fixed_or_fail<fixel::Q16_16>(e.position[1], file, field + ".position"),
                  fixed_or_fail<fixel::Q16_16>(e.position[2], file, field + ".position")};
    c.kc = fixed_or_fail<fixel::Q16_16>(l.kc, file, field + ".attenuation");
    c.kl = fixed_or_fail<fixel::Q16_16>(l.kl, file, field + ".attenuation");
    c.kq = fixed_or_fail<fixel::Q16_16>(l.kq, file, field + ".attenuation");
    c.spot_cos_cutoff = fixed_or_fail<fixel::Q2_30>(e.cos_cutoff, file, field + ".cutoff_deg");
    c.spot_exponent = static_cast<std::uint8_t>(l.spot_exponent);
  }
  cs->scene.background = {to8(sc.background[0]), to8(sc.background[1]), to8(sc.background[2])};

  // Objects: meshes, materials (one specular table per distinct exponent), matrices.
  std::map<std::uint32_t, const fixel::SpecTable*> table_for;
  cs->meshes.reserve(sc.objects.size());
  cs->materials.reserve(sc.objects.size());
  std::uint64_t vertices = 0, triangles = 0;
  for (size_t i = 0; i < sc.objects.size(); ++i) {
    const Object& ob = sc.objects[i];
    const CoreMesh& cm = *ls.core_meshes[i];
    const MaterialSpec& m = sc.materials.at(ob.material);
    const std::string field = "materials." + ob.material;
    fixel::Material fm{};
    fm.ka = rgb_q16(m.ka, file, field + ".ka");
    fm.kd = rgb_q16(m.kd, file, field + ".kd");
    fm.ks = rgb_q16(m.ks, file, field + ".ks");
    fm.ie = rgb_q16(m.ie, file, field + ".ie");
    fm.shininess_q16 = static_cast<std::uint32_t>(std::lround(m.n * 65536.0));
    fm.model =
        m.model == SpecularModel::blinn ? fixel::SpecularModel::blinn : fixel::SpecularModel::phong;
    auto it = table_for.find(fm.shininess_q16);
    if (it == table_for.end()) {
      cs->tables.push_back(std::make_unique<fixel::SpecTable>());
      fixel::build_spec_table(fm.shininess_q16, *cs->tables.back());
      it = table_for.emplace(fm.shininess_q16, cs->tables.back().get()).first;
    }
    fm.spec = it->second;
    cs->materials.push_back(fm);
    cs->meshes.push_back(cm.view());

    Transform t = ob.transform;  // the mesh's power-of-two scale goes into the model matrix
    const double s = std::ldexp(1.0, cm.scale_log2);
    for (auto& v : t.scale) v *= s;
    check_model(model_matrix(t), view, ob, s, file, i);
    fixel::SceneObject so;
    so.mesh = &cs->meshes.back();
    so.model = to_q16(model_matrix(t), file, "objects[" + std::to_string(i) + "].transform");
    so.material = &cs->materials.back();
    so.shading = ob.shading == ShadingSpec::flat      ? fixel::Shading::flat
                 : ob.shading == ShadingSpec::gouraud ? fixel::Shading::gouraud
                                                  : fixel::Shading::phong;
    so.cull_backfaces = ob.cull;
    cs->objects.push_back(so);
    vertices += cm.positions.size();
    triangles += cm.triangles.size();
  }
  if (triangles > 65534)
    throw InputError(located(
        file, "objects",
        std::to_string(triangles) + " triangles; the core renders at most 65534 per frame"));
  cs->scene.objects = cs->objects.data();
  cs->scene.object_count = static_cast<std::uint16_t>(cs->objects.size());

  cs->target.width = static_cast<std::uint16_t>(sc.width);
  cs->target.height = static_cast<std::uint16_t>(sc.height);
  cs->target.format = format;
  cs->target.dither = sc.dither;
  cs->target.band_lines = 1;
  cs->limits.max_width = cs->target.width;
  cs->limits.max_height = cs->target.height;
  cs->limits.max_band_lines = 1;
  cs->limits.max_bytes_per_pixel = 4;
  cs->limits.max_vertices = static_cast<std::uint32_t>(vertices);
  cs->limits.max_triangles = static_cast<std::uint32_t>(triangles);
  cs->limits.max_active = 254;  // the host has RAM to spare; the MCU builds size this tightly
  cs->limits.max_objects = static_cast<std::uint16_t>(std::max<size_t>(1, cs->objects.size()));
  for (const auto& [name, value] : ls.limit_overrides) set_limit(cs->limits, name, value);
  return cs;
}

namespace {

std::string failure_text(const fixel::RenderStats& st) {
  char text[160];
  fixel::describe_failure(st, text, sizeof text);
  return text;
}

}  // namespace

FrameIncomplete::FrameIncomplete(const fixel::RenderStats& st)
    : std::runtime_error(failure_text(st)), stats(st) {}

fixel::RenderStats render_core_to(const CoreScene& cs, fixel::LineSink& sink) {
  std::vector<std::uint8_t> arena(fixel::Renderer::arena_bytes(cs.limits));
  fixel::Renderer renderer(cs.limits, arena.data(), arena.size());
  fixel::RenderStats st{};
  if (!renderer.render(cs.scene, cs.target, sink, &st)) throw FrameIncomplete(st);
  return st;
}

CoreFrame::CoreFrame(const CoreScene& cs) : cs_(cs) {
  arena_.resize(fixel::Renderer::arena_bytes(cs.limits));
  renderer_ = std::make_unique<fixel::Renderer>(cs.limits, arena_.data(), arena_.size());
  const size_t stride = fixel::line_bytes(cs.target.format, cs.target.width);
  pixels_.assign(stride * cs.target.height, 0);
  sink_ = std::make_unique<fixel::FramebufferSink>(pixels_.data(), cs.target.width,
                                                   cs.target.height, cs.target.format, stride);
}

fixel::RenderStats CoreFrame::render(fixel::PixelRgb8 background) {
  fixel::Scene s = cs_.scene;
  s.background = background;
  fixel::RenderStats st{};
  if (!renderer_->render(s, cs_.target, *sink_, &st)) throw FrameIncomplete(st);
  return st;
}

}  // namespace fixel::host
