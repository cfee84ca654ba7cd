// Band sets: which bands of a frame one renderer draws, so that two renderers (one per core,
// each with its own arena) share a frame. Owns: BandSet and BandCursor.
//
// A frame is cut into bands of RenderTarget::band_lines rows (the last may be shorter),
// numbered 0, 1, 2, ... from the top. BandSet{index, count, run} takes runs of `run`
// consecutive bands in turn: band k is this renderer's when (k / run) % count == index.
// {0, 1, 1} (the default) is every band.
//
// What a renderer with a band set still does for rows that are not its own:
//  - the vertex pass and the triangle lists (per frame, as ever);
//  - a stretch of other rows shorter than kSkipRows is walked: triangles are activated and
//    their edges advanced, only visibility and shading are skipped (run 1, fine interleaving:
//    the best balance of the work between two cores, but each core walks all the geometry);
//  - a longer stretch is jumped over: nothing is activated or walked there, and the active list
//    is rebuilt from a scan of the triangle list where the renderer's rows begin again (the
//    path of crowded rows). Large runs (a top and a bottom half) thus split the triangle setup
//    and the edge walks as well, which is where most of a flat or Gouraud frame goes.
// Either way the frame is the same, bit for bit, and the sink receives only the renderer's
// bands (in increasing y; FrameInfo::bands says which). Per-triangle stats (triangles_drawn,
// zero_normals, pixels) count at the renderer that owns the triangle's first row or the pixel;
// combine_band_stats (band_merge.hpp) adds them up. band_merge.hpp merges two renderers' bands.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace fixel {

struct BandSet {
  uint16_t index = 0;  // this renderer's turn, < count
  uint16_t count = 1;  // renderers taking turns
  uint16_t run = 1;    // consecutive bands per turn, >= 1
};

constexpr bool band_set_valid(BandSet s) noexcept { return s.count >= 1 && s.index < s.count && s.run >= 1; }
constexpr bool band_sets_equal(BandSet a, BandSet b) noexcept {
  return a.index == b.index && a.count == b.count && a.run == b.run;
}

// A stretch of at least this many rows of other renderers is jumped over, not walked.
constexpr uint32_t kSkipRows = 16;

// Walks the bands of a frame in order: mine() is whether the current band is in the set,
// skip() whether its rows are jumped over (not mine, in a stretch of >= kSkipRows others),
// next() moves to the following band. Counts instead of dividing (no divide on Cortex-M0).
class BandCursor {
 public:
  constexpr BandCursor(BandSet s, uint32_t band_lines) noexcept
      : set_(s), turn_(0), in_run_(0),
        skip_(uint32_t{s.count - 1u} * s.run * band_lines >= kSkipRows) {}
  constexpr bool mine() const noexcept { return turn_ == set_.index; }
  constexpr bool skip() const noexcept { return skip_ && !mine(); }
  void next() noexcept {
    if (++in_run_ < set_.run) return;
    in_run_ = 0;
    turn_ = static_cast<uint16_t>(turn_ + 1u == set_.count ? 0u : turn_ + 1u);
  }

 private:
  BandSet set_;
  uint16_t turn_;    // whose turn the current band is
  uint16_t in_run_;  // the current band's place in its run
  bool skip_;
};

// The vertex pass shared between renderers: each projects its part of the scene's vertices
// (vertex i of the whole scene, objects in order, is in part i / ceil(n / count)) into one
// screen cache that all of them read, and calls sync() between its part and the rest of the
// frame. sync must return once every part is written and visible to this core (a barrier:
// band_merge.hpp has the two-core one), or false to give the frame up (it is then refused,
// FrameLimit::sink, nothing sent). A null sync: the caller has filled the other parts already.
// Without a share every renderer projects every vertex into its own arena (the default); with
// one, the vertex pass is split as well (on S1 it is a sixth of a flat frame).
struct VertexShare {
  void* cache = nullptr;  // vertex_share_bytes(...) bytes, 4-byte aligned, that every core reaches
  size_t bytes = 0;
  uint16_t index = 0;  // this renderer's part, < count
  uint16_t count = 1;
  bool (*sync)(void* ctx, uint16_t index) = nullptr;
  void* ctx = nullptr;
};

// Bytes of the shared screen cache for `vertices` vertices (the scene's total): 4 a vertex,
// 2 with RendererLimits::compact_cache (the renderer's own cache, renderer.hpp).
constexpr size_t vertex_share_bytes(uint32_t vertices, bool compact_cache) noexcept {
  return size_t{vertices} * (compact_cache ? 2u : 4u);
}

// The part [*lo, *hi) of n vertices that share s projects (32-bit: one division a frame).
inline void vertex_share_part(const VertexShare& s, uint32_t n, uint32_t* lo, uint32_t* hi) noexcept {
  const uint32_t chunk = (n + s.count - 1u) / s.count;
  *lo = chunk * s.index < n ? chunk * s.index : n;
  *hi = n - *lo > chunk ? *lo + chunk : n;
}

// Can a renderer use share s for n vertices?
inline bool vertex_share_valid(const VertexShare& s, uint32_t n, bool compact_cache) noexcept {
  return s.cache != nullptr && (reinterpret_cast<uintptr_t>(s.cache) & 3u) == 0 && s.count >= 1 &&
         s.index < s.count && s.bytes >= vertex_share_bytes(n, compact_cache);
}

}  // namespace fixel
