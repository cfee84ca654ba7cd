// Fuzz target scene_json: the scene file parser (host_sim/model/scene_load.cpp, nlohmann-json),
// then what `fixel-sim render` does next with an accepted scene: build its procedural meshes
// (mesh_procedural.cpp, whose limits are checked before allocating) and render it with both
// renderers at a reduced size. OBJ meshes are not loaded here (the obj target covers the
// loader, and a fuzzed path must not read arbitrary host files).
// Oracles: only InputError may reject an input, and its message names the file; an accepted
// scene respects the documented limits; rendered frames have the scene's size and the stats
// agree with the coverage mask.
#include <algorithm>
#include <map>
#include <memory>
#include <tuple>

#include "fuzz_target.hpp"
#include "model/errors.hpp"
#include "model/mesh.hpp"
#include "model/scene.hpp"
#include "src/core_mesh.hpp"
#include "src/renderers.hpp"

namespace {

constexpr const char* kPath = "fuzz/scene.json";
constexpr int kRenderSide = 24;          // frames are rendered at most this big
constexpr long kMaxFuzzTriangles = 20000;  // beyond this the scene is parsed, not rendered

void check_frame(const fixel::host::RenderOutput& r, int w, int h) {
  FUZZ_CHECK(r.width == w && r.height == h, "frame size differs from the scene");
  FUZZ_CHECK(r.coverage.size() == static_cast<size_t>(w) * static_cast<size_t>(h), "coverage mask size");
  FUZZ_CHECK(r.rgb.px.size() == r.coverage.size(), "rgb frame size");
  const long covered = static_cast<long>(std::count_if(r.coverage.begin(), r.coverage.end(), [](auto c) { return c != 0; }));
  const auto it = r.stats.find("pixels_covered");
  FUZZ_CHECK(it != r.stats.end() && it->second == covered, "pixels_covered != covered pixels in the mask");
}

}  // namespace

FIXEL_FUZZ_TARGET(scene_json) {
  using namespace fixel::host;
  LoadedScene ls;
  try {
    ls.scene = parse_scene(std::string(reinterpret_cast<const char*>(data), size), kPath);
  } catch (const InputError& e) {
    FUZZ_CHECK(std::string(e.what()).rfind(kPath, 0) == 0, "error does not name the file");
    return;
  }
  const SceneSpec& s = ls.scene;
  FUZZ_CHECK(s.width >= 1 && s.width <= kMaxSceneSide && s.height >= 1 && s.height <= kMaxSceneSide, "size limits");
  FUZZ_CHECK(s.lights.size() <= static_cast<size_t>(kMaxLights), "light limit");
  FUZZ_CHECK(s.objects.size() <= static_cast<size_t>(kMaxObjects), "object limit");
  for (const auto& [name, m] : s.materials) FUZZ_CHECK(m.n >= 1 && m.n <= 2000, "exponent outside [1, 2000]");

  // Meshes, shared between identical specs, converted for the core and back, as
  // load_scene_and_meshes does (src/scene_meshes.cpp, src/core_mesh.hpp).
  using Key = std::tuple<std::string, int, int, double, double, double, double, bool>;
  std::map<Key, std::pair<std::shared_ptr<const CoreMesh>, std::shared_ptr<const Mesh>>> cache;
  long triangles = 0;
  for (const auto& o : s.objects) {
    const MeshSpec& m = o.mesh;
    if (m.kind == "obj") return;
    const Key key{m.kind, m.segments, m.rings, m.radius, m.minor_radius, m.size, m.height, m.caps};
    auto it = cache.find(key);
    if (it == cache.end()) {
      try {
        const Mesh built = build_mesh(m);
        FUZZ_CHECK(static_cast<long>(built.vertex_count()) <= kMaxMeshVertices, "mesh vertex limit");
        FUZZ_CHECK(built.normals.size() == built.positions.size(), "not one normal per position");
        for (const auto& t : built.triangles)
          for (auto i : t) FUZZ_CHECK(i < built.positions.size(), "procedural index out of range");
        auto core = std::make_shared<const CoreMesh>(to_core_mesh(built, kPath));
        it = cache.emplace(key, std::make_pair(core, std::make_shared<const Mesh>(dequantised(*core)))).first;
      } catch (const InputError&) {
        return;  // over a mesh limit (refused before allocating) or outside the core's range
      }
    }
    triangles += static_cast<long>(it->second.second->triangle_count());
    if (triangles > kMaxFuzzTriangles) return;
    ls.core_meshes.push_back(it->second.first);
    ls.meshes.push_back(it->second.second);
  }

  ls.scene.width = std::min(ls.scene.width, kRenderSide);
  ls.scene.height = std::min(ls.scene.height, kRenderSide);
  // Both renderers may still refuse a scene whose values are outside the core's ranges
  // (an InputError naming the scene); anything else escaping is a finding.
  try {
    check_frame(render_fixed(ls, ls.scene.format), ls.scene.width, ls.scene.height);
    check_frame(render_reference(ls, ls.scene.format), ls.scene.width, ls.scene.height);
  } catch (const InputError&) {
    // Accepted by the loader, refused by the core's ranges: allowed (a clean error).
  }
}
