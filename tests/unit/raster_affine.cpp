// RenderTarget::affine: screen-linear interpolation instead of perspective-correct. On S1
// (small triangles, depth varying by a few per cent across each) it must cover exactly the
// same pixels and stay within a few levels of the perspective-correct image, while not
// being identical (the option must actually change the interpolation).
#include <cstdlib>

#include "fixel_catch.hpp"
#include "raster_support.hpp"

using namespace rtest;

TEST_CASE("affine interpolation: same coverage, close to perspective-correct, not identical") {
  for (Shading mode : {Shading::gouraud, Shading::phong}) {
    S1 s1(mode);
    RenderTarget t;
    t.format = PixelFormat::rgb888;
    const Frame persp = render(s1.scene, t);
    t.affine = true;
    const Frame affine = render(s1.scene, t);
    REQUIRE(persp.ok);
    REQUIRE(affine.ok);
    CHECK(affine.stats.pixels_covered == persp.stats.pixels_covered);
    CHECK(affine.stats.pixels_shaded == affine.stats.pixels_covered);
    int max_diff = 0;
    size_t differing = 0;
    for (size_t i = 0; i < persp.pixels.size(); ++i) {
      const int d = std::abs(int{persp.pixels[i]} - int{affine.pixels[i]});
      if (d > max_diff) max_diff = d;
      if (d != 0) ++differing;
    }
    INFO("mode " << static_cast<int>(mode) << " max channel difference " << max_diff << ", "
                 << differing << " channel values differ");
    CHECK(differing > 0);
    CHECK(max_diff <= 3);  // measured: 1
  }
}
