// Loading a scene together with its meshes, sharing identical mesh specs.
#include <map>
#include <tuple>

#include "model/errors.hpp"
#include "src/renderers.hpp"

namespace fixel::host {

LoadedScene load_scene_and_meshes(const std::string& path) {
  LoadedScene ls;
  ls.scene = load_scene(path);
  using Key =
      std::tuple<std::string, int, int, double, double, double, double, bool, std::string, double>;
  std::map<Key, std::pair<std::shared_ptr<const CoreMesh>, std::shared_ptr<const Mesh>>> cache;
  long total_triangles = 0;
  for (size_t i = 0; i < ls.scene.objects.size(); ++i) {
    const MeshSpec& m = ls.scene.objects[i].mesh;
    const double crease = ls.scene.objects[i].crease_deg;
    const Key key{m.kind, m.segments, m.rings, m.radius, m.minor_radius,
                  m.size, m.height,   m.caps,  m.file,   crease < 0 ? -1 : crease};
    auto it = cache.find(key);
    if (it == cache.end()) {
      try {
        const Mesh built = build_mesh(m, crease);
        auto core =
            std::make_shared<const CoreMesh>(to_core_mesh(built, m.kind == "obj" ? m.file : path));
        auto deq = std::make_shared<const Mesh>(dequantised(*core));
        it = cache.emplace(key, std::make_pair(core, deq)).first;
      } catch (const InputError& e) {
        // Procedural meshes have no file of their own: name the scene and the object.
        if (m.kind == "obj") throw;
        throw InputError(located(path, "objects[" + std::to_string(i) + "].mesh", e.what()));
      }
    }
    total_triangles += static_cast<long>(it->second.second->triangle_count());
    if (total_triangles > 4 * kMaxMeshTriangles)
      throw InputError(
          located(path, "objects",
                  "more than " + std::to_string(4 * kMaxMeshTriangles) + " triangles in all"));
    ls.core_meshes.push_back(it->second.first);
    ls.meshes.push_back(it->second.second);
  }
  return ls;
}

}  // namespace fixel::host
