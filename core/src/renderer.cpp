// The scanline renderer (see renderer.hpp for the pipeline and the RAM formula).
#include "fixel/renderer.hpp"

#include "fixel/light_space.hpp"
#include "fixel/lighting_fast.hpp"
#include "fixel/raster_active.hpp"
#include "fixel/raster_span.hpp"

namespace fixel {
namespace {

constexpr int16_t kNeedsClip = INT16_MIN;
constexpr uint32_t kMaxTotalTriangles = 65534;

struct CachedVertex {
  int16_t x_q4, y_q4;  // x_q4 == kNeedsClip: outside near/far/guard band
};

// One slot of the vertex shading cache (RendererLimits::shade_cache): a source vertex's
// Gouraud colour (Rgb15, UQ1.15) or its Phong normal as set_planes takes it (Q1.15), and its
// depth. Stored only from unclipped triangles, where the depth is the vertex's own.
struct ShadeSlot {
  uint16_t tag;      // global vertex index + 1; 0: empty
  uint16_t v[3];
  uint32_t z_q28;    // near / w (ScreenVertex::z_q28)
};
static_assert(sizeof(ShadeSlot) == 12, "the RAM formula in renderer.hpp counts 12 B per slot");

struct ObjectFrame {
  ObjectXform xf;
  FastShading fast;
  uint32_t vbase, tbase;
  bool fast_ok;
};

// A slot's span on the current row, clipped to the screen: [lo, hi), empty when lo >= hi
// (active_span's result, set whenever the entry's walks move: the row sort and the sweep then
// read these 4 bytes instead of the 136-byte entry).
struct SpanBounds {
  uint16_t lo, hi;  // in [0, width]
};

struct Layout {
  size_t objects, cache, shade, rows, pending, depth, winner, band, active, xorder, bounds, total;
};

size_t align8(size_t v) noexcept { return (v + 7u) & ~size_t{7}; }

// Entries of the pending list: max_pending (0: max_triangles), at least max_active (shorter
// lists only cost passes), at most max_triangles.
uint32_t pending_capacity(const RendererLimits& l) noexcept {
  uint32_t p = l.max_pending == 0 ? l.max_triangles : l.max_pending;
  if (p < l.max_active) p = l.max_active;
  return p < l.max_triangles ? p : l.max_triangles;
}

// Slots of the vertex shading cache: shade_cache rounded down to a power of two (0: none).
uint32_t shade_slots(const RendererLimits& l) noexcept {
  uint32_t n = l.shade_cache;
  while ((n & (n - 1)) != 0) n &= n - 1;
  return n;
}

Layout layout_for(const RendererLimits& l) noexcept {
  Layout o{};
  size_t at = 0;
  auto take = [&at](size_t bytes) {
    const size_t here = at;
    at = align8(at + bytes);
    return here;
  };
  o.objects = take(sizeof(ObjectFrame) * l.max_objects);
  o.cache = take((l.compact_cache ? sizeof(int16_t) : sizeof(CachedVertex)) * l.max_vertices);
  o.shade = take(sizeof(ShadeSlot) * shade_slots(l));
  o.rows = take(sizeof(uint16_t) * l.max_height);
  o.pending = take(sizeof(uint16_t) * pending_capacity(l));
  o.depth = take(sizeof(int32_t) * l.max_width);
  o.winner = take(sizeof(uint8_t) * l.max_width);
  o.band = take(size_t{l.max_band_lines} * l.max_width * l.max_bytes_per_pixel);
  o.active = take(sizeof(ActiveTriangle) * l.max_active);
  o.xorder = take(sizeof(uint8_t) * l.max_active);
  o.bounds = take(sizeof(SpanBounds) * l.max_active);
  o.total = at;
  return o;
}

// Everything one frame needs, on the stack of render().
struct Frame {
  const Scene* scene;
  RenderTarget tgt;
  Viewport vp;
  RenderStats* st;
  RenderStats uncounted;  // where the repeated scans of the triangle list count
  ObjectFrame* obj;
  CachedVertex* cache;   // xy cache (default)
  int16_t* cache_y;      // compact cache: y only (RendererLimits::compact_cache)
  ShadeSlot* shade;      // vertex shading cache, direct-mapped by global vertex index
  uint32_t shade_mask;   // its slots - 1 (shade null when it has none)
  uint16_t* row_end;     // per row of the band: one past its last pending entry
  uint16_t* pending;     // the band's triangles (global index), by first row
  uint32_t max_pending;
  int32_t band_begin, band_end;  // rows [band_begin, band_end) are collected
  uint32_t row_more;             // > 0: row band_begin has more triangles than these
  int32_t* depth;
  uint8_t* winner;
  uint8_t* band;
  size_t stride;
  ActiveTriangle* act;   // slots; a free slot has shading == kFreeSlot
  uint8_t* xorder;       // the n_act used slots, sorted by span start before each row
  SpanBounds* bounds;    // per slot: its span on the current row
  int n_act;
  int n_sorted;          // xorder[0 .. n_sorted) is sorted (the rest: activated since)
  int max_act;
  int free_hint;         // where the search for a free slot starts
  // Rows that more entries cross than the list holds (render_crowded_row): while `crowded`,
  // each row is rebuilt from a scan of the triangle list instead of the pending list.
  bool crowded;
  bool no_room;          // set by an activation that did not fit (nothing was taken)
  bool rescan;           // activating for render_crowded_row: pieces off the row take no slot
  uint32_t count_from;   // crowded: triangles of this row from this index on are counted
};

constexpr uint8_t kFreeSlot = 0xFF;

// Sets the slot's SpanBounds from its walks: active_span's bounds over the screen's width,
// stored without active_span's test (through it S1 Gouraud took 2.4 instructions a pixel
// more), so the bounds are empty exactly when active_span's are.
__attribute__((always_inline)) inline void set_bounds(Frame& f, uint8_t slot) noexcept {
  int32_t lo = 0, hi = 0;
  clamped_row_bounds(f.act[slot], 0, f.vp.width, &lo, &hi);
  f.bounds[slot] = {static_cast<uint16_t>(lo), static_cast<uint16_t>(hi)};
}

// The vertex shading cache's slot for global vertex gv (null without a cache, or for an index
// the 16-bit tag cannot name), and whether it holds that vertex.
// Direct-mapped on gv ^ (gv >> 6): consecutive vertices still take distinct slots (within each
// aligned run of 64), and a UV sphere whose rings are 64 j + 1 vertices apart no longer has a
// quad's two rings collide (192 segments: two of a quad's vertices shared a slot, and 1.96 of
// every drawn triangle's 3 vertices missed; 1.13 with the fold).
inline ShadeSlot* shade_slot(const Frame& f, uint32_t gv) noexcept {
  return f.shade != nullptr && gv < 0xFFFFu ? &f.shade[(gv ^ (gv >> 6)) & f.shade_mask] : nullptr;
}
inline uint16_t shade_tag(uint32_t gv) noexcept { return static_cast<uint16_t>(gv + 1u); }

// The source vertex of vertex k of an unclipped piece (its weights are one 1.0, maybe
// reordered: make_pieces swaps vertices 1 and 2 of a front face).
inline int source_vertex(const TrianglePiece& p, int k) noexcept {
  int j = 0;
  while (j < 2 && p.bary_q30[k][j] == 0) ++j;
  return j;
}

bool indices_ok(const Mesh& m, const MeshTriangle& t) noexcept {
  return t.v[0] < m.vertex_count && t.v[1] < m.vertex_count && t.v[2] < m.vertex_count;
}

// Does a triangle's bounding box (Q.4) contain a pixel centre on screen, in some column and
// row? *y0 is its first row (not clamped).
// V: ScreenVertex or CachedVertex (the scan reads the cache in place, building nothing).
template <class V>
bool box_on_screen(const Viewport& vp, const V& v0, const V& v1, const V& v2, int32_t* y0) noexcept {
  const V* v[3] = {&v0, &v1, &v2};
  int32_t xlo = v0.x_q4, xhi = xlo, ylo = v0.y_q4, yhi = ylo;
  for (int k = 1; k < 3; ++k) {
    xlo = v[k]->x_q4 < xlo ? v[k]->x_q4 : xlo;
    xhi = v[k]->x_q4 > xhi ? v[k]->x_q4 : xhi;
    ylo = v[k]->y_q4 < ylo ? v[k]->y_q4 : ylo;
    yhi = v[k]->y_q4 > yhi ? v[k]->y_q4 : yhi;
  }
  int32_t c0 = 0, c1 = 0, y1 = 0;
  centres_in(xlo, xhi, &c0, &c1);
  centres_in(ylo, yhi, y0, &y1);
  return c0 < c1 && c1 > 0 && c0 < vp.width && *y0 < y1 && y1 > 0 && *y0 < vp.height;
}

// An eye coordinate at the int32 limit: beyond the safe range (|eye| < 2^15, geometry.hpp).
bool saturated(const Vec3<Q16_16>& e) noexcept {
  // raw + 2^31 + 1 (mod 2^32) is 0 for INT32_MAX, 1 for INT32_MIN and above 1 otherwise.
  // Combined with | on integers (no branch per coordinate; clang rejects | on bools).
  auto at_limit = [](int32_t raw) -> uint32_t { return static_cast<uint32_t>(raw) + 0x80000001u <= 1u ? 1u : 0u; };
  return (at_limit(e.x.raw) | at_limit(e.y.raw) | at_limit(e.z.raw)) != 0u;
}

// Transforms and projects the three vertices of a source triangle, then makes its pieces.
PieceResult source_pieces(const Viewport& vp, const ObjectXform& xf, const Mesh& mesh,
                          const MeshTriangle& t, bool cull, Vec3<Q16_16> eye[3],
                          TrianglePiece* pieces, int* count, bool* flipped, bool* clipped) noexcept {
  ScreenVertex sv[3];
  bool ok[3];
  for (int k = 0; k < 3; ++k) {
    eye[k] = eye_position(xf, mesh.positions[t.v[k]]);
    // A saturated eye coordinate is beyond the safe range (|eye| < 2^15, geometry.hpp):
    // the clamped vertex would draw a different triangle, so the triangle is refused.
    if (saturated(eye[k])) {
      *count = 0;
      return PieceResult::outside;
    }
    ok[k] = project(vp, eye[k], &sv[k]);
  }
  return make_pieces(vp, eye, sv, ok, cull, pieces, count, flipped, clipped);
}

// Bounds of the pieces: do they reach a pixel centre on screen? First row (clamped to 0).
bool pieces_on_screen(const Viewport& vp, const TrianglePiece* p, int n, int32_t* first_row) noexcept {
  bool any = false;
  int32_t best = INT32_MAX;
  for (int i = 0; i < n; ++i) {
    int32_t y0 = 0;
    if (!box_on_screen(vp, p[i].s.v[0], p[i].s.v[1], p[i].s.v[2], &y0)) continue;
    any = true;
    if (y0 < best) best = y0;
  }
  *first_row = best < 0 ? 0 : best;
  return any;
}

// ---- pass 1: vertices, and the scans that collect triangles by first row ---------------

// A triangle with a vertex outside near/far/guard band: clipped to find its first row (or
// that it is culled). Not inlined, so its clip buffers stay off the common path's stack.
__attribute__((noinline)) bool collect_clipped(Frame& f, const SceneObject& so, const ObjectFrame& of,
                                              const MeshTriangle& tri, RenderStats& st,
                                              int32_t* first_row) {
  Vec3<Q16_16> eye[3];
  TrianglePiece pieces[kMaxPieces];
  int n = 0;
  bool flipped = false, clipped = false;
  const PieceResult r =
      source_pieces(f.vp, of.xf, *so.mesh, tri, so.cull_backfaces, eye, pieces, &n, &flipped, &clipped);
  if (r == PieceResult::degenerate) ++st.degenerate;
  if (r != PieceResult::ok || !pieces_on_screen(f.vp, pieces, n, first_row)) {
    ++st.triangles_culled;
    return false;
  }
  ++st.triangles_clipped;
  return true;
}

// Every vertex of object o transformed and projected once into the screen cache (those of
// the scene's vertices lo .. hi - 1: a VertexShare's part).
void project_object(Frame& f, uint16_t o, uint32_t lo, uint32_t hi) {
  const SceneObject& so = f.scene->objects[o];
  const Mesh& mesh = *so.mesh;
  const ObjectFrame& of = f.obj[o];
  const bool compact = f.cache_y != nullptr;
  CachedVertex* cache = compact ? nullptr : f.cache + of.vbase;
  int16_t* cache_y = compact ? f.cache_y + of.vbase : nullptr;
  const uint32_t first = lo > of.vbase ? lo - of.vbase : 0;
  const uint32_t last = hi <= of.vbase ? 0 : hi - of.vbase < mesh.vertex_count ? hi - of.vbase : mesh.vertex_count;
  for (uint32_t v = first; v < last; ++v) {
    ScreenVertex sv;
    const Vec3<Q16_16> e = eye_position(of.xf, mesh.positions[v]);
    // A saturated eye coordinate sends the triangle to source_pieces, which refuses it.
    const bool ok = !saturated(e) && project(f.vp, e, &sv, false);  // the cache keeps x, y
    if (compact) {
      cache_y[v] = ok ? static_cast<int16_t>(sv.y_q4) : kNeedsClip;
    } else {
      cache[v] = ok ? CachedVertex{static_cast<int16_t>(sv.x_q4), static_cast<int16_t>(sv.y_q4)}
                    : CachedVertex{kNeedsClip, 0};
    }
  }
}

// What a scan of one object's triangles reads, hoisted out of the triangle loop.
struct ObjectScan {
  const SceneObject* so;
  const ObjectFrame* of;
  const CachedVertex* cache;  // null in compact mode
  const int16_t* cache_y;     // null unless compact
};

// first_row_of for the compact cache and for triangles that need the clipper.
__attribute__((noinline)) bool first_row_slow(Frame& f, const ObjectScan& os, const MeshTriangle& tri,
                                              RenderStats& st, int32_t* first_row) {
  if (os.cache_y != nullptr) {
    const int16_t* cache_y = os.cache_y;
    if (cache_y[tri.v[0]] != kNeedsClip && cache_y[tri.v[1]] != kNeedsClip && cache_y[tri.v[2]] != kNeedsClip) {
      // Rows only; culling (facing, zero area, x off screen) happens at activation.
      ScreenTriangle rows{};
      for (int k = 0; k < 3; ++k) rows.v[k].y_q4 = cache_y[tri.v[k]];
      int32_t y0 = 0, y1 = 0;
      row_range(rows, &y0, &y1);
      if (y1 <= 0 || y0 >= f.vp.height || y0 >= y1) {
        ++st.triangles_culled;
        return false;
      }
      *first_row = y0 < 0 ? 0 : y0;
      return true;
    }
  }
  return collect_clipped(f, *os.so, *os.of, tri, st, first_row);
}

// First row of triangle t, or false when it is culled (or has a bad index). Every scan of
// the triangle list gives the same answer; only the first counts into the real stats.
__attribute__((always_inline)) inline bool first_row_of(Frame& f, const ObjectScan& os, uint32_t t, RenderStats& st, int32_t* first_row) {
  const Mesh& mesh = *os.so->mesh;
  const MeshTriangle& tri = mesh.triangles[t];
  ++st.triangles_in;
  if (!indices_ok(mesh, tri)) {
    ++st.bad_index;
    return false;
  }
  *first_row = 0;
  if (os.cache == nullptr) return first_row_slow(f, os, tri, st, first_row);
  const CachedVertex& c0 = os.cache[tri.v[0]];
  const CachedVertex& c1 = os.cache[tri.v[1]];
  const CachedVertex& c2 = os.cache[tri.v[2]];
  if (c0.x_q4 == kNeedsClip || c1.x_q4 == kNeedsClip || c2.x_q4 == kNeedsClip)
    return first_row_slow(f, os, tri, st, first_row);
  // Same integers make_pieces would see: the cache holds the snapped projections.
  // signed_area2 of the cached vertices.
  const int64_t area = smul32_wide_small(c1.x_q4 - c0.x_q4, c2.y_q4 - c0.y_q4) -
                       smul32_wide_small(c2.x_q4 - c0.x_q4, c1.y_q4 - c0.y_q4);
  if (area == 0) {
    ++st.degenerate;
    ++st.triangles_culled;
    return false;
  }
  if (area > 0 && os.so->cull_backfaces) {  // front faces have area2 < 0 (y down)
    ++st.triangles_culled;
    return false;
  }
  // pieces_on_screen for one unclipped triangle, without building a piece.
  if (!box_on_screen(f.vp, c0, c1, c2, first_row)) {
    ++st.triangles_culled;
    return false;
  }
  if (*first_row < 0) *first_row = 0;
  return true;
}

// Calls fn(global index, first row) for every triangle that survives culling, in
// submission order.
template <class Fn>
void scan_triangles(Frame& f, bool count, Fn fn) {
  RenderStats& st = count ? *f.st : f.uncounted;
  for (uint16_t o = 0; o < f.scene->object_count; ++o) {
    const ObjectFrame& of = f.obj[o];
    const ObjectScan os{&f.scene->objects[o], &of, f.cache != nullptr ? f.cache + of.vbase : nullptr,
                        f.cache_y != nullptr ? f.cache_y + of.vbase : nullptr};
    const uint32_t n = os.so->mesh->triangle_count;
    for (uint32_t t = 0; t < n; ++t) {
      int32_t fr = 0;
      if (first_row_of(f, os, t, st, &fr)) fn(of.tbase + t, fr);
    }
  }
}

// Collects the triangles that start in the next band of rows [y0, band_end) into the
// pending list, sorted by first row (then submission order): a counting scan picks the
// longest band whose triangles fit max_pending, a second scan places them. The first `skip`
// triangles of row y0 are already done; when the rest of row y0 alone does not fit, the band
// is that row and f.row_more says how many of its triangles are done after this part.
void collect_band(Frame& f, int32_t y0, uint32_t skip) {
  const int32_t h = f.vp.height;
  uint16_t* row = f.row_end;  // per row: count, then (after placing) one past its last entry
  for (int32_t y = y0; y < h; ++y) row[y] = 0;
  const uint32_t cap = f.max_pending;
  // The first collection keeps what its counting scan finds (in order, with first rows), so
  // that when everything fits no second scan is needed: the indices in the pending list, the
  // first rows and the sorted copy in the active list's memory (still empty) when it holds
  // them, else in the pending list's upper two thirds (then up to a third of the list is kept;
  // a 36,480-triangle sphere keeps its 9,700 survivors and skips a scan of 36,480).
  const bool first = y0 == 0 && skip == 0;
  const bool in_act = size_t{4} * cap <= sizeof(ActiveTriangle) * static_cast<size_t>(f.max_act);
  const uint32_t keep_cap = !first ? 0 : (in_act ? cap : cap / 3);
  uint16_t* scratch = keep_cap == 0 ? nullptr
                                    : (in_act ? reinterpret_cast<uint16_t*>(f.act) : f.pending + keep_cap);
  uint32_t kept = 0;
  scan_triangles(f, first, [&](uint32_t g, int32_t fr) {
    if (fr < y0) return;
    ++row[fr];
    if (scratch != nullptr && kept < keep_cap) {
      f.pending[kept] = static_cast<uint16_t>(g);
      scratch[kept++] = static_cast<uint16_t>(fr);
    }
  });
  row[y0] = static_cast<uint16_t>(row[y0] - skip);
  f.row_more = 0;
  uint32_t total = 0;
  int32_t y1 = y0;
  while (y1 < h && total + row[y1] <= cap) total += row[y1++];
  if (y1 == y0) {  // the rest of row y0 does not fit: the next cap of them, in order
    row[y0] = static_cast<uint16_t>(cap);
    f.row_more = skip + cap;
    y1 = y0 + 1;
  }
  uint32_t at = 0;  // row[y] = where row y's entries start
  for (int32_t y = y0; y < y1; ++y) {
    const uint32_t c = row[y];
    row[y] = static_cast<uint16_t>(at);
    at += c;
  }
  const uint32_t limit = at;
  f.band_begin = y0;
  f.band_end = y1;
  const bool all_kept = scratch != nullptr && y1 == h && f.row_more == 0 && kept == limit;
  if (all_kept) {  // a stable counting sort of what the counting scan kept
    uint16_t* sorted = scratch + keep_cap;
    for (uint32_t i = 0; i < kept; ++i) sorted[row[scratch[i]]++] = f.pending[i];
    for (uint32_t i = 0; i < kept; ++i) f.pending[i] = sorted[i];
  }
  if (scratch != nullptr && in_act)
    for (int i = 0; i < f.max_act; ++i) f.act[i].shading = kFreeSlot;  // the slots again
  if (all_kept) return;
  uint32_t seen = 0;  // triangles of row y0 met so far
  scan_triangles(f, false, [&](uint32_t g, int32_t fr) {
    if (fr < y0 || fr >= y1) return;
    if (fr == y0 && seen++ < skip) return;
    // The counts are exact, so only a part of row y0 (then the only row) reaches the limit.
    if (row[fr] < limit) f.pending[row[fr]++] = static_cast<uint16_t>(g);
  });
}

// ---- activation --------------------------------------------------------------------------

// Face normal (eye space, unit) of a source triangle.
Vec3<Q2_30> face_normal(const Vec3<Q16_16> e[3]) noexcept {
  const Vec3<Q16_16> u = e[1] - e[0], w = e[2] - e[0];
  int64_t c[3] = {int64_t{u.y.raw} * w.z.raw - int64_t{u.z.raw} * w.y.raw,
                  int64_t{u.z.raw} * w.x.raw - int64_t{u.x.raw} * w.z.raw,
                  int64_t{u.x.raw} * w.y.raw - int64_t{u.y.raw} * w.x.raw};
  int64_t big = 0;
  for (int64_t v : c) big = (v < 0 ? -v : v) > big ? (v < 0 ? -v : v) : big;
  int sh = 0;
  while ((big >> sh) >= (int64_t{1} << 30)) ++sh;
  using Raw = Fixed<int32_t, 30>;
  const Vec3<Raw> n{Raw::from_raw(static_cast<int32_t>(c[0] >> sh)),
                    Raw::from_raw(static_cast<int32_t>(c[1] >> sh)),
                    Raw::from_raw(static_cast<int32_t>(c[2] >> sh))};
  return normalize(n);
}

int16_t to_q15(Q2_30 v) noexcept {
  const int32_t r = round_shift_sat32<15>(v.wide());
  return static_cast<int16_t>(r > 32767 ? 32767 : (r < -32767 ? -32767 : r));
}

// Does a piece have row y (rows before its first are empty spans in the list, as at
// activation)? Only rescans ask: a piece finished before y needs no slot there.
bool piece_on_row(const TrianglePiece& p, int32_t y) noexcept {
  int32_t y0 = 0, y1 = 0;
  row_range(p.s, &y0, &y1);
  return y < y1;
}

// A free slot for a new entry, appended to the x order (the row sort places it). The caller
// has checked that there is room and fills the entry in place.
ActiveTriangle& take_slot(Frame& f) noexcept {
  int slot = f.free_hint;
  while (f.act[slot].shading != kFreeSlot) slot = slot + 1 == f.max_act ? 0 : slot + 1;
  f.xorder[f.n_act++] = static_cast<uint8_t>(slot);
  f.free_hint = slot + 1 == f.max_act ? 0 : slot + 1;
  return f.act[slot];
}

// The activation of one source triangle, split in three so that the deep frames (the clip
// pieces, the shading inputs) never sit on the stack together with the span loop's
// (render_row), which keeps the micro:bit's stack peak down: activate (the unclipped fast
// path), activate_clipped (the clipper) and activate_pieces (shading inputs, entries).
struct SourceTriangle {
  uint16_t object;
  uint32_t index;  // global triangle index
  const MeshTriangle* tri;
};

__attribute__((noinline)) void activate_pieces(Frame& f, const SourceTriangle& src, int32_t y,
                                               const TrianglePiece* pieces, int n, bool clipped,
                                               const Vec3<Q16_16>* clip_eye);

__attribute__((noinline)) void activate_clipped(Frame& f, const SourceTriangle& src, int32_t y) {
  const SceneObject& so = f.scene->objects[src.object];
  const ObjectFrame& of = f.obj[src.object];
  Vec3<Q16_16> eye[3];
  TrianglePiece pieces[kMaxPieces];
  int n = 0;
  bool flipped = false, clipped = false;
  const PieceResult pr =
      source_pieces(f.vp, of.xf, *so.mesh, *src.tri, so.cull_backfaces, eye, pieces, &n, &flipped, &clipped);
  int32_t first_row = 0;
  if (n == 0 || (f.cache_y != nullptr && !pieces_on_screen(f.vp, pieces, n, &first_row))) {
    // Only in compact mode (pass 1 already culled these otherwise, with the same integers).
    if (pr == PieceResult::degenerate) ++f.st->degenerate;
    ++f.st->triangles_culled;
    return;
  }
  activate_pieces(f, src, y, pieces, n, clipped, eye);
}

__attribute__((noinline)) void activate(Frame& f, uint32_t g, int32_t y) {
  if (f.crowded && !f.rescan) return;  // render_crowded_row activates this row's triangles
  // Find the object (objects are few; their triangle bases are increasing).
  uint16_t o = 0;
  while (o + 1 < f.scene->object_count && f.obj[o + 1].tbase <= g) ++o;
  const Mesh& mesh = *f.scene->objects[o].mesh;
  const ObjectFrame& of = f.obj[o];
  const SourceTriangle src{o, g, &mesh.triangles[g - of.tbase]};
  const MeshTriangle& tri = *src.tri;
  if (f.cache == nullptr || f.cache[of.vbase + tri.v[0]].x_q4 == kNeedsClip ||
      f.cache[of.vbase + tri.v[1]].x_q4 == kNeedsClip || f.cache[of.vbase + tri.v[2]].x_q4 == kNeedsClip) {
    activate_clipped(f, src, y);
    return;
  }
  // Not clipped: pass 1 culled with these cached integers, so this is make_pieces' result
  // without transforming x and y again; only the depths are computed (or found in the
  // shading cache, which activate_pieces fills from unclipped triangles like this one).
  // Built whole, not assigned into default-constructed arrays: ScreenVertex zero-initialises,
  // which is a memset call per array on Cortex-M0 at -Os.
  const bool cached = f.scene->objects[o].shading != Shading::flat;  // flat stores none
  auto screen_vertex = [&](int k) -> ScreenVertex {
    const uint32_t gv = of.vbase + tri.v[k];
    const CachedVertex& c = f.cache[gv];
    const ShadeSlot* s = cached ? shade_slot(f, gv) : nullptr;
    if (s != nullptr && s->tag == shade_tag(gv)) return {c.x_q4, c.y_q4, s->z_q28};
    const Q16_16 w = Q16_16::from_raw(-eye_depth(of.xf, mesh.positions[tri.v[k]]).raw);
    return {c.x_q4, c.y_q4, depth_q28(f.vp, w)};
  };
  const ScreenVertex sv[3] = {screen_vertex(0), screen_vertex(1), screen_vertex(2)};
  // Oriented (area2 > 0): a front face has vertices 1 and 2 swapped. The weights say which
  // source vertex each piece vertex is; w_q16 is not used by the renderer.
  const bool front = signed_area2(sv[0], sv[1], sv[2]) < 0;
  const int32_t one = 1 << 30;
  const int32_t b1 = front ? 0 : one, b2 = front ? one : 0;
  const TrianglePiece p{{{sv[0], front ? sv[2] : sv[1], front ? sv[1] : sv[2]}},
                        {0, 0, 0},
                        {{one, 0, 0}, {0, b1, b2}, {0, b2, b1}}};
  activate_pieces(f, src, y, &p, 1, false, nullptr);
}

void activate_pieces(Frame& f, const SourceTriangle& src, int32_t y, const TrianglePiece* pieces,
                     int n, bool clipped, const Vec3<Q16_16>* clip_eye) {
  const uint16_t o = src.object;
  const uint32_t g = src.index;
  const SceneObject& so = f.scene->objects[o];
  const Mesh& mesh = *so.mesh;
  const ObjectFrame& of = f.obj[o];
  const MeshTriangle& tri = *src.tri;
  int need = n;
  if (f.rescan) {
    need = 0;
    for (int pi = 0; pi < n; ++pi) need += piece_on_row(pieces[pi], y) ? 1 : 0;
  }
  if (f.n_act + need > f.max_act) {  // nothing taken or counted
    f.no_room = true;  // a rescan makes room and comes back
    if (!f.rescan) {   // from the pending list: this row is rebuilt (render_crowded_row)
      f.crowded = true;
      f.count_from = g;  // the row's earlier triangles were counted
    }
    return;
  }
  Vec3<Q16_16> eye[3];
  bool have_eye = clip_eye != nullptr;
  if (have_eye)
    for (int k = 0; k < 3; ++k) eye[k] = clip_eye[k];
  auto eyes = [&]() -> const Vec3<Q16_16>* {
    if (!have_eye) {
      for (int k = 0; k < 3; ++k) eye[k] = eye_position(of.xf, mesh.positions[tri.v[k]]);
      have_eye = true;
    }
    return eye;
  };
  ++f.st->triangles_drawn;

  // Per-source-vertex shading inputs.
  const Material& mat = *so.material;
  const LightingEnv& env = f.scene->lighting;
  PixelRgb8 flat_colour;  // set (flat) before it is read, as fn (face())
  Vec3<Q2_30> fn;
  bool have_fn = false;
  auto face = [&]() {
    if (!have_fn) {
      fn = face_normal(eyes());
      have_fn = true;
    }
    return fn;
  };
  // The shading cache holds what depends on the source vertex alone: its Gouraud colour,
  // or its Phong normal in Q1.15 (unclipped only: the clipper blends the Q2.30 normals),
  // with its depth; clipped triangles read colours from it but never store (their piece
  // vertices are not the source vertices). A vertex whose normal came from the face is
  // never stored. Hits are copied out before anything is stored: two vertices of a
  // triangle may share a slot.
  ShadeSlot* slot[3] = {nullptr, nullptr, nullptr};
  bool hit[3] = {false, false, false};
  uint16_t cached[3][3];
  // Not zero-initialised (a memset call each on M0 -Os): every element is written before it
  // is read, on the paths that read it.
  uint32_t src_z[3];  // unclipped: source vertex k's depth, from the piece
  if (!clipped)
    for (int k = 0; k < 3; ++k) src_z[source_vertex(pieces[0], k)] = pieces[0].s.v[k].z_q28;
  if (mesh.normals != nullptr &&
      (so.shading == Shading::gouraud || (so.shading == Shading::phong && !clipped))) {
    for (int k = 0; k < 3; ++k) {
      slot[k] = shade_slot(f, of.vbase + tri.v[k]);
      hit[k] = slot[k] != nullptr && slot[k]->tag == shade_tag(of.vbase + tri.v[k]);
      if (hit[k])
        for (int c = 0; c < 3; ++c) cached[k][c] = slot[k]->v[c];
    }
  }
  auto store = [&](int k, uint16_t a, uint16_t b, uint16_t c) {
    if (slot[k] != nullptr && !clipped) *slot[k] = {shade_tag(of.vbase + tri.v[k]), {a, b, c}, src_z[k]};
  };
  Vec3<Q2_30> vn[3];
  if (so.shading != Shading::flat) {
    for (int k = 0; k < 3; ++k) {
      if (hit[k]) continue;
      if (mesh.normals != nullptr) {
        vn[k] = eye_normal(of.xf, mesh.normals[tri.v[k]]);
        if (vn[k].x.raw == 0 && vn[k].y.raw == 0 && vn[k].z.raw == 0) {
          ++f.st->zero_normals;
          vn[k] = face();
          slot[k] = nullptr;
        }
      } else {
        vn[k] = face();
      }
    }
  }
  uint16_t src_color[3][3];  // Gouraud: the source vertices' colours
  int16_t src_q15[3][3];     // Phong, unclipped: the source normals for set_planes
  if (so.shading == Shading::flat) {
    eyes();
    const Vec3<Q16_16> c{Q16_16::from_raw(saturate<int32_t>((int64_t{eye[0].x.raw} + eye[1].x.raw + eye[2].x.raw) / 3)),
                         Q16_16::from_raw(saturate<int32_t>((int64_t{eye[0].y.raw} + eye[1].y.raw + eye[2].y.raw) / 3)),
                         Q16_16::from_raw(saturate<int32_t>((int64_t{eye[0].z.raw} + eye[1].z.raw + eye[2].z.raw) / 3))};
    const Rgb15 s = shade(mat, env, face(), c);
    flat_colour = {to_8bit(s.r), to_8bit(s.g), to_8bit(s.b)};
  } else if (so.shading == Shading::gouraud) {
    for (int k = 0; k < 3; ++k) {
      if (hit[k]) {
        for (int c = 0; c < 3; ++c) src_color[k][c] = cached[k][c];
        continue;
      }
      const Rgb15 s = of.fast_ok ? shade_fast(of.fast, vn[k]) : shade(mat, env, vn[k], eyes()[k]);
      src_color[k][0] = s.r;
      src_color[k][1] = s.g;
      src_color[k][2] = s.b;
      store(k, s.r, s.g, s.b);
    }
  } else if (so.shading == Shading::phong && !clipped) {
    for (int k = 0; k < 3; ++k) {
      if (hit[k]) {
        for (int c = 0; c < 3; ++c) src_q15[k][c] = static_cast<int16_t>(cached[k][c]);
        continue;
      }
      src_q15[k][0] = to_q15(vn[k].x);
      src_q15[k][1] = to_q15(vn[k].y);
      src_q15[k][2] = to_q15(vn[k].z);
      store(k, static_cast<uint16_t>(src_q15[k][0]), static_cast<uint16_t>(src_q15[k][1]),
            static_cast<uint16_t>(src_q15[k][2]));
    }
  }

  for (int pi = 0; pi < n; ++pi) {
    const TrianglePiece& p = pieces[pi];
    if (f.rescan && !piece_on_row(p, y)) continue;
    ActiveTriangle& a = take_slot(f);  // built in place: every field is set below
    a.object = static_cast<uint8_t>(o);
    a.shading = static_cast<uint8_t>(so.shading);
    const TriangleEdges edges = make_edges(p.s);  // for the walks and the planes
    setup_active(a, p.s, edges, y);
    set_bounds(f, f.xorder[f.n_act - 1]);  // take_slot appended it
    a.order = g * 8u + static_cast<uint32_t>(pi);
    const bool identity = !clipped;
    int32_t attr[3][4];  // per screen vertex of the piece, Q.15 (set_planes)
    for (int k = 0; k < 3; ++k) {
      // Source weights of piece vertex k (identity unless clipped; a flipped unclipped
      // triangle has rows 1 and 2 swapped).
      const int32_t* b = p.bary_q30[k];
      const int j = source_vertex(p, k);  // the source vertex, when identity
      if (so.shading == Shading::gouraud) {
        if (identity) {  // the source colour (UQ1.15, non-negative): only the upper clamp
          for (int c = 0; c < 3; ++c) attr[k][c] = src_color[j][c] > 32768 ? 32768 : src_color[j][c];
        } else {
          for (int c = 0; c < 3; ++c) {
            int64_t sum = 0;
            for (int i = 0; i < 3; ++i) sum += int64_t{b[i]} * src_color[i][c];
            const int64_t v = shift_right_round64(sum, 30);
            attr[k][c] = static_cast<int32_t>(v < 0 ? 0 : (v > 32768 ? 32768 : v));
          }
        }
        attr[k][3] = 32768;  // the denominator's 1.0
      } else if (so.shading == Shading::phong) {
        if (identity) {
          for (int c = 0; c < 3; ++c) attr[k][c] = src_q15[j][c];
        } else {
          int64_t sum[3] = {0, 0, 0};
          for (int i = 0; i < 3; ++i) {
            sum[0] += int64_t{b[i]} * vn[i].x.raw;
            sum[1] += int64_t{b[i]} * vn[i].y.raw;
            sum[2] += int64_t{b[i]} * vn[i].z.raw;
          }
          for (int c = 0; c < 3; ++c) attr[k][c] = to_q15(Q2_30::from_raw(shift_round_sat32(sum[c], 30)));
        }
      }
    }
    if (so.shading == Shading::gouraud) {
      set_planes(a, p.s, edges, attr, 4, f.tgt.affine, a.v.gouraud);
    } else if (so.shading == Shading::phong) {
      set_planes(a, p.s, edges, attr, 3, f.tgt.affine, a.v.phong.normal);
    } else {
      a.v.flat = flat_colour;
      a.ox = a.oy = 0;
      a.d_shift = kNoDShift;
    }
  }
}

// ---- per row -------------------------------------------------------------------------------

// Inserts the slot at xorder[m] into the sorted xorder[0 .. m) by span start
// (SpanBounds::lo), after the entries with the same start: its place by binary search (a new
// entry may belong far from the end: every activation is appended), then the entries after
// it move up by one.
__attribute__((always_inline)) inline void insert_by_start(Frame& f, int m, uint8_t slot, int32_t lo) noexcept {
  int a = 0, b = m;  // the first entry with a later start is in [a, b]
  while (a < b) {
    const int mid = (a + b) >> 1;
    if (f.bounds[f.xorder[mid]].lo > lo) {
      b = mid;
    } else {
      a = mid + 1;
    }
  }
  for (int j = m; j > a; --j) f.xorder[j] = f.xorder[j - 1];
  f.xorder[a] = slot;
}

// The x order by span start for this row: advance_row kept xorder[0 .. n_sorted) sorted as it
// moved the walks, so only the entries activated since (appended) are inserted. (Sorting
// the whole list each row, S1 Gouraud spent 8 instructions a covered pixel here.) The order
// among equal starts does not matter: such spans overlap, and a cluster's winners depend
// on depth and submission order only.
// Many new entries at once (a fine mesh activates dozens a row into a list of a hundred or
// more): they are sorted among themselves in the depth line's memory (unused until the row's
// clusters), then merged into the sorted part from the back, old entries first on equal starts:
// the same order as inserting them one by one, without moving the list once per entry (on the
// 36,480-triangle sphere those moves were 2.7 M instructions a frame).
void sort_row(Frame& f) noexcept {
  const int m = f.n_sorted, n = f.n_act, k = n - m;
  constexpr int kFewNew = 4;
  if (k < kFewNew || static_cast<size_t>(k) > sizeof(int32_t) * static_cast<size_t>(f.vp.width)) {
    for (int i = m; i < n; ++i) {
      const uint8_t s = f.xorder[i];
      insert_by_start(f, i, s, f.bounds[s].lo);
    }
  } else {
    uint8_t* t = reinterpret_cast<uint8_t*>(f.depth);
    for (int i = 0; i < k; ++i) {  // stable insertion sort of the new entries by start
      const uint8_t s = f.xorder[m + i];
      const uint16_t lo = f.bounds[s].lo;
      int j = i;
      for (; j > 0 && f.bounds[t[j - 1]].lo > lo; --j) t[j] = t[j - 1];
      t[j] = s;
    }
    int a = m - 1, b = k - 1, out = n - 1;
    while (b >= 0) {
      if (a >= 0 && f.bounds[f.xorder[a]].lo > f.bounds[t[b]].lo) {
        f.xorder[out--] = f.xorder[a--];
      } else {
        f.xorder[out--] = t[b--];
      }
    }
  }
  f.n_sorted = n;
}

struct RowShader {
  Frame& f;
  int32_t y;
  uint8_t* line;
  uint32_t covered = 0, shaded = 0;
  // The span context, built once a row per object: kept in Frame across rows instead, and
  // read through the reference, it measured 1.3 instructions a pixel slower (S1 Gouraud).
  int ctx_object = -1;  // the object `ctx` was built for
  SpanContext ctx{};

  void background(int32_t x0, int32_t x1) noexcept {
    if (x1 > x0) fill_run(f.tgt.format, f.tgt.dither, f.scene->background, y, x0, x1, line);
  }
  // always_inline, as flush below: once per span; at -Os (Cortex-M0) GCC would call them.
  __attribute__((always_inline)) void span(uint8_t slot, int32_t x0, int32_t x1) noexcept {
    const ActiveTriangle& a = f.act[slot];
    covered += static_cast<uint32_t>(x1 - x0);
    // Flat runs are filled here, not through shade_span's flat case: the call and its
    // dispatch cost S1-flat about 11 instructions a covered pixel (callgrind).
    if (a.shading == static_cast<uint8_t>(Shading::flat)) {
      fill_run(f.tgt.format, f.tgt.dither, a.v.flat, y, x0, x1, line);
      shaded += static_cast<uint32_t>(x1 - x0);
      return;
    }
    if (a.object != ctx_object) {
      const SceneObject& so = f.scene->objects[a.object];
      const ObjectFrame& of = f.obj[a.object];
      // Only Phong spans read the fast shading (Gouraud lit its vertices at activation).
      const bool fast = of.fast_ok && so.shading == Shading::phong;
      ctx = make_span_context(f.tgt.format, f.tgt.dither, f.tgt.affine, &f.vp, so.material,
                              &f.scene->lighting, fast ? &of.fast : nullptr);
      ctx_object = a.object;
    }
    shaded += shade_span(ctx, a, y, x0, x1, line);
  }
  // Overlapping spans xorder[b .. e) over [cx0, cx1): per-pixel depth, then the runs.
  // The nearest wins; on equal depth the triangle submitted first. Every pixel some span
  // covers is covered, as where spans do not overlap.
  void cluster(int b, int e, int32_t cx0, int32_t cx1) noexcept {
    int32_t* d = f.depth;
    uint8_t* win = f.winner;
    // d[x] is read only once win[x] names a winner, which also wrote it.
    for (int32_t x = cx0; x < cx1; ++x) win[x] = kNoWinner;
    for (int i = b; i < e; ++i) {
      const uint8_t slot = f.xorder[i];
      const ActiveTriangle& a = f.act[slot];
      const int32_t x0 = f.bounds[slot].lo, x1 = f.bounds[slot].hi;
      if (x0 >= x1) continue;
      int32_t z = depth_at(a, x0);
      const int32_t dz = depth_step(a);
      for (int32_t x = x0; x < x1; ++x) {
        if (win[x] == kNoWinner || z > d[x] || (z == d[x] && a.order < f.act[win[x]].order)) {
          d[x] = z;
          win[x] = slot;
        }
        // Modular step: the value after the span's last pixel may leave int32 for a
        // triangle with an extreme depth slope, but it is never used.
        z = static_cast<int32_t>(static_cast<uint32_t>(z) + static_cast<uint32_t>(dz));
      }
    }
    for (int32_t x = cx0; x < cx1;) {
      const uint8_t id = win[x];
      int32_t r = x + 1;
      while (r < cx1 && win[r] == id) ++r;
      if (id == kNoWinner) {
        background(x, r);
      } else {
        span(id, x, r);
      }
      x = r;
    }
  }
};

// Visibility and shading of one row: spans in x order; a span that overlaps no other is
// shaded directly (no depth test needed), overlapping ones are resolved per pixel first.
__attribute__((noinline)) void render_row(Frame& f, int32_t y, uint8_t* line) noexcept {
  const int32_t w = f.vp.width;
  sort_row(f);
  RowShader rs{f, y, line};
  int32_t cursor = 0;                   // everything left of it is written
  int cb = -1, ce = -1;                  // the open cluster: xorder[cb .. ce)
  int32_t cx0 = 0, cx1 = 0;
  auto flush = [&]() __attribute__((always_inline)) {
    if (cb < 0) return;
    rs.background(cursor, cx0);
    if (ce - cb == 1) {
      rs.span(f.xorder[cb], cx0, cx1);
    } else {
      rs.cluster(cb, ce, cx0, cx1);
    }
    cursor = cx1;
    cb = -1;
  };
  for (int i = 0; i < f.n_act; ++i) {
    const SpanBounds b = f.bounds[f.xorder[i]];
    if (b.lo >= b.hi) continue;
    const int32_t x0 = b.lo, x1 = b.hi;
    if (cb >= 0 && x0 < cx1) {  // overlaps the open cluster
      if (x1 > cx1) cx1 = x1;
      ce = i + 1;
      continue;
    }
    flush();
    cb = i;
    ce = i + 1;
    cx0 = x0;
    cx1 = x1;
  }
  flush();
  rs.background(cursor, w);
  f.st->pixels_covered += rs.covered;
  f.st->pixels_shaded += rs.shaded;
}

// Moves the entries' walks to row next_y, frees the finished ones, and keeps the x order
// sorted by the new span starts (they change little from row to row: nearly always one
// compare against the previous entry's start, which is in a register).
void advance_row(Frame& f, int32_t next_y) noexcept {
  int m = 0;
  int32_t last_lo = 0;  // the largest start in xorder[0 .. m): xorder[m - 1]'s
  for (int i = 0; i < f.n_act; ++i) {
    const uint8_t slot = f.xorder[i];
    ActiveTriangle& a = f.act[slot];
    if (a.y_end <= next_y) {
      a.shading = kFreeSlot;
      continue;
    }
    advance_active(a);
    set_bounds(f, slot);
    const int32_t lo = f.bounds[slot].lo;
    if (m == 0 || lo >= last_lo) {  // already in place (positions m .. i are read)
      f.xorder[m++] = slot;
      last_lo = lo;
    } else {
      insert_by_start(f, m++, slot, lo);
    }
  }
  f.n_act = m;
  f.n_sorted = m;
}

// ---- rows that more entries cross than the active list holds ----------------------------

// Empties the active list (its slots serve render_crowded_row's groups).
void clear_slots(Frame& f) noexcept {
  for (int i = 0; i < f.max_act; ++i) f.act[i].shading = kFreeSlot;
  f.n_act = 0;
  f.n_sorted = 0;
  f.free_hint = 0;
}

// Can triangle `tri` of the scanned object have row y? From its cached rows when its
// vertices need no clipping (exact: the rows row_range gives); otherwise yes (first_row_of
// and the activation decide, and activation skips its pieces off the row).
__attribute__((always_inline)) inline bool may_have_row(const ObjectScan& os, const MeshTriangle& tri, int32_t y) noexcept {
  int32_t ys[3];
  for (int k = 0; k < 3; ++k) {
    if (os.cache != nullptr) {
      if (os.cache[tri.v[k]].x_q4 == kNeedsClip) return true;
      ys[k] = os.cache[tri.v[k]].y_q4;
    } else {
      if (os.cache_y[tri.v[k]] == kNeedsClip) return true;
      ys[k] = os.cache_y[tri.v[k]];
    }
  }
  const int32_t lo = ys[0] < ys[1] ? (ys[0] < ys[2] ? ys[0] : ys[2]) : (ys[1] < ys[2] ? ys[1] : ys[2]);
  const int32_t hi = ys[0] > ys[1] ? (ys[0] > ys[2] ? ys[0] : ys[2]) : (ys[1] > ys[2] ? ys[1] : ys[2]);
  int32_t y0 = 0, y1 = 0;
  centres_in(lo, hi, &y0, &y1);
  return y0 <= y && y < y1;
}

// scan_triangles for one row: fn(global index, first row) for the triangles that survive
// culling and may have row y, in submission order, counting into f.uncounted. The cached
// rows reject most triangles before first_row_of's culling.
template <class Fn>
void scan_row(Frame& f, int32_t y, Fn fn) {
  for (uint16_t o = 0; o < f.scene->object_count; ++o) {
    const ObjectFrame& of = f.obj[o];
    const ObjectScan os{&f.scene->objects[o], &of, f.cache != nullptr ? f.cache + of.vbase : nullptr,
                        f.cache_y != nullptr ? f.cache_y + of.vbase : nullptr};
    const Mesh& mesh = *os.so->mesh;
    for (uint32_t t = 0; t < mesh.triangle_count; ++t) {
      if (!indices_ok(mesh, mesh.triangles[t]) || !may_have_row(os, mesh.triangles[t], y)) continue;
      int32_t fr = 0;
      if (first_row_of(f, os, t, f.uncounted, &fr) && fr <= y) fn(of.tbase + t, fr);
    }
  }
}

// Activates, at row y, every piece that has row y, in submission order: a scan of the
// triangle list. When the next triangle does not fit, group() is called (it must empty the
// list) and the triangle activated again. Stats are counted once per triangle (count: at its
// first row, from f.count_from on); the others go to f.uncounted.
template <class Group>
void activate_row(Frame& f, int32_t y, bool count, Group group) {
  f.rescan = true;
  RenderStats* const real = f.st;
  scan_row(f, y, [&](uint32_t g, int32_t fr) {
    f.st = count && fr == y && g >= f.count_from ? real : &f.uncounted;
    for (;;) {
      f.no_room = false;
      activate(f, g, y);
      if (!f.no_room) break;
      group();  // max_active >= kMaxPieces: an empty list takes any triangle
    }
  });
  f.st = real;
  f.rescan = false;
}

// The winner line's values while a crowded row is resolved (render_crowded_row).
constexpr uint8_t kCovered = 0;  // some entry covers the pixel; depth[x] is the nearest
constexpr uint8_t kClaimed = 1;  // its winner has been shaded

// Calls pixel(slot, x, z) for each pixel x of each listed entry's span, entry by entry in
// list order, z its depth there (stepped as cluster() steps it), then done(slot, x1).
template <class Pixel, class Done>
void each_span_pixel(Frame& f, Pixel pixel, Done done) noexcept {
  for (int i = 0; i < f.n_act; ++i) {
    const uint8_t slot = f.xorder[i];
    const int32_t x0 = f.bounds[slot].lo, x1 = f.bounds[slot].hi;
    if (x0 >= x1) continue;
    const ActiveTriangle& a = f.act[slot];
    int32_t z = depth_at(a, x0);
    const int32_t dz = depth_step(a);
    for (int32_t x = x0; x < x1; ++x) {
      pixel(slot, x, z);
      z = static_cast<int32_t>(static_cast<uint32_t>(z) + static_cast<uint32_t>(dz));  // as cluster()
    }
    done(slot, x1);
  }
}

// Depth of the listed entries into the depth line: the nearest so far (the first on equal
// depth: entries come in submission order).
void group_depth(Frame& f) noexcept {
  int32_t* d = f.depth;
  uint8_t* win = f.winner;
  each_span_pixel(
      f,
      [&](uint8_t, int32_t x, int32_t z) {
        if (win[x] == kNoWinner || z > d[x]) {
          d[x] = z;
          win[x] = kCovered;
        }
      },
      [](uint8_t, int32_t) {});
}

// Shades the pixels the listed entries won: an entry wins an unclaimed pixel where its depth
// is the line's (the first such in submission order, as cluster()'s tie rule); each run of
// won pixels is one span, the same runs as cluster() makes.
void group_shade(Frame& f, RowShader& rs) noexcept {
  const int32_t* d = f.depth;
  uint8_t* win = f.winner;
  int32_t run = -1;  // start of the open run of won pixels
  each_span_pixel(
      f,
      [&](uint8_t slot, int32_t x, int32_t z) {
        if (win[x] == kCovered && z == d[x]) {
          win[x] = kClaimed;
          if (run < 0) run = x;
        } else if (run >= 0) {
          rs.span(slot, run, x);
          run = -1;
        }
      },
      [&](uint8_t slot, int32_t x1) {
        if (run >= 0) rs.span(slot, run, x1);
        run = -1;
      });
}

// A row with more entries than the active list holds (or the first row after such a
// row): its entries are activated from a scan of the triangle list, in groups that fit the
// list. If they fit in one, that is the active list again: returns false, and the caller
// renders the row as usual (render_row, advance_row; not called here, so that render()
// keeps advance_row inlined). Otherwise the groups' depths are resolved in the depth line, then a second scan shades
// each pixel once, from the group of its winner. Slower (two scans of the triangle list
// per such row), never different: the same winners, runs and spans as render_row.
__attribute__((noinline)) bool render_crowded_row(Frame& f, int32_t y, uint8_t* line) noexcept {
  clear_slots(f);
  uint32_t entries = 0;
  bool grouped = false;
  activate_row(f, y, true, [&]() {
    if (!grouped)
      for (int32_t x = 0; x < f.vp.width; ++x) f.winner[x] = kNoWinner;
    grouped = true;
    entries += static_cast<uint32_t>(f.n_act);
    group_depth(f);
    clear_slots(f);
  });
  entries += static_cast<uint32_t>(f.n_act);
  if (entries > f.st->active_peak) f.st->active_peak = entries;
  f.count_from = 0;
  if (!grouped) {  // they fit: the list holds every entry of the row again
    f.crowded = false;
    return false;
  }
  group_depth(f);
  clear_slots(f);
  RowShader rs{f, y, line};
  activate_row(f, y, false, [&]() {
    group_shade(f, rs);
    clear_slots(f);
  });
  group_shade(f, rs);
  clear_slots(f);
  for (int32_t x = 0; x < f.vp.width;) {
    int32_t r = x + 1;
    const bool covered = f.winner[x] != kNoWinner;
    while (r < f.vp.width && (f.winner[r] != kNoWinner) == covered) ++r;
    if (!covered) rs.background(x, r);
    x = r;
  }
  f.st->pixels_covered += rs.covered;
  f.st->pixels_shaded += rs.shaded;
  return true;
}

// The first row of this renderer's after a jump over other renderers' rows (band_split.hpp):
// the entries crossing row y are the pending triangles that begin above it, activated at y
// without counting (their first rows count where they are rendered). False when the pending
// list does not reach back to row 0 or they do not fit: render_crowded_row rebuilds the row
// from the triangle list instead.
bool resume_row(Frame& f, int32_t y) noexcept {
  if (f.band_begin != 0 || y == 0 || y > f.band_end) return false;
  clear_slots(f);
  RenderStats* const real = f.st;
  f.st = &f.uncounted;
  f.rescan = true;  // pieces off the row take no slot
  f.no_room = false;
  for (uint32_t i = 0; i < f.row_end[y - 1] && !f.no_room; ++i) {
    const uint32_t g = f.pending[i];
    uint16_t o = 0;
    while (o + 1 < f.scene->object_count && f.obj[o + 1].tbase <= g) ++o;
    const ObjectFrame& of = f.obj[o];
    const ObjectScan os{&f.scene->objects[o], &of, f.cache != nullptr ? f.cache + of.vbase : nullptr,
                        f.cache_y != nullptr ? f.cache_y + of.vbase : nullptr};
    if (may_have_row(os, os.so->mesh->triangles[g - of.tbase], y)) activate(f, g, y);  // most ended above
  }
  f.rescan = false;
  f.st = real;
  return !f.no_room;
}

// Records why a frame cannot be rendered; returns false for the caller to return.
bool refuse(RenderStats& st, FrameLimit why, uint32_t value = 0, uint32_t needed = 0) noexcept {
  st.frame_refused = true;
  st.failed_limit = why;
  st.limit_value = value;
  st.needed = needed;
  return false;
}

// Is the scene renderable on the target (within the limits, if given)? If not, the stats say
// why (refuse).
bool scene_valid(const Scene& s, const RenderTarget& t, const RendererLimits* l, RenderStats& st) noexcept {
  if (t.width == 0 || t.height == 0 || t.band_lines == 0 || !band_set_valid(t.bands)) return refuse(st, FrameLimit::target);
  if (static_cast<int>(t.format) >= kPixelFormatCount) return refuse(st, FrameLimit::target);  // not a PixelFormat
  if (!pixel_format_compiled_in(t.format))
    return refuse(st, FrameLimit::format_compiled_out, 0, static_cast<uint32_t>(t.format));
  if (kMaxLights < 8 && s.lighting.light_count > kMaxLights)  // the full build clamps
    return refuse(st, FrameLimit::max_lights, kMaxLights, s.lighting.light_count);
  if (s.object_count > 0 && s.objects == nullptr) return refuse(st, FrameLimit::scene);
  if (l != nullptr) {
    if (t.width > l->max_width) return refuse(st, FrameLimit::max_width, l->max_width, t.width);
    if (t.height > l->max_height) return refuse(st, FrameLimit::max_height, l->max_height, t.height);
    if (t.band_lines > l->max_band_lines)
      return refuse(st, FrameLimit::max_band_lines, l->max_band_lines, t.band_lines);
    if (s.object_count > l->max_objects)
      return refuse(st, FrameLimit::max_objects, l->max_objects, s.object_count);
    const uint32_t bytes = (bits_per_pixel(t.format) + 7u) / 8u;
    if (bytes > l->max_bytes_per_pixel)
      return refuse(st, FrameLimit::max_bytes_per_pixel, l->max_bytes_per_pixel, bytes);
  }
  uint32_t verts = 0, tris = 0;
  for (uint16_t o = 0; o < s.object_count; ++o) {
    const SceneObject& so = s.objects[o];
    if (so.mesh == nullptr || so.material == nullptr) return refuse(st, FrameLimit::scene);
    if (!shading_compiled_in(so.shading))
      return refuse(st, FrameLimit::shading_compiled_out, 0, static_cast<uint32_t>(so.shading));
    if (so.mesh->vertex_count > 0 && so.mesh->positions == nullptr) return refuse(st, FrameLimit::scene);
    if (so.mesh->triangle_count > 0 && so.mesh->triangles == nullptr) return refuse(st, FrameLimit::scene);
    if (so.mesh->triangle_count > kMaxTotalTriangles) return refuse(st, FrameLimit::scene);
    verts += so.mesh->vertex_count;
    tris += so.mesh->triangle_count;
    if (tris > kMaxTotalTriangles) return refuse(st, FrameLimit::max_triangles, kMaxTotalTriangles, tris);
  }
  if (l != nullptr && verts > l->max_vertices) return refuse(st, FrameLimit::max_vertices, l->max_vertices, verts);
  if (l != nullptr && tris > l->max_triangles) return refuse(st, FrameLimit::max_triangles, l->max_triangles, tris);
  return true;
}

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
  if (has_world_lights(scene.lighting)) return render_with_eye_lights(*this, scene, target, sink, stats);
  RenderStats local;
  RenderStats& st = stats != nullptr ? *stats : local;
  st = RenderStats{};
  Frame f{};
  f.scene = &scene;
  f.tgt = target;
  f.st = &st;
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
  const VertexShare* share = target.vertices;  // band_split.hpp: a screen cache shared by renderers
  uint8_t* cache = share != nullptr ? static_cast<uint8_t*>(share->cache) : base + lay.cache;
  f.cache = limits_.compact_cache ? nullptr : reinterpret_cast<CachedVertex*>(cache);
  f.cache_y = limits_.compact_cache ? reinterpret_cast<int16_t*>(cache) : nullptr;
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
    vbase += so.mesh->vertex_count;
    tbase += so.mesh->triangle_count;
  }
  uint32_t lo = 0, hi = vbase;
  if (share != nullptr) {
    if (!vertex_share_valid(*share, vbase, limits_.compact_cache)) return refuse(st, FrameLimit::target);
    vertex_share_part(*share, vbase, &lo, &hi);
  }
  for (uint16_t o = 0; o < scene.object_count; ++o) project_object(f, o, lo, hi);
  if (share != nullptr && share->sync != nullptr && !share->sync(share->ctx, share->index))
    return refuse(st, FrameLimit::sink);
  collect_band(f, 0, 0);

  if (!sink.begin_frame(info)) return sink_abort(sink, st);
  const int32_t band = target.band_lines;
  int32_t band_start = 0;
  uint8_t* out = f.band;  // the band being rendered (band_buffer)
  BandCursor bands(target.bands, target.band_lines);  // band_split.hpp: rows not in the set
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
    if (bands.mine() && y == band_start && !band_buffer(sink, f, band_start, band, &out)) return false;
    uint8_t* line = (bands.mine() ? out : f.band) + static_cast<size_t>(y - band_start) * f.stride;
    if (!bands.skip() && (!f.crowded || !render_crowded_row(f, y, line))) {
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

bool geometry_pass(const Scene& scene, const RenderTarget& target, GeometryCallback cb, void* ctx,
                   RenderStats* stats) noexcept {
  RenderStats local;
  RenderStats& st = stats != nullptr ? *stats : local;
  st = RenderStats{};
  Viewport vp;
  if (!scene_valid(scene, target, nullptr, st)) return false;
  if (!make_viewport(scene.camera, target.width, target.height, &vp)) return refuse(st, FrameLimit::camera);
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
          for (int j = 0; j < 3; ++j) gt.bary_q30[k][j] = pieces[i].bary_q30[k][j];
        }
        cb(ctx, gt);
      }
    }
  }
  return true;
}

}  // namespace fixel
