// The reference rasterizer (double precision, full frame; host only).
// Owns: the fill rule and visibility of the double reference, kept independent
// of the core's code but identical to the core's documented rules, so that
// coverage matches by construction and compare measures arithmetic alone:
//  - vertices snapped to a grid of 2^-subpixel_bits pixel;
//  - pixel centres at (x + 0.5, y + 0.5), y down, top-left rule, exact integer
//    edge functions;
//  - a pixel is covered by the nearest triangle (smallest eye depth w); an
//    exact tie goes to the triangle submitted first;
//  - attributes interpolated perspective-correctly from the snapped positions.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace fixel::ref {

struct ScreenVertex {
  std::int64_t x = 0, y = 0;  // snapped screen position, in 2^-subpixel_bits pixel
  double inv_w = 1;           // 1 / w_clip (w_clip = eye-space depth, > 0)
};

struct ScreenTriangle {
  std::array<ScreenVertex, 3> v;
  std::int32_t source = 0;  // caller's id (object and face), handed back with each fragment
};

// The winner at one pixel: its triangle (index into the input list, -1 = none)
// and the perspective-correct barycentric weights of its three vertices.
struct Fragment {
  std::int32_t tri = -1;
  std::array<double, 3> weight{0, 0, 0};
};

// Signed doubled area of a snapped triangle, (b - a) x (c - a) with y down:
// positive when a -> b -> c turns clockwise as seen on screen. Front faces
// (counter-clockwise, OpenGL's convention) give a negative value; zero-area
// triangles cover nothing.
std::int64_t signed_area2(const ScreenTriangle& t);

// Rasterizes every triangle (either orientation) into a width x height frame
// and resolves visibility; returns one Fragment per pixel, row-major.
std::vector<Fragment> rasterize(const std::vector<ScreenTriangle>& tris, int width, int height,
                                int subpixel_bits);

}  // namespace fixel::ref
