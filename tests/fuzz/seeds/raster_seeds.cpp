// Seeds for the raster target (targets/raster.cpp): small scenes written in exactly the
// order that target reads its input. Change both together; test_fuzz_replay checks that
// corpus/raster/ holds what this file writes.
#include <array>
#include <cmath>

#include "seed_writer.hpp"
#include "seeds.hpp"

namespace fixel::fuzz {
namespace {

using V3 = std::array<int, 3>;
const std::vector<V3> kCubeV = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const std::vector<V3> kCubeT = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                {3, 6, 2}, {3, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};

struct Obj {
  unsigned material, shading;  // shading: 0 flat, 1 Gouraud, 2 Phong
  bool cull;
  double z;
};

struct Scene {
  unsigned w = 32, h = 32, fmt = 0;
  bool dither = false, affine = false;
  unsigned band = 1, max_band = 1, active = 48;
  double extent = 1.0, size = 0.5;
  bool normals = true;
  std::vector<Obj> objects = {{0, 2, true, -3.0}};
  unsigned lights = 1;
  bool local = false;
  unsigned n = 32;
  bool table = true, nan_vertex = false;
  bool has_view_z = false;
  double view_z = 0;
};

std::vector<std::uint8_t> write(const Scene& s) {
  SeedWriter o;
  o.range(1, 48, s.w);
  o.range(1, 48, s.h);
  o.u8(0);  // "odd" byte: an ordinary target
  o.u8(s.fmt);
  o.flag(s.dither);
  o.flag(s.affine);
  o.range(0, 4, s.band);
  o.range(1, 4, s.max_band);
  o.range(0, 300, s.active);
  o.u8(0);  // the renderer's max_width stays the target's
  o.range(0, 40, static_cast<std::uint32_t>(kCubeV.size()));
  o.range(0, 80, static_cast<std::uint32_t>(kCubeT.size()));
  o.flag(s.extent == 8.0);
  for (size_t i = 0; i < kCubeV.size(); ++i) {
    if (s.nan_vertex && i == 0) {
      o.special(0);  // NaN
      o.special(1);  // +inf
      o.special(3);  // 1e300
    } else {
      const V3& v = kCubeV[i];
      o.num3({v[0] * s.size, v[1] * s.size, v[2] * s.size}, s.extent);
    }
  }
  o.flag(s.normals);
  if (s.normals) {
    for (const V3& v : kCubeV) {
      double l = std::pow(static_cast<double>(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 0.5);
      if (l == 0) l = 1;
      o.num3({0.99 * v[0] / l, 0.99 * v[1] / l, 0.99 * v[2] / l}, 0.7);
    }
  }
  o.flag(false);  // 8-bit indices
  for (const V3& t : kCubeT)
    for (int i : t) o.u8(static_cast<unsigned>(i));
  for (int m = 0; m < 2; ++m) {  // two materials
    o.num3({0.1, 0.05, 0.02}, 1);
    o.num3({0.7, 0.35, 0.14}, 1);
    o.num3({0.5, 0.5, 0.5}, 1);
    o.num3({0, 0, 0}, 1);
    o.flag(false);
    o.range(1u << 16, 2000u << 16, s.n << 16);
    o.flag(m == 1);
    o.flag(s.table);
  }
  o.range(1, 3, static_cast<std::uint32_t>(s.objects.size()));
  for (const Obj& ob : s.objects) {
    o.u8(ob.material);
    o.u8(ob.shading);
    o.flag(ob.cull);
    o.flag(false);
    o.num(ob.z, 4);
  }
  o.flag(false);  // standard view
  o.flag(false);
  o.flag(s.has_view_z);
  if (s.has_view_z) o.num(s.view_z, 0.5);
  o.flag(false);
  o.num3({0.1, 0.1, 0.1}, 0.2);
  o.flag(s.local);
  o.u8(s.lights);
  for (unsigned i = 0; i < 8; ++i) {
    o.u8(i % 3);
    o.num3({1, 1, 1}, 1);
    o.num3({0.57735, 0.57735, 0.57735}, 1);
    o.num3({1.0, 2.0, 2.0}, 4);
    o.num(1, 1);
    o.num(0, 1);
    o.num(0.05, 1);
    o.num(0.8, 1);
    o.u32(4u << 16);
  }
  return o.data();
}

template <typename F>
Scene with(F f) {
  Scene s;
  f(s);
  return s;
}

}  // namespace

Seeds raster_seeds() {
  return {
      {"cube-phong-rgb565.bin", write(Scene{})},
      {"cube-gouraud-grey4-dither.bin", write(with([](Scene& s) {
         s.fmt = 7, s.dither = true, s.objects = {{0, 1, true, -3.0}};
       }))},
      {"cube-flat-mono1-band3.bin", write(with([](Scene& s) {
         s.fmt = 8, s.band = 3, s.max_band = 4, s.objects = {{1, 0, false, -3.0}};
       }))},
      {"three-objects-8-lights-local.bin", write(with([](Scene& s) {
         s.fmt = 5, s.lights = 8, s.local = true;
         s.objects = {{0, 2, true, -3.0}, {1, 1, false, -2.5}, {0, 0, true, -4.0}};
       }))},
      {"near-crossing.bin", write(with([](Scene& s) {
         s.objects = {{0, 2, false, 2.7}}, s.has_view_z = true, s.view_z = 0.1;
       }))},
      {"nan-vertex.bin", write(with([](Scene& s) { s.nan_vertex = true; }))},
      {"huge-extent-affine.bin", write(with([](Scene& s) {
         s.extent = 8.0, s.size = 7.9, s.affine = true, s.fmt = 6;
       }))},
      {"one-active-slot.bin", write(with([](Scene& s) { s.active = 1, s.fmt = 4; }))},
      {"wide-line.bin", write(with([](Scene& s) { s.w = 48, s.h = 1, s.fmt = 1; }))},
  };
}

}  // namespace fixel::fuzz
