// geometry_pass: the snapped, clipped, oriented screen triangles of a scene, with the
// renderer's culling decisions (pieces.hpp), for the double reference and the tests.
#include "fixel/renderer.hpp"

#include "pieces.hpp"
#include "scene_check.hpp"

namespace fixel {

using detail::refuse;
using detail::scene_valid;

bool geometry_pass(const Scene& scene, const RenderTarget& target, GeometryCallback cb, void* ctx,
                   RenderStats* stats) noexcept {
  RenderStats local;
  RenderStats& st = stats != nullptr ? *stats : local;
  st = RenderStats{};
  Viewport vp;
  if (!scene_valid(scene, target, nullptr, st)) return false;
  if (!make_viewport(scene.camera, target.width, target.height, &vp)) return refuse(st, FrameLimit::camera);
  uint32_t vbase = 0;  // the object's first vertex in the scene
  for (uint16_t o = 0; o < scene.object_count; ++o) {
    const SceneObject& so = scene.objects[o];
    const Mesh& mesh = *so.mesh;
    const ObjectXform xf = make_object_xform(scene.camera.view, so.model);
    for (uint32_t t = 0; t < mesh.triangle_count; ++t) {
      ++st.triangles_in;
      const MeshTriangle& tri = mesh.triangles[t];
      if (!indices_ok(mesh, tri)) {
        ++st.bad_index;
        continue;
      }
      Vec3<Q16_16> eye[3];
      TrianglePiece pieces[kMaxPieces];
      int n = 0;
      bool flipped = false, clipped = false;
      const PieceResult r =
          source_pieces(vp, xf, mesh, tri, so.cull_backfaces, eye, pieces, &n, &flipped, &clipped);
      // Without FIXEL_CONFIG_CLIPPING (make_pieces clips nothing) the pass stops at the first
      // triangle to clip, after the callbacks of those before it.
      if (!config::kClipping && clipped)
        return refuse(st, FrameLimit::clipping_compiled_out, 0, vbase + tri.v[0]);
      int32_t first_row = 0;
      if (r == PieceResult::degenerate) ++st.degenerate;
      if (r != PieceResult::ok || !pieces_on_screen(vp, pieces, n, &first_row)) {
        ++st.triangles_culled;
        continue;
      }
      if (clipped) ++st.triangles_clipped;
      ++st.triangles_drawn;
      for (int i = 0; i < n; ++i) {
        GeometryTriangle gt;
        gt.screen = pieces[i].s;
        gt.object = o;
        gt.triangle = t;
        gt.piece = static_cast<uint8_t>(i);
        gt.clipped = clipped;
        gt.back_face = flipped;
        for (int k = 0; k < 3; ++k) {
          gt.w_q16[k] = pieces[i].w_q16[k];
          for (int j = 0; j < 3; ++j) gt.bary[k][j] = pieces[i].bary[k][j];
        }
        cb(ctx, gt);
      }
    }
    vbase += mesh.vertex_count;
  }
  return true;
}

}  // namespace fixel
