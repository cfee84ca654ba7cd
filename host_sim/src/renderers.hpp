// The two renderers as host_sim drives them, behind one interface: the
// fixed-point core (render_fixed.cpp, through the core's public API) and the
// double-precision reference (render_float.cpp, host_sim/reference/). Both
// produce the frame in the requested pixel format, its 8-bit RGB view for PNG
// and comparison, the per-pixel coverage, and render statistics.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "model/mesh.hpp"
#include "model/scene.hpp"
#include "src/compare.hpp"
#include "src/core_mesh.hpp"
#include "src/image.hpp"

namespace fixel::host {

// A scene with every object's mesh built, all input validated.
struct LoadedScene {
  SceneSpec scene;
  // core_meshes[i] belongs to scene.objects[i]; meshes[i] is exactly what it
  // holds, in double (dequantised), for the reference renderer.
  std::vector<std::shared_ptr<const CoreMesh>> core_meshes;
  std::vector<std::shared_ptr<const Mesh>> meshes;
  // Core limits to use instead of make_core_scene's generous ones (fixel-sim --limit
  // NAME=VALUE; set_limit in limits_for.hpp names them), in order.
  std::vector<std::pair<std::string, long>> limit_overrides;
};

// Loads a scene file and builds its meshes (identical mesh specs share one
// mesh). Throws InputError on any bad input, before anything is rendered.
LoadedScene load_scene_and_meshes(const std::string& path);

struct RenderOutput {
  PixelFormat format = PixelFormat::rgb888;
  int width = 0, height = 0;
  std::vector<std::uint8_t> packed;   // height lines of line_bytes(format, width)
  Image rgb;                          // the packed frame read back as 8-bit RGB
  CoverageMask coverage;              // 1 where a triangle covers the pixel
  std::map<std::string, long> stats;  // named as in the rasterizer issue
};

enum class RendererKind { fixed, reference };

// Renders `ls` in `format` (the scene's format unless told otherwise).
RenderOutput render_fixed(const LoadedScene& ls, PixelFormat format);
RenderOutput render_reference(const LoadedScene& ls, PixelFormat format);
// The reference with its own double geometry pass (its own snapping and
// clipping) instead of the core's: how far coverage would drift without
// sharing the core's snapped vertices (compare reports it).
RenderOutput render_reference_own_geometry(const LoadedScene& ls, PixelFormat format);
inline RenderOutput render_with(RendererKind k, const LoadedScene& ls, PixelFormat format) {
  return k == RendererKind::fixed ? render_fixed(ls, format) : render_reference(ls, format);
}

// Repeated rendering for `bench`: the scene is prepared once (meshes converted,
// tables built) and each frame() renders one frame without writing any file.
class FrameLoop {
 public:
  virtual ~FrameLoop() = default;
  virtual void frame() = 0;
  virtual long pixels_covered() const = 0;  // of the last frame
};
std::unique_ptr<FrameLoop> make_frame_loop(RendererKind k, const LoadedScene& ls,
                                           PixelFormat format);
std::unique_ptr<FrameLoop> make_reference_loop(const LoadedScene& ls);
std::unique_ptr<FrameLoop> make_fixed_loop(const LoadedScene& ls, PixelFormat format);

// Quantises an 8-bit RGB frame to `format` with the core's own packing (so a
// reference frame is "quantised the same way"), returning the packed lines.
std::vector<std::uint8_t> pack_frame(const Image& rgb, PixelFormat format, bool dither);
// Reads a packed frame back as 8-bit RGB (the core's unpack_pixel).
Image unpack_frame(const std::vector<std::uint8_t>& packed, int width, int height,
                   PixelFormat format);

}  // namespace fixel::host
