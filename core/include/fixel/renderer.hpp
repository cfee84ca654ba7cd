// The scanline renderer: scene in, finished lines out, in O(width) memory.
// Owns: RenderTarget, RendererLimits, Renderer (the per-frame pipeline) and geometry_pass
// (the snapped screen triangles, for the double reference and for tests).
//
// Per frame:
//  1. vertex pass: every vertex is transformed and projected once into a 4-byte screen
//     cache (x, y as int16 in Q.4; a sentinel marks "needs clipping");
//  2. triangle passes: back faces, zero-area and off-screen triangles are culled; the rest
//     are sorted by first row into the pending list, a band of rows at a time: a counting
//     scan of the triangle list picks the longest band whose triangles fit the list, a
//     second scan places them (so RAM does not grow with the triangle count; when the first
//     band holds every triangle the counting scan keeps them and there is no second scan);
//     triangles with a flagged vertex are clipped (near, far, guard band) first;
//  3. per row: triangles whose first row it is are set up into the active list (exact
//     incremental edge walks, raster_active.hpp; depths, and the colours or normals as
//     planes);
//     the active entries are kept sorted by span start (insertion sort, the order changes
//     little from row to row) and swept left to right: a span that overlaps no other is
//     visible as it is and shaded directly; where spans overlap, visibility is resolved per
//     pixel into the depth and winner lines first and then each run is shaded, so every
//     covered pixel is shaded exactly once; gaps get the background. Finished rows are
//     packed into the band buffer and handed to the LineSink.
//     A row that more entries cross than max_active holds is rendered in groups from a scan of
//     the triangle list (depths of all groups into the depth line, then each pixel shaded
//     from its winner's group): the same frame at any max_active, slower on such rows only.
//     While rows stay crowded each is rebuilt that way; the first that fits again continues
//     with the ordinary active list.
//
// Renderer RAM (ram_bytes in the stats; all of it in the caller's arena, no heap):
//   sizeof(Renderer)
//   + max_objects * (ObjectXform + FastShading)        per-object frame state (~470 B)
//   + 4 * max_vertices (2 with compact_cache)           screen cache
//   + 12 * shade_cache (a power of two)                 vertex shading cache
//   + 2 * max_pending + 2 * max_height                  pending list and its row ends
//   + 5 * max_width                                     depth line (int32) + winner line (uint8)
//   + max_band_lines * max_width * max_bytes_per_pixel  the band being filled
//   + (136 + 1 + 4) * max_active                        active list (raster_active.hpp), x order
//                                                       and each slot's clipped span (4 bytes)
//   + alignment padding (< 8 per array)
// Stack (not in ram_bytes): the deepest path is the span loop, 2.4 KiB measured on the
// micro:bit (painted stack); the clipper's buffers are in separate, non-inlined frames.
// S1 (1106 vertices, 2208 triangles, 240 x 240 RGB565, 1 line, 48 active, 640 pending,
// 64 shading-cache slots, 1 object) measures 15952 bytes, 13744 with compact_cache; tests/unit/raster_ram.cpp
// asserts <= 16384 and <= 14336 from the stats. The peak active count on S1 is 42.
// Nothing grows with the triangle count except through max_pending, which the caller
// picks: S1 draws 594 triangles, so 640 is one pass (one scan of the triangle list).
//
// Shading, per object: flat (one colour per face, from the face normal at the centroid),
// Gouraud (the model per vertex, colours interpolated) or Phong (normal interpolated,
// renormalised, the model per pixel). Interpolation is perspective-correct unless
// RenderTarget::affine is set. Depth ties go to the triangle submitted first (object order,
// then triangle order): a later triangle must be strictly nearer to win a pixel.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "fixel/band_split.hpp"
#include "fixel/framebuffer.hpp"  // convenience: the full-frame target
#include "fixel/line_sink.hpp"
#include "fixel/raster_triangle.hpp"
#include "fixel/render_stats.hpp"
#include "fixel/scene.hpp"

namespace fixel {

struct RenderTarget {
  uint16_t width = 240;
  uint16_t height = 240;
  PixelFormat format = PixelFormat::rgb565_be;
  bool dither = false;       // 4x4 ordered dithering for formats of 16 bits or fewer
  uint16_t band_lines = 1;   // lines per write_lines call (band mode for DMA), >= 1
  bool affine = false;       // screen-linear interpolation instead of perspective-correct
  BandSet bands{};           // the bands this renderer draws (band_split.hpp); all by default
  const VertexShare* vertices = nullptr;  // a vertex pass shared with other renderers (band_split.hpp)
};

struct RendererLimits {
  uint16_t max_width = 240;
  uint16_t max_height = 240;
  uint16_t max_band_lines = 1;
  uint8_t max_bytes_per_pixel = 4;  // sizes the band buffer (4 covers every format)
  uint32_t max_vertices = 0;        // sum of vertex_count over the scene's objects
  uint32_t max_triangles = 0;       // sum of triangle_count, at most 65534
  // Active-list entries (triangles and clip pieces crossing one row), 141 bytes each; used as
  // at most 254 and at least 7 (kMaxPieces). A row needing more is rendered in groups (slower,
  // the same image); RenderStats::active_peak is what the busiest row needed.
  uint16_t max_active = 48;
  // Triangles collected per pass over the triangle list (the pending list, 2 bytes each);
  // 0: max_triangles, one pass. A smaller list costs more passes (each one re-reads every
  // triangle's screen vertices), never a different image. Raised to max_active if below.
  uint16_t max_pending = 0;
  uint16_t max_objects = 1;         // objects per scene, at most 255
  // false: 4-byte screen cache (x, y) per vertex; back faces, zero-area and off-screen
  // triangles are culled when collected. true: 2 bytes (y only) per vertex; those are
  // collected and culled when their first row is reached (less RAM, more CPU). The image
  // and the stats are the same either way.
  bool compact_cache = false;
  // Slots of the vertex shading cache (12 bytes each; rounded down to a power of two, 0: off):
  // a vertex's Gouraud colour or Phong normal and its depth, direct-mapped by vertex index,
  // so that the triangles sharing a vertex light and project it once. Never changes the
  // image or the stats.
  uint16_t shade_cache = 64;
};

// One screen triangle as the rasterizer sees it, after culling and clipping (geometry_pass).
struct GeometryTriangle {
  ScreenTriangle screen;     // snapped, oriented (signed_area2 > 0)
  uint16_t object = 0;       // index into Scene::objects
  uint32_t triangle = 0;     // index into that object's mesh
  uint8_t piece = 0;         // 0.. for the pieces of a clipped triangle
  bool clipped = false;
  bool back_face = false;    // a back face drawn because culling is off
  int32_t w_q16[3] = {0, 0, 0};  // eye depth of each vertex, Q16.16
  // Vertex k of this triangle = sum_j bary[k][j] * source vertex j (mesh order).
  // Front faces come with vertices 1 and 2 swapped (screen orientation), visible here.
  Q2_30 bary[3][3] = {};
};
using GeometryCallback = void (*)(void* ctx, const GeometryTriangle& t);

// Runs steps 1-2 without an arena (transforms each triangle's vertices directly) and calls
// `cb` for every triangle the renderer would draw, in the renderer's submission order.
// Counts triangles_in/culled/clipped/drawn and bad_index into *stats (if not null).
// Returns false (calling nothing) when the camera or target is outside the safe ranges.
bool geometry_pass(const Scene& scene, const RenderTarget& target, GeometryCallback cb, void* ctx,
                   RenderStats* stats) noexcept;

class Renderer {
 public:
  // Bytes of arena the limits need (the RAM formula above, minus sizeof(Renderer)).
  static size_t arena_bytes(const RendererLimits& limits) noexcept;

  // `arena` must stay valid while the renderer is used; 8-byte alignment is not required.
  Renderer(const RendererLimits& limits, void* arena, size_t arena_size) noexcept;

  // Renders one frame into `sink`. Returns true when every line was delivered, complete
  // (nothing is dropped for lack of room). A frame the limits cannot hold (size, vertex or
  // triangle counts, the arena, a bad camera) is refused before anything is sent
  // (stats->frame_refused; stats->failed_limit, limit_value and needed say which limit and
  // what the frame needs). `stats` may be null. A scene with LightSpace::world lights is
  // rendered as a copy with those lights in eye space (light_space.hpp: 632 bytes more stack
  // on Cortex-M0 for such frames).
  bool render(const Scene& scene, const RenderTarget& target, LineSink& sink,
              RenderStats* stats) noexcept;

  bool ok() const noexcept { return ok_; }  // the arena was large enough for the limits

 private:
  RendererLimits limits_;
  uint8_t* arena_;
  size_t arena_size_;
  bool ok_;
};

}  // namespace fixel
