// boards/fbdev/fb_scene.hpp - the scene fixel-fbdev-demo shows on /dev/fb0.
//
// Owns: the demo scene (host_sim/scenes/default.json rendered at 800x600, the
// vesafb mode of the real-kernel test), as constant core data generated at
// build time by fixel-scenegen (fb_scene_data.hpp in the build tree), its
// renderer limits and render target, and the one call that renders it into a
// line sink. The guest calls it with FbPanel on the kernel's frame buffer; the
// host side of the test and tests/driver/fbdev_scene.cpp call it with a memory
// frame buffer, so both sides run the same core call on the same input.
#pragma once
#include <cstdint>
#include <vector>

#include "fixel/line_sink.hpp"
#include "fixel/render_stats.hpp"
#include "fixel/renderer.hpp"
#include "fixel/scene.hpp"

namespace fixel::boards::fbscene {

uint16_t width();
uint16_t height();
PixelFormat generated_format();  // the format the scene file was converted for (rgb565_le)
bool dither();

const Scene& scene();
// Limits for this scene (counts from the generated data, every format up to 4 bytes a pixel).
RendererLimits limits();
// The scene's size in pixel format `f` (16 or 32 bpp frame buffers).
RenderTarget target(PixelFormat f);

// One frame into `sink` with a Renderer whose arena is Renderer::arena_bytes(limits()).
// True when every line was delivered; *stats (if not null) holds the render statistics.
bool render(LineSink& sink, PixelFormat f, RenderStats* stats);

// The same frame into memory (line_bytes(f, width()) per line): what the host compares the
// frame buffer with. True when the render and the sink both completed.
bool render_to_memory(PixelFormat f, std::vector<uint8_t>* out, RenderStats* stats);

}  // namespace fixel::boards::fbscene
