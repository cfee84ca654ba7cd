// The baked house (fixel-bake --crease 30, compiled in) against the same OBJ loaded through
// the host path (scene JSON with crease_deg 30): one frame each with the core, same scene,
// camera and lights; the frame hashes must be equal. Prints both.
#include <cstdio>
#include <exception>
#include <vector>

#include "house_baked.h"
#include "fixel/checksum_sink.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"

namespace {

std::uint32_t frame_hash(const fixel::host::CoreScene& cs, const fixel::Scene& scene,
                         std::uint32_t& lines) {
  std::vector<std::uint8_t> arena(fixel::Renderer::arena_bytes(cs.limits));
  fixel::Renderer r(cs.limits, arena.data(), arena.size());
  fixel::ChecksumSink sink;
  fixel::RenderStats st{};
  if (!r.render(scene, cs.target, sink, &st) || st.triangles_drawn == 0) return 0;
  lines = sink.lines();
  return sink.hash();
}

}  // namespace

int main() {
  try {
    const auto ls = fixel::host::load_scene_and_meshes(FIXEL_BAKE_SCENE);
    const auto cs = fixel::host::make_core_scene(ls, ls.scene.format);
    if (ls.core_meshes.size() != 1 || ls.core_meshes[0]->scale_log2 != house::kScaleLog2) {
      std::fprintf(stderr, "scale differs: host 2^%d, baked 2^%d\n", ls.core_meshes[0]->scale_log2,
                   house::kScaleLog2);
      return 1;
    }
    std::uint32_t host_lines = 0, baked_lines = 0;
    const std::uint32_t host = frame_hash(*cs, cs->scene, host_lines);
    // The same scene with the object's mesh swapped for the baked one.
    std::vector<fixel::SceneObject> objects(cs->objects);
    objects[0].mesh = &house::kMesh;
    fixel::Scene scene = cs->scene;
    scene.objects = objects.data();
    const std::uint32_t baked = frame_hash(*cs, scene, baked_lines);
    std::printf("host path %u vertices, frame hash 0x%08x (%u lines)\n",
                static_cast<unsigned>(cs->meshes[0].vertex_count), static_cast<unsigned>(host), host_lines);
    std::printf("baked     %u vertices, frame hash 0x%08x (%u lines)\n",
                static_cast<unsigned>(house::kMesh.vertex_count), static_cast<unsigned>(baked), baked_lines);
    if (host == 0 || host != baked || host_lines != baked_lines) {
      std::fprintf(stderr, "the baked frame differs from the host path's\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
