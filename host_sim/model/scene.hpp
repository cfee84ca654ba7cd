// The host-side scene description (double precision, as read from a scene
// JSON file): output, background, camera, ambient light, lights, materials and
// objects. The format is documented in host_sim/README.md; scene_load.cpp
// parses and validates it. Both renderers (the fixed-point core through
// render_fixed, and the double reference) take this struct.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "fixel/pixel_format.hpp"

namespace fixel::host {

using Vec3d = std::array<double, 3>;
using Rgbd = std::array<double, 3>;  // linear intensity per channel

enum class ShadingSpec { flat, gouraud, phong };
enum class SpecularModel { phong, blinn };
enum class LightType { directional, point, spot };
enum class Viewer { infinite, local };

const char* to_string(ShadingSpec s);
bool parse_shading(const std::string& s, ShadingSpec& out);
// Pixel formats are the core's (fixel/pixel_format.hpp): names as pixel_format_name
// prints them, plus the aliases "rgb565" and "bgr565" (big-endian).
using fixel::PixelFormat;

struct CameraSpec {
  Vec3d eye{0, 0, 3}, target{0, 0, 0}, up{0, 1, 0};
  double fov_y_deg = 45;  // vertical field of view
  double near_plane = 0.1, far_plane = 100;
};

struct LightSpec {
  LightType type = LightType::directional;
  Rgbd intensity{1, 1, 1};   // Ip per channel
  Vec3d direction{0, 0, 1};  // directional: towards the light; spot: the axis the spot points along
  Vec3d position{0, 0, 0};   // point and spot, world space
  double kc = 1, kl = 0, kq = 0;  // attenuation 1 / (kc + kl d + kq d^2)
  double spot_cutoff_deg = 180;
  int spot_exponent = 0;  // integer, 0..128
};

struct MaterialSpec {
  Rgbd ka{0.1, 0.1, 0.1}, kd{0.7, 0.7, 0.7}, ks{0, 0, 0}, ie{0, 0, 0};
  double n = 1;  // specular exponent, [1, 2000]
  SpecularModel model = SpecularModel::phong;
};

// A mesh source: a built-in procedural mesh or a Wavefront OBJ file.
struct MeshSpec {
  std::string kind;  // sphere, torus, cube, plane, cylinder, obj
  int segments = 32, rings = 16;
  double radius = 1, minor_radius = 0.35, size = 1, height = 2;
  bool caps = true;
  std::string file;  // obj: resolved path (relative to the scene file's directory)
};

struct Transform {
  Vec3d translate{0, 0, 0};
  Vec3d rotate_deg{0, 0, 0};  // applied about X, then Y, then Z
  Vec3d scale{1, 1, 1};
};

struct Object {
  MeshSpec mesh;
  Transform transform;
  std::string material;  // key into SceneSpec::materials
  ShadingSpec shading = ShadingSpec::phong;
  bool cull = true;  // back faces culled
  // Crease-angle normals (model/mesh_normals.hpp) in degrees, or < 0: the mesh's own.
  double crease_deg = -1;
};

struct SceneSpec {
  std::string path;  // the file it came from
  int width = 240, height = 240;
  PixelFormat format = PixelFormat::rgb888;
  bool dither = false;
  Rgbd background{0, 0, 0};
  CameraSpec camera;
  Rgbd ambient{0.1, 0.1, 0.1};  // Ia
  Viewer viewer = Viewer::infinite;
  std::vector<LightSpec> lights;
  std::map<std::string, MaterialSpec> materials;
  std::vector<Object> objects;
};

// Limits a scene file may not exceed (checked while loading, before any allocation).
inline constexpr int kMaxSceneSide = 1920;  // the core's kMaxTargetSide (geometry.hpp)
inline constexpr int kMaxLights = 8;
inline constexpr int kMaxObjects = 256;
inline constexpr int kMaxProceduralDivisions = 1024;

// Loads and validates a scene file. Throws InputError with one line that names
// the file and the JSON field (or the line and column of a syntax error).
SceneSpec load_scene(const std::string& path);
// Same, from text; `path` names it in errors and anchors relative mesh paths.
SceneSpec parse_scene(const std::string& text, const std::string& path);

// Applies a shading override to every object.
void override_shading(SceneSpec& s, ShadingSpec mode);

}  // namespace fixel::host
