// Triangle set-up (activation): a pending triangle into active-list slots, its edge walks,
// its depth, the vertex lighting (Gouraud colours, Phong normals) through the shading cache,
// and its shading planes.
// Part of the renderer's one translation unit (render/frame_loop.cpp includes it):
// internal linkage, so that the compiler inlines across the jobs as in one file.
#pragma once

#include "frame.hpp"
#include "pieces.hpp"
#include "fixel/lighting.hpp"

namespace fixel {
namespace {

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

// What the shading cache holds for a source triangle's vertices, looked up once (by activate
// for an unclipped triangle, which also takes its depths from it, else by activate_clipped):
// per source vertex its slot (null: none) and whether the slot holds that vertex. Only
// Gouraud and unclipped Phong read or store slots. Unclipped, `z` are the source vertices'
// depths (UQ4.28 raw) and `swapped` says that piece vertices 1 and 2 are source vertices
// 2 and 1 (a front face, make_pieces' orientation).
struct SourceShade {
  ShadeSlot* slot[3];
  bool hit[3];
  bool swapped;
  uint32_t z[3];
};

// The source vertex of vertex k of the unclipped piece.
inline int source_of(const SourceShade& ss, int k) noexcept { return ss.swapped && k != 0 ? 3 - k : k; }

// Inlined where the build optimises for speed (a call cost the flat sphere 45 instructions a
// triangle, callgrind); at -Os (Cortex-M0) its two callers share one copy.
#if defined(__OPTIMIZE_SIZE__)
#define FIXEL_FIND_SHADE_INLINE __attribute__((noinline))
#else
#define FIXEL_FIND_SHADE_INLINE __attribute__((always_inline))
#endif
FIXEL_FIND_SHADE_INLINE inline void find_shade(const Frame& f, const SceneObject& so, const ObjectFrame& of,
                                               const MeshTriangle& tri, bool clipped, SourceShade& ss) noexcept {
  const bool use = so.mesh->normals != nullptr &&
                   (so.shading == Shading::gouraud || (so.shading == Shading::phong && !clipped));
  for (int k = 0; k < 3; ++k) {
    const uint32_t gv = of.vbase + tri.v[k];
    ShadeSlot* const s = use ? shade_slot(f, gv) : nullptr;
    ss.slot[k] = s;
    ss.hit[k] = s != nullptr && s->tag == shade_tag(gv);
  }
}

__attribute__((noinline)) void activate_pieces(Frame& f, const SourceTriangle& src, int32_t y,
                                               const TrianglePiece* pieces, int n, bool clipped,
                                               const Vec3<Q16_16>* clip_eye, SourceShade& ss);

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
  SourceShade ss;
  find_shade(f, so, of, *src.tri, clipped, ss);
  // Read when not clipped (compact mode): the one piece is make_pieces' oriented source
  // triangle, with a front face's vertices 1 and 2 swapped.
  ss.swapped = !flipped;
  for (int k = 0; k < 3; ++k) ss.z[k] = pieces[0].s.v[source_of(ss, k)].z.raw;
  activate_pieces(f, src, y, pieces, n, clipped, eye, ss);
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
  if (!config::kXyCache || f.cache == nullptr || f.cache[of.vbase + tri.v[0]].x_q4 == kNeedsClip ||
      f.cache[of.vbase + tri.v[1]].x_q4 == kNeedsClip || f.cache[of.vbase + tri.v[2]].x_q4 == kNeedsClip) {
    activate_clipped(f, src, y);
    return;
  }
  // Not clipped: pass 1 culled with these cached integers, so this is make_pieces' result
  // without transforming x and y again; only the depths are computed (or found in the
  // shading cache, which activate_pieces fills from unclipped triangles like this one).
  // Built whole, not assigned into default-constructed arrays: ScreenVertex zero-initialises,
  // which is a memset call per array on Cortex-M0 at -Os.
  SourceShade ss;
  find_shade(f, f.scene->objects[o], of, tri, false, ss);
  auto screen_vertex = [&](int k) -> ScreenVertex {
    const CachedVertex& c = f.cache[of.vbase + tri.v[k]];
    if (ss.hit[k]) return {c.x_q4, c.y_q4, {ss.slot[k]->z.raw}};
    const Q16_16 w = Q16_16::from_raw(-eye_depth(of.xf, mesh.positions[tri.v[k]]).raw);
    return {c.x_q4, c.y_q4, {depth_q28(f.vp, w).raw}};
  };
  const ScreenVertex sv[3] = {screen_vertex(0), screen_vertex(1), screen_vertex(2)};
  for (int k = 0; k < 3; ++k) ss.z[k] = sv[k].z.raw;
  // Oriented (area2 > 0): a front face has vertices 1 and 2 swapped. The weights say which
  // source vertex each piece vertex is; w_q16 is not used by the renderer.
  const bool front = signed_area2(sv[0], sv[1], sv[2]) < 0;
  ss.swapped = front;
  const int32_t one = 1 << 30;
  const int32_t b1 = front ? 0 : one, b2 = front ? one : 0;
  const TrianglePiece p{{{sv[0], front ? sv[2] : sv[1], front ? sv[1] : sv[2]}},
                        {0, 0, 0},
                        {{{one}, {0}, {0}}, {{0}, {b1}, {b2}}, {{0}, {b2}, {b1}}}};  // Q2.30 raw
  activate_pieces(f, src, y, &p, 1, false, nullptr, ss);
}

void activate_pieces(Frame& f, const SourceTriangle& src, int32_t y, const TrianglePiece* pieces,
                     int n, bool clipped, const Vec3<Q16_16>* clip_eye, SourceShade& ss) {
  const uint16_t o = src.object;
  const uint32_t g = src.index;
  const SceneObject& so = f.scene->objects[o];
  // A local: the entry's stores below could alias the scene's, which the compiler would reload.
  const Shading shading = so.shading;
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
  // Not zero-initialised (a memset call each on M0 -Os): every element is written before it
  // is read, on the paths that read it.
  ShadeSlot** slot = ss.slot;
  const bool* hit = ss.hit;
  uint16_t cached[3][3];
  for (int k = 0; k < 3; ++k)
    if (hit[k])
      for (int c = 0; c < 3; ++c) cached[k][c] = slot[k]->v[c];
  auto store = [&](int k, uint16_t a, uint16_t b, uint16_t c) {
    if (slot[k] != nullptr && !clipped) *slot[k] = {shade_tag(of.vbase + tri.v[k]), {a, b, c}, UQ4_28::from_raw(ss.z[k])};
  };
  Vec3<Q2_30> vn[3];
  if (shading != Shading::flat) {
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
  if (config::kShadingFlat && shading == Shading::flat) {
    eyes();
    const Vec3<Q16_16> c{Q16_16::from_raw(saturate<int32_t>((int64_t{eye[0].x.raw} + eye[1].x.raw + eye[2].x.raw) / 3)),
                         Q16_16::from_raw(saturate<int32_t>((int64_t{eye[0].y.raw} + eye[1].y.raw + eye[2].y.raw) / 3)),
                         Q16_16::from_raw(saturate<int32_t>((int64_t{eye[0].z.raw} + eye[1].z.raw + eye[2].z.raw) / 3))};
    const Rgb15 s = shade(mat, env, face(), c);
    flat_colour = {to_8bit(s.r), to_8bit(s.g), to_8bit(s.b)};
  } else if (shading == Shading::gouraud) {
    for (int k = 0; k < 3; ++k) {
      if (hit[k]) {
        for (int c = 0; c < 3; ++c) src_color[k][c] = cached[k][c];
        continue;
      }
      // Without FIXEL_CONFIG_GENERAL_LIGHTING every object is fast (render refuses the rest).
      const Rgb15 s = of.fast_ok || !config::kGeneralLighting ? shade_fast(of.fast, vn[k])
                                                               : shade(mat, env, vn[k], eyes()[k]);
      src_color[k][0] = s.r;
      src_color[k][1] = s.g;
      src_color[k][2] = s.b;
      store(k, s.r, s.g, s.b);
    }
  } else if (shading == Shading::phong && !clipped) {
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
    a.shading = static_cast<uint8_t>(shading);
    const TriangleEdges edges = make_edges(p.s);  // for the walks and the planes
    setup_active(a, p.s, edges, y);
    set_bounds(f, f.xorder[f.n_act - 1]);  // take_slot appended it
    a.order = g * 8u + static_cast<uint32_t>(pi);
    const bool identity = !clipped;
    int32_t attr[3][4];  // per screen vertex of the piece, Q.15 (set_planes)
    for (int k = 0; k < 3; ++k) {
      // Source weights of piece vertex k (identity unless clipped; a flipped unclipped
      // triangle has rows 1 and 2 swapped).
      const Q2_30* b = p.bary[k];
      const int j = source_of(ss, k);  // the source vertex, when identity
      if (shading == Shading::gouraud) {
        if (identity) {  // the source colour (UQ1.15, non-negative): only the upper clamp
          for (int c = 0; c < 3; ++c) attr[k][c] = src_color[j][c] > 32768 ? 32768 : src_color[j][c];
        } else {
          for (int c = 0; c < 3; ++c) {
            int64_t sum = 0;
            for (int i = 0; i < 3; ++i) sum += int64_t{b[i].raw} * src_color[i][c];
            const int64_t v = shift_right_round64(sum, 30);
            attr[k][c] = static_cast<int32_t>(v < 0 ? 0 : (v > 32768 ? 32768 : v));
          }
        }
        attr[k][3] = 32768;  // the denominator's 1.0
      } else if (shading == Shading::phong) {
        if (identity) {
          for (int c = 0; c < 3; ++c) attr[k][c] = src_q15[j][c];
        } else {
          int64_t sum[3] = {0, 0, 0};
          for (int i = 0; i < 3; ++i) {
            sum[0] += int64_t{b[i].raw} * vn[i].x.raw;
            sum[1] += int64_t{b[i].raw} * vn[i].y.raw;
            sum[2] += int64_t{b[i].raw} * vn[i].z.raw;
          }
          for (int c = 0; c < 3; ++c) attr[k][c] = to_q15(Q2_30::from_raw(shift_round_sat32(sum[c], 30)));
        }
      }
    }
    if (shading == Shading::gouraud) {
      set_planes(a, p.s, edges, attr, 4, f.tgt.affine, a.v.gouraud);
    } else if (shading == Shading::phong) {
      set_planes(a, p.s, edges, attr, 3, f.tgt.affine, a.v.phong.normal);
    } else {
      a.v.flat = flat_colour;
      a.ox = a.oy = 0;
      a.d_shift = kNoDShift;
    }
  }
}

}  // namespace
}  // namespace fixel
