// The frame loop: Renderer (arena, limits) and render(), which walks the rows band by band
// (collect the band's triangles, activate each row's, render the row, send the band).
// The one translation unit of the renderer's hot jobs: each job is an internal header
// (core/README.md lists them), included here so that their calls stay inlinable.
#include "fixel/renderer.hpp"

#include "fixel/light_space.hpp"
#include "fixel/lighting_fast.hpp"
#include "fixel/raster_active.hpp"
#include "fixel/raster_span.hpp"

#include "arena_layout.hpp"
#include "frame.hpp"
#include "pieces.hpp"
#include "projection.hpp"
#include "binning.hpp"
#include "triangle_setup.hpp"
#include "active_list.hpp"
#include "visibility.hpp"
#include "crowded_rows.hpp"
#include "band_resume.hpp"
#include "scene_check.hpp"

namespace fixel {

using detail::kMaxTotalTriangles;
using detail::refuse;
using detail::scene_valid;

// A renderer of a band set projects only its part of the vertices (it cannot see a vertex to
// clip in the others' parts) and rebuilds its rows after a jump through the crowded-row path.
static_assert(config::kBandSplit ? config::kClipping && config::kCrowdedRows : true,
              "FIXEL_CONFIG_CLIPPING=0 or FIXEL_CONFIG_CROWDED_ROWS=0 needs FIXEL_CONFIG_BAND_SPLIT=0");

namespace {

// The frame ends early: the sink refused it, a line, or a buffer (acquire_lines).
bool sink_abort(LineSink& sink, RenderStats& st) noexcept {
  st.sink_aborted = true;
  st.failed_limit = FrameLimit::sink;
  sink.end_frame(false);
  return false;
}

// Where the band from row y0 is rendered: the sink's own buffer when it offers one
// (LineSink::acquire_lines), else the arena's. False: the sink aborted the frame.
bool band_buffer(LineSink& sink, Frame& f, int32_t y0, int32_t band, uint8_t** out) noexcept {
  const int32_t left = f.vp.height - y0;
  uint8_t* own = nullptr;
  if (!sink.acquire_lines(static_cast<uint16_t>(y0), static_cast<uint16_t>(band < left ? band : left), &own))
    return sink_abort(sink, *f.st);
  *out = own != nullptr ? own : f.band;
  return true;
}

}  // namespace

namespace {

// The limits as the renderer uses them. max_active: at most 254 (the x order and the winner
// line name slots in 8 bits), at least kMaxPieces (a crowded row's group must take any
// triangle); rows crossed by more entries are rendered in groups (render_crowded_row).
RendererLimits normalised(RendererLimits l) noexcept {
  if (l.max_active > 254) l.max_active = 254;
  if (l.max_active < kMaxPieces) l.max_active = kMaxPieces;
  if (l.max_objects > 255) l.max_objects = 255;  // ActiveTriangle::object is 8 bits
  if (l.max_triangles > kMaxTotalTriangles) l.max_triangles = kMaxTotalTriangles;
  if (l.max_band_lines == 0) l.max_band_lines = 1;
  if (!config::kXyCache) l.compact_cache = true;  // the only cache this build has
  return l;
}

}  // namespace

size_t Renderer::arena_bytes(const RendererLimits& limits) noexcept {
  return layout_for(normalised(limits)).total + 8;  // + worst-case alignment of the arena start
}

Renderer::Renderer(const RendererLimits& limits, void* arena, size_t arena_size) noexcept
    : limits_(normalised(limits)), arena_(static_cast<uint8_t*>(arena)), arena_size_(arena_size), ok_(false) {
  ok_ = arena_ != nullptr && arena_size_ >= arena_bytes(limits_);
}

bool Renderer::render(const Scene& scene, const RenderTarget& target, LineSink& sink,
                      RenderStats* stats) noexcept {
  // World-space lights: moved into eye space once per frame (light_space.hpp).
  if constexpr (config::kWorldLights) {
    if (has_world_lights(scene.lighting)) return render_with_eye_lights(*this, scene, target, sink, stats);
  }
  RenderStats local;
  RenderStats& st = stats != nullptr ? *stats : local;
  st = RenderStats{};
  if constexpr (!config::kWorldLights) {
    const int w = first_world_light(scene.lighting);
    if (w >= 0) return refuse(st, FrameLimit::world_lights_compiled_out, 0, static_cast<uint32_t>(w));
  }
  Frame f{};
  f.scene = &scene;
  f.tgt = target;
  f.st = &st;
  f.clip_vertex = kNoClipVertex;
  const Layout lay = layout_for(limits_);
  st.ram_bytes = static_cast<uint32_t>(sizeof(Renderer) + lay.total);
  if (!ok_) {
    return refuse(st, FrameLimit::arena, static_cast<uint32_t>(arena_ == nullptr ? 0 : arena_size_),
                  static_cast<uint32_t>(arena_bytes(limits_)));
  }
  if (!scene_valid(scene, target, &limits_, st)) return false;
  if (!make_viewport(scene.camera, target.width, target.height, &f.vp)) return refuse(st, FrameLimit::camera);
  FrameInfo info;
  info.width = target.width;
  info.height = target.height;
  info.format = target.format;
  info.max_band_lines = target.band_lines;
  info.stride = line_bytes(target.format, target.width);
  info.bands = target.bands;
  f.stride = info.stride;

  uint8_t* base = arena_;
  while ((reinterpret_cast<uintptr_t>(base) & 7u) != 0) ++base;
  f.obj = reinterpret_cast<ObjectFrame*>(base + lay.objects);
  // band_split.hpp: a screen cache shared by renderers (null without FIXEL_CONFIG_BAND_SPLIT)
  const VertexShare* share = config::kBandSplit ? target.vertices : nullptr;
  uint8_t* cache = share != nullptr ? static_cast<uint8_t*>(share->cache) : base + lay.cache;
  const bool compact = !config::kXyCache || limits_.compact_cache;
  f.cache = compact ? nullptr : reinterpret_cast<CachedVertex*>(cache);
  f.cache_y = compact ? reinterpret_cast<int16_t*>(cache) : nullptr;
  const uint32_t slots = shade_slots(limits_);
  f.shade = slots != 0 ? reinterpret_cast<ShadeSlot*>(base + lay.shade) : nullptr;
  f.shade_mask = slots - 1;
  for (uint32_t i = 0; i < slots; ++i) f.shade[i].tag = 0;
  f.row_end = reinterpret_cast<uint16_t*>(base + lay.rows);
  f.pending = reinterpret_cast<uint16_t*>(base + lay.pending);
  f.max_pending = pending_capacity(limits_);
  f.depth = reinterpret_cast<int32_t*>(base + lay.depth);
  f.winner = base + lay.winner;
  f.band = base + lay.band;
  f.act = reinterpret_cast<ActiveTriangle*>(base + lay.active);
  f.xorder = base + lay.xorder;
  f.bounds = reinterpret_cast<SpanBounds*>(base + lay.bounds);
  f.max_act = limits_.max_active;
  f.n_act = 0;
  f.n_sorted = 0;
  f.free_hint = 0;
  for (int i = 0; i < f.max_act; ++i) f.act[i].shading = kFreeSlot;

  uint32_t vbase = 0, tbase = 0;
  for (uint16_t o = 0; o < scene.object_count; ++o) {
    const SceneObject& so = scene.objects[o];
    ObjectFrame& of = f.obj[o];
    of.xf = make_object_xform(scene.camera.view, so.model);
    of.vbase = vbase;
    of.tbase = tbase;
    of.fast_ok = make_fast_shading(*so.material, scene.lighting, of.fast);
    if (!config::kGeneralLighting && !of.fast_ok)
      return refuse(st, FrameLimit::lighting_compiled_out, 0, o);
    vbase += so.mesh->vertex_count;
    tbase += so.mesh->triangle_count;
  }
  uint32_t lo = 0, hi = vbase;
  if (share != nullptr) {
    if (!vertex_share_valid(*share, vbase, limits_.compact_cache)) return refuse(st, FrameLimit::target);
    vertex_share_part(*share, vbase, &lo, &hi);
  }
  for (uint16_t o = 0; o < scene.object_count; ++o) project_object(f, o, lo, hi);
  if (!config::kClipping && f.clip_vertex != kNoClipVertex)
    return refuse(st, FrameLimit::clipping_compiled_out, 0, f.clip_vertex);
  if (share != nullptr && share->sync != nullptr && !share->sync(share->ctx, share->index))
    return refuse(st, FrameLimit::sink);
  collect_band(f, 0, 0);

  if (!sink.begin_frame(info)) return sink_abort(sink, st);
  const int32_t band = target.band_lines;
  int32_t band_start = 0;
  uint8_t* out = f.band;  // the band being rendered (band_buffer)
  // band_split.hpp: rows not in the set (every row without FIXEL_CONFIG_BAND_SPLIT)
  BandCursor bands(config::kBandSplit ? target.bands : BandSet{}, target.band_lines);
  bool jumped = false;
  for (int32_t y = 0; y < f.vp.height; ++y) {
    if (y == f.band_end) collect_band(f, y, 0);
    if (bands.skip()) {
      f.crowded = jumped = true;  // nothing activated; rebuilt where ours begin
    } else if (jumped) {
      jumped = false;
      f.crowded = !resume_row(f, y);
    }
    for (;;) {
      f.st = bands.mine() ? &st : &f.uncounted;  // their triangles and pixels count elsewhere
      for (uint32_t i = y == f.band_begin ? 0u : f.row_end[y - 1]; i < f.row_end[y]; ++i)
        activate(f, f.pending[i], y);  // nothing once the row is crowded
      if (f.row_more == 0) break;
      f.st = &st;
      collect_band(f, y, f.row_more);  // the next part of this row's triangles
    }
    // Without FIXEL_CONFIG_CROWDED_ROWS a row the active list cannot hold ends the frame.
    if (!config::kCrowdedRows && f.crowded) {
      refuse(st, FrameLimit::max_active, static_cast<uint32_t>(f.max_act), static_cast<uint32_t>(f.max_act) + 1u);
      sink.end_frame(false);
      return false;
    }
    if (bands.mine() && y == band_start && !band_buffer(sink, f, band_start, band, &out)) return false;
    uint8_t* line = (bands.mine() ? out : f.band) + static_cast<size_t>(y - band_start) * f.stride;
    if (!bands.skip() && (!f.crowded || !(config::kCrowdedRows && render_crowded_row(f, y, line)))) {
      if (static_cast<uint32_t>(f.n_act) > f.st->active_peak) f.st->active_peak = static_cast<uint32_t>(f.n_act);
      if (bands.mine()) render_row(f, y, line);
      advance_row(f, y + 1);
    }
    if (y - band_start + 1 == band || y + 1 == f.vp.height) {
      const uint16_t count = static_cast<uint16_t>(y - band_start + 1);
      if (bands.mine() && !sink.write_lines(static_cast<uint16_t>(band_start), count, out)) return sink_abort(sink, st);
      band_start = y + 1;
      bands.next();
    }
    f.st = &st;
  }
  sink.end_frame(true);
  return true;
}

}  // namespace fixel
