// Is a scene renderable on a target (within the limits)? refuse records why not. Used by
// the frame loop (render/frame_loop.cpp) and geometry_pass, once a frame each.
#pragma once

#include "fixel/renderer.hpp"

namespace fixel {
namespace detail {

constexpr uint32_t kMaxTotalTriangles = 65534;  // the pending list names triangles in 16 bits

// Records why a frame cannot be rendered; returns false for the caller to return.
inline bool refuse(RenderStats& st, FrameLimit why, uint32_t value = 0, uint32_t needed = 0) noexcept {
  st.frame_refused = true;
  st.failed_limit = why;
  st.limit_value = value;
  st.needed = needed;
  return false;
}

// Is the scene renderable on the target (within the limits, if given)? If not, the stats say
// why (refuse).
bool scene_valid(const Scene& s, const RenderTarget& t, const RendererLimits* l, RenderStats& st) noexcept;

}  // namespace detail
}  // namespace fixel
