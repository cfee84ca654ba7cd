// frame_limit_name and describe_failure (render_stats.hpp): freestanding text, no printf.
#include "fixel/render_stats.hpp"

#include "fixel/pixel_format.hpp"

namespace fixel {
namespace {

// Appends to a buffer of n bytes, keeping it terminated.
struct Text {
  char* buf;
  size_t n;
  size_t len = 0;
  void put(const char* s) noexcept {
    for (; *s != '\0'; ++s)
      if (len + 1 < n) buf[len++] = *s;
    if (n > 0) buf[len] = '\0';
  }
  void put(uint32_t v) noexcept {
    char d[11];
    int i = 10;
    d[i] = '\0';
    do {
      d[--i] = static_cast<char>('0' + v % 10u);
      v /= 10u;
    } while (v != 0);
    put(d + i);
  }
};

}  // namespace

const char* frame_limit_name(FrameLimit l) noexcept {
  switch (l) {
    case FrameLimit::none: return "none";
    case FrameLimit::arena: return "arena";
    case FrameLimit::max_width: return "max_width";
    case FrameLimit::max_height: return "max_height";
    case FrameLimit::max_band_lines: return "max_band_lines";
    case FrameLimit::max_bytes_per_pixel: return "max_bytes_per_pixel";
    case FrameLimit::max_objects: return "max_objects";
    case FrameLimit::max_vertices: return "max_vertices";
    case FrameLimit::max_triangles: return "max_triangles";
    case FrameLimit::target: return "target";
    case FrameLimit::scene: return "scene";
    case FrameLimit::camera: return "camera";
    case FrameLimit::sink: return "sink";
    case FrameLimit::shading_compiled_out: return "shading_compiled_out";
    case FrameLimit::format_compiled_out: return "format_compiled_out";
    case FrameLimit::max_lights: return "max_lights";
    case FrameLimit::lighting_compiled_out: return "lighting_compiled_out";
    case FrameLimit::world_lights_compiled_out: return "world_lights_compiled_out";
    case FrameLimit::clipping_compiled_out: return "clipping_compiled_out";
    case FrameLimit::band_split_compiled_out: return "band_split_compiled_out";
    case FrameLimit::max_active: return "max_active";
  }
  return "unknown";
}

size_t describe_failure(const RenderStats& s, char* buf, size_t n) noexcept {
  Text t{buf, n};
  if (n > 0) buf[0] = '\0';
  switch (s.failed_limit) {
    case FrameLimit::none: t.put("complete"); break;
    case FrameLimit::arena:
      t.put("the arena is ");
      t.put(s.limit_value);
      t.put(" bytes, the limits need ");
      t.put(s.needed);
      break;
    case FrameLimit::target: t.put("the target has a zero size or an unknown format"); break;
    case FrameLimit::scene: t.put("the scene has a null mesh, material or array, or an object over 65534 triangles"); break;
    case FrameLimit::camera: t.put("the camera is outside the safe ranges (focal length, near/far)"); break;
    case FrameLimit::sink: t.put("the line sink stopped the frame"); break;
    case FrameLimit::shading_compiled_out: {
      constexpr const char* kModes[] = {"flat", "gouraud", "phong"};
      t.put("shading mode ");
      t.put(s.needed < 3 ? kModes[s.needed] : "?");
      t.put(" is compiled out (fixel/config.hpp)");
      break;
    }
    case FrameLimit::format_compiled_out:
      t.put("pixel format ");
      t.put(pixel_format_name(static_cast<PixelFormat>(s.needed)));
      t.put(" is compiled out (fixel/config.hpp)");
      break;
    case FrameLimit::lighting_compiled_out:
      t.put("object ");
      t.put(s.needed);
      t.put(" needs the general lighting model, compiled out (fixel/config.hpp)");
      break;
    case FrameLimit::world_lights_compiled_out:
      t.put("light ");
      t.put(s.needed);
      t.put(" is in world space, compiled out (fixel/config.hpp)");
      break;
    case FrameLimit::clipping_compiled_out:
      t.put("vertex ");
      t.put(s.needed);
      t.put(" needs clipping (near/far or guard band), compiled out (fixel/config.hpp)");
      break;
    case FrameLimit::band_split_compiled_out:
      t.put("band sets and shared vertex passes are compiled out (fixel/config.hpp)");
      break;
    default:
      t.put(frame_limit_name(s.failed_limit));
      t.put(" is ");
      t.put(s.limit_value);
      t.put(", the scene needs ");
      t.put(s.needed);
      break;
  }
  return t.len;
}

}  // namespace fixel
