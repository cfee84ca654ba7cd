// Scene JSON parsing and validation. Every rejected input throws InputError
// naming the file and the JSON field path ("objects[2].material.n"), or the
// line and column of a syntax error. Unknown fields are errors, so that a typo
// never silently falls back to a default.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>

#include "model/errors.hpp"
#include "model/json_check.hpp"
#include "model/scene.hpp"

namespace fixel::host {
namespace {

using nlohmann::json;

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::discarded:
      return "nothing";
    default:
      return "a number";
  }
}

constexpr double kBig =
    1e6;  // coordinates beyond this are refused: the core's range is far smaller

// The core's Q16.16 (attenuation, matrices) holds steps of 2^-16 up to 32767.99998. A
// non-zero value must be at least 2^-10 there: rounding then changes it by at most
// 2^-17 / 2^-10 = 1/128 (2 LSB of 8 bits at full scale, compare's bound), never to zero.
constexpr double kQ16Max = 32767;
constexpr double kQ16MinNonZero = 1.0 / 1024;

// A JSON value with its path in the document, for error messages.
class Node {
 public:
  Node(const json& j, std::string path, const std::string& file)
      : j_(j), path_(std::move(path)), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(located(file_, path_, what));
  }
  const std::string& path() const { return path_; }
  const json& raw() const { return j_; }

  void require_object(std::initializer_list<const char*> allowed) const {
    if (!j_.is_object()) fail(std::string("expected an object, got ") + type_name(j_));
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || it.key() == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        Node(it.value(), child_path(it.key()), file_)
            .fail("unknown field (allowed here: " + list + ")");
      }
    }
  }
  bool has(const char* key) const { return j_.is_object() && j_.contains(key); }
  Node operator[](const char* key) const { return Node(j_.at(key), child_path(key), file_); }
  Node at(size_t i) const { return Node(j_.at(i), path_ + "[" + std::to_string(i) + "]", file_); }

  // The value as written in the file (nlohmann prints numbers round-trip exact).
  std::string text() const { return j_.dump(); }
  [[noreturn]] void fail_range(double lo, double hi, const std::string& more = "") const {
    fail("value " + text() + " is outside [" + shortest(lo) + ", " + shortest(hi) + "]" + more);
  }
  double number(double lo, double hi) const {
    if (!j_.is_number()) fail(std::string("expected a number, got ") + type_name(j_));
    const double v = j_.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) fail_range(lo, hi);
    return v;
  }
  int integer(long lo, long hi) const {
    if (!j_.is_number_integer()) fail(std::string("expected an integer, got ") + type_name(j_));
    // Unsigned beyond INT64_MAX would wrap in get<long long>(): compare as written.
    const bool in = j_.is_number_unsigned()
                        ? j_.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) &&
                              j_.get<std::uint64_t>() >= static_cast<std::uint64_t>(lo < 0 ? 0 : lo)
                        : j_.get<long long>() >= lo && j_.get<long long>() <= hi;
    if (!in)
      fail("value " + text() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "]");
    return static_cast<int>(j_.get<long long>());
  }
  bool boolean() const {
    if (!j_.is_boolean()) fail(std::string("expected true or false, got ") + type_name(j_));
    return j_.get<bool>();
  }
  std::string string() const {
    if (!j_.is_string()) fail(std::string("expected a string, got ") + type_name(j_));
    return j_.get<std::string>();
  }
  Vec3d vec3(double lo, double hi) const {
    if (!j_.is_array() || j_.size() != 3)
      fail(std::string("expected an array of 3 numbers, got ") + type_name(j_));
    return {at(0).number(lo, hi), at(1).number(lo, hi), at(2).number(lo, hi)};
  }
  // A direction: a non-zero vector, returned with unit length. Normalised by its largest
  // component first, so that neither tiny (1e-200, denormal) nor large components lose
  // the direction to underflow in the squares; both renderers then get the same unit vector.
  Vec3d direction() const {
    const Vec3d v = vec3(-kBig, kBig);
    const double big = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
    if (big == 0)
      fail("value " + text() + " is a zero vector; a direction needs components in [" +
           shortest(-kBig) + ", " + shortest(kBig) + "], not all zero");
    const Vec3d u{v[0] / big, v[1] / big, v[2] / big};
    const double l = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    return {u[0] / l, u[1] / l, u[2] / l};
  }
  // A colour: [r, g, b] or one number for grey.
  Rgbd colour(double lo, double hi) const {
    if (j_.is_number()) {
      const double v = number(lo, hi);
      return {v, v, v};
    }
    if (!j_.is_array() || j_.size() != 3)
      fail(std::string("expected a number or an array of 3 numbers, got ") + type_name(j_));
    return vec3(lo, hi);
  }
  template <typename E>
  E choice(std::initializer_list<std::pair<const char*, E>> options) const {
    const std::string s = string();
    std::string list;
    for (const auto& o : options) {
      if (s == o.first) return o.second;
      list += std::string(list.empty() ? "" : ", ") + o.first;
    }
    fail("unknown value \"" + s + "\" (expected one of: " + list + ")");
  }

 private:
  std::string child_path(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  const json& j_;
  std::string path_;
  const std::string& file_;
};


CameraSpec parse_camera(const Node& n) {
  n.require_object({"eye", "target", "up", "fov_deg", "near", "far"});
  CameraSpec c;
  if (n.has("eye")) c.eye = n["eye"].vec3(-kBig, kBig);
  if (n.has("target")) c.target = n["target"].vec3(-kBig, kBig);
  if (n.has("up")) c.up = n["up"].direction();
  if (n.has("fov_deg")) c.fov_y_deg = n["fov_deg"].number(1, 170);
  // The core's camera ranges (camera.hpp): 1/1024 <= near < far <= 32767, far/near <= 2^20.
  if (n.has("near")) c.near_plane = n["near"].number(1.0 / 1024, 32767);
  if (n.has("far")) c.far_plane = n["far"].number(1.0 / 1024, 32767);
  if (c.far_plane <= c.near_plane) n.fail("far must be greater than near");
  if (c.far_plane > c.near_plane * 1048576) n.fail("far / near must not exceed 2^20");
  const Vec3d d{c.target[0] - c.eye[0], c.target[1] - c.eye[1], c.target[2] - c.eye[2]};
  // The view direction is normalised in double (both renderers' look_at); 2^-16, the
  // core's Q16.16 step, keeps it far from underflow.
  const double dl = std::hypot(d[0], d[1], d[2]);
  if (dl == 0) n.fail("eye and target must differ");
  if (!(dl >= 1.0 / 65536)) {
    const Node t = n.has("target") ? n["target"] : n;
    t.fail("value " + (n.has("target") ? t.text() : std::string("[0,0,0]")) +
           " is closer to the eye than 2^-16 (the view direction needs |target - eye| in [" +
           shortest(1.0 / 65536) + ", 2e6])");
  }
  // up is a unit vector (direction()); the angle between it and the view direction must
  // keep the camera's right axis (up x view) well defined: sin > 1e-9.
  const Vec3d f{d[0] / dl, d[1] / dl, d[2] / dl};
  const Vec3d x{f[1] * c.up[2] - f[2] * c.up[1], f[2] * c.up[0] - f[0] * c.up[2],
                f[0] * c.up[1] - f[1] * c.up[0]};
  if (std::hypot(x[0], x[1], x[2]) <= 1e-9) {
    const Node u = n.has("up") ? n["up"] : n;
    u.fail("value " + (n.has("up") ? u.text() : std::string("[0,1,0]")) +
           " is parallel to the view direction (the angle between them must be in [1e-9, pi - 1e-9] rad)");
  }
  return c;
}

LightSpec parse_light(const Node& n) {
  if (!n.raw().is_object() || !n.has("type"))
    n.fail("a light needs a \"type\" (directional, point, spot)");
  LightSpec l;
  l.type = n["type"].choice<LightType>({{"directional", LightType::directional},
                                        {"point", LightType::point},
                                        {"spot", LightType::spot}});
  switch (l.type) {
    case LightType::directional:
      n.require_object({"type", "intensity", "direction"});
      break;
    case LightType::point:
      n.require_object({"type", "intensity", "position", "attenuation"});
      break;
    case LightType::spot:
      n.require_object(
          {"type", "intensity", "position", "direction", "attenuation", "cutoff_deg", "exponent"});
      break;
  }
  if (n.has("intensity")) l.intensity = n["intensity"].colour(0, 16);
  if (l.type != LightType::point) {
    if (!n.has("direction")) n.fail("missing field \"direction\"");
    l.direction = n["direction"].direction();
  }
  if (l.type != LightType::directional) {
    if (!n.has("position")) n.fail("missing field \"position\"");
    l.position = n["position"].vec3(-kBig, kBig);
    if (n.has("attenuation")) {
      const Node a = n["attenuation"];
      const Vec3d k = a.vec3(0, kQ16Max);
      if (k[0] == 0 && k[1] == 0 && k[2] == 0)
        a.fail("attenuation [kc, kl, kq] must not be all zero");
      for (size_t i = 0; i < 3; ++i)
        if (k[i] != 0 && k[i] < kQ16MinNonZero)
          a.fail("value " + a.at(i).text() + " is outside the core's Q16.16 range for kc, kl, kq: 0 or [" +
                 shortest(kQ16MinNonZero) + ", " + shortest(kQ16Max) +
                 "] (smaller rounds by more than 1/128, or to zero)");
      l.kc = k[0], l.kl = k[1], l.kq = k[2];
    }
  }
  if (l.type == LightType::spot) {
    if (n.has("cutoff_deg"))
      l.spot_cutoff_deg = n["cutoff_deg"].number(0.1, 90);
    else
      l.spot_cutoff_deg = 45;
    if (n.has("exponent"))
      l.spot_exponent = n["exponent"].integer(0, 128);  // the core takes an integer
  }
  return l;
}

MaterialSpec parse_material(const Node& n) {
  n.require_object({"ka", "kd", "ks", "ie", "n", "model"});
  MaterialSpec m;
  if (n.has("ka")) m.ka = n["ka"].colour(0, 1);
  if (n.has("kd")) m.kd = n["kd"].colour(0, 1);
  if (n.has("ks")) m.ks = n["ks"].colour(0, 1);
  if (n.has("ie")) m.ie = n["ie"].colour(0, 1);
  if (n.has("n")) m.n = n["n"].number(1, 2000);
  if (n.has("model"))
    m.model = n["model"].choice<SpecularModel>(
        {{"phong", SpecularModel::phong}, {"blinn", SpecularModel::blinn}});
  return m;
}

MeshSpec parse_mesh(const Node& n, const std::filesystem::path& base) {
  if (!n.raw().is_object() || !n.has("type"))
    n.fail("a mesh needs a \"type\" (sphere, torus, cube, plane, cylinder, obj)");
  MeshSpec m;
  m.kind = n["type"].string();
  const int maxd = kMaxProceduralDivisions;
  if (m.kind == "sphere") {
    n.require_object({"type", "segments", "rings", "radius"});
    m.segments = 32, m.rings = 16;
    if (n.has("segments")) m.segments = n["segments"].integer(3, maxd);
    if (n.has("rings")) m.rings = n["rings"].integer(2, maxd);
  } else if (m.kind == "torus") {
    n.require_object({"type", "segments", "rings", "radius", "minor_radius"});
    m.segments = 48, m.rings = 24;
    if (n.has("segments")) m.segments = n["segments"].integer(3, maxd);
    if (n.has("rings")) m.rings = n["rings"].integer(3, maxd);
    if (n.has("minor_radius")) m.minor_radius = n["minor_radius"].number(1e-3, kBig);
    if (n.has("radius")) m.radius = n["radius"].number(1e-3, kBig);
    // The mesh is stored in Q4.12 scaled to its largest extent: a feature smaller than
    // 1/1024 of it would be a few Q4.12 steps (the tube collapses).
    const double big = m.radius;
    if (m.minor_radius < big / 1024)
      n[n.has("minor_radius") ? "minor_radius" : "radius"].fail_range(
          big / 1024, kBig, " (the tube at least 1/1024 of the torus's size, for Q4.12)");
  } else if (m.kind == "cube" || m.kind == "plane") {
    n.require_object({"type", "size", "segments"});
    m.segments = 1;
    if (n.has("segments")) m.segments = n["segments"].integer(1, maxd);
    if (n.has("size")) m.size = n["size"].number(1e-3, kBig);
  } else if (m.kind == "cylinder") {
    n.require_object({"type", "segments", "radius", "height", "caps"});
    m.segments = 32;
    if (n.has("segments")) m.segments = n["segments"].integer(3, maxd);
    if (n.has("height")) m.height = n["height"].number(1e-3, kBig);
    if (n.has("radius")) m.radius = n["radius"].number(1e-3, kBig);
    // Q4.12 after scaling to the largest extent: radius and height within 1/1024 of each other.
    const double big = std::max(m.radius, m.height / 2);
    const char* small = m.radius < m.height / 2 ? "radius" : "height";
    if (std::min(m.radius, m.height / 2) < big / 1024) {
      const double lo = std::string(small) == "radius" ? big / 1024 : big / 512;
      if (n.has(small))
        n[small].fail_range(lo, kBig, " (radius and height / 2 within a factor of 1024, for Q4.12)");
      n.fail("radius and height / 2 must be within a factor of 1024 (Q4.12)");
    }
    if (n.has("caps")) m.caps = n["caps"].boolean();
  } else if (m.kind == "obj") {
    n.require_object({"type", "file"});
    if (!n.has("file")) n.fail("missing field \"file\"");
    const Node f = n["file"];
    std::filesystem::path p = f.string();
    if (p.empty()) f.fail("empty file name");
    if (p.is_relative()) p = base / p;
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) f.fail("mesh file not found: " + p.string());
    if (!S_ISREG(st.st_mode)) f.fail(p.string() + ": " + file_kind(st.st_mode) + ", not a mesh file");
    m.file = p.string();
  } else {
    n["type"].fail("unknown mesh type \"" + m.kind +
                   "\" (expected one of: sphere, torus, cube, plane, cylinder, obj)");
  }
  if (n.has("radius")) m.radius = n["radius"].number(1e-3, kBig);
  return m;
}

Transform parse_transform(const Node& n) {
  n.require_object({"translate", "rotate_deg", "scale"});
  Transform t;
  if (n.has("translate")) t.translate = n["translate"].vec3(-kBig, kBig);
  if (n.has("rotate_deg")) t.rotate_deg = n["rotate_deg"].vec3(-3600, 3600);
  if (n.has("scale")) {
    const Node s = n["scale"];
    t.scale = s.raw().is_number() ? Vec3d{s.number(1e-6, kBig), 0, 0} : s.vec3(1e-6, kBig);
    if (s.raw().is_number()) t.scale[1] = t.scale[2] = t.scale[0];
  }
  return t;
}

}  // namespace

SceneSpec parse_scene(const std::string& text, const std::string& path) {
  // The depth limit before the parser allocates anything; duplicates once the text parses.
  const std::string duplicate = check_json_structure(text, path);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // Byte offset -> line and column (nlohmann counts bytes from 1).
    long line = 1, col = 1;
    const size_t end = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    for (size_t i = 0; i < end; ++i) {
      if (text[i] == '\n')
        ++line, col = 1;
      else
        ++col;
    }
    std::string what = e.what();
    const auto colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(path + ":" + std::to_string(line) + ":" + std::to_string(col) +
                     ": JSON syntax error: " + what);
  } catch (const json::exception& e) {  // e.g. out_of_range 406: a number too large for a double
    throw InputError(path + ": JSON error: " + e.what());
  }
  if (!duplicate.empty()) throw InputError(duplicate);
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  const Node root(doc, "", path);
  root.require_object(
      {"output", "background", "camera", "ambient", "viewer", "lights", "materials", "objects"});

  SceneSpec s;
  s.path = path;
  if (root.has("output")) {
    const Node o = root["output"];
    o.require_object({"width", "height", "format", "dither"});
    if (o.has("width")) s.width = o["width"].integer(1, kMaxSceneSide);
    if (o.has("height")) s.height = o["height"].integer(1, kMaxSceneSide);
    if (o.has("format")) {
      const Node f = o["format"];
      if (!fixel::parse_pixel_format(f.string().c_str(), s.format)) {
        std::string list;
        for (int k = 0; k < fixel::kPixelFormatCount; ++k)
          list +=
              std::string(k ? ", " : "") + fixel::pixel_format_name(static_cast<PixelFormat>(k));
        f.fail("unknown pixel format \"" + f.string() + "\" (expected one of: " + list +
               ", rgb565, bgr565)");
      }
    }
    if (o.has("dither")) s.dither = o["dither"].boolean();
  }
  if (root.has("background")) s.background = root["background"].colour(0, 1);
  if (root.has("camera")) s.camera = parse_camera(root["camera"]);
  if (root.has("ambient")) s.ambient = root["ambient"].colour(0, 16);
  if (root.has("viewer"))
    s.viewer =
        root["viewer"].choice<Viewer>({{"infinite", Viewer::infinite}, {"local", Viewer::local}});

  if (root.has("lights")) {
    const Node ls = root["lights"];
    if (!ls.raw().is_array()) ls.fail(std::string("expected an array, got ") + type_name(ls.raw()));
    if (ls.raw().size() > static_cast<size_t>(kMaxLights))
      ls.fail("at most " + std::to_string(kMaxLights) + " lights, got " +
              std::to_string(ls.raw().size()));
    for (size_t i = 0; i < ls.raw().size(); ++i) s.lights.push_back(parse_light(ls.at(i)));
  }
  if (!root.has("materials")) root.fail("missing field \"materials\"");
  {
    const Node ms = root["materials"];
    if (!ms.raw().is_object())
      ms.fail(std::string("expected an object of named materials, got ") + type_name(ms.raw()));
    for (auto it = ms.raw().begin(); it != ms.raw().end(); ++it)
      s.materials[it.key()] = parse_material(ms[it.key().c_str()]);
  }
  if (!root.has("objects")) root.fail("missing field \"objects\"");
  const Node os = root["objects"];
  if (!os.raw().is_array()) os.fail(std::string("expected an array, got ") + type_name(os.raw()));
  if (os.raw().size() > static_cast<size_t>(kMaxObjects))
    os.fail("at most " + std::to_string(kMaxObjects) + " objects");
  for (size_t i = 0; i < os.raw().size(); ++i) {
    const Node o = os.at(i);
    o.require_object({"mesh", "transform", "material", "shading", "cull", "crease_deg"});
    Object ob;
    if (!o.has("mesh")) o.fail("missing field \"mesh\"");
    ob.mesh = parse_mesh(o["mesh"], base);
    if (o.has("transform")) ob.transform = parse_transform(o["transform"]);
    if (!o.has("material")) o.fail("missing field \"material\"");
    ob.material = o["material"].string();
    if (!s.materials.count(ob.material))
      o["material"].fail("unknown material \"" + ob.material + "\"");
    if (o.has("shading")) {
      const Node sh = o["shading"];
      if (!parse_shading(sh.string(), ob.shading))
        sh.fail("unknown shading \"" + sh.string() + "\" (expected one of: flat, gouraud, phong)");
    }
    if (o.has("cull")) ob.cull = o["cull"].boolean();
    if (o.has("crease_deg")) ob.crease_deg = o["crease_deg"].number(0, 180);
    s.objects.push_back(ob);
  }
  return s;
}

SceneSpec load_scene(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": scene file not found");
  if (!S_ISREG(st.st_mode))
    throw InputError(path + ": " + file_kind(st.st_mode) + ", not a scene file");
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > (16u << 20))
    throw InputError(path + ": scene file unreadable or larger than 16 MiB");
  std::ifstream f(path, std::ios::binary);
  std::ostringstream os;
  os << f.rdbuf();
  if (!f) throw InputError(path + ": cannot read scene file");
  return parse_scene(os.str(), path);
}

void override_shading(SceneSpec& s, ShadingSpec mode) {
  for (auto& o : s.objects) o.shading = mode;
}

const char* to_string(ShadingSpec s) {
  switch (s) {
    case ShadingSpec::flat:
      return "flat";
    case ShadingSpec::gouraud:
      return "gouraud";
    case ShadingSpec::phong:
      return "phong";
  }
  return "?";
}

bool parse_shading(const std::string& s, ShadingSpec& out) {
  for (ShadingSpec m : {ShadingSpec::flat, ShadingSpec::gouraud, ShadingSpec::phong}) {
    if (s == to_string(m)) {
      out = m;
      return true;
    }
  }
  return false;
}

}  // namespace fixel::host
