// versatilepb: renders firmware/scenes/lcd-scene.json (320x240, RGB565 little
// endian: the PL110 reads 16-bit words from little-endian memory) with the
// core's full-frame target (FramebufferSink) into the frame buffer that the
// PL110 scans out.
#include "fixel/framebuffer.hpp"
#include "fixel/renderer.hpp"
#include "app_config.hpp"
#include "runtime.hpp"
#include "scene_lcd_scene.hpp"
#include "scene_util.hpp"
#include "semihost.hpp"
#include "stats_out.hpp"
#include "versatilepb/pl110.hpp"

namespace {
namespace S = fw::scenes::lcd_scene;
using namespace fw::versatilepb;
static_assert(S::kWidth == kLcdWidth && S::kHeight == kLcdHeight, "the scene must match the LCD");
alignas(8) uint16_t g_frame[kLcdWidth * kLcdHeight];
alignas(8) uint8_t g_arena[64 * 1024];
}  // namespace

int main() {
  pl110_init(g_frame);
  fixel::FramebufferSink fb(reinterpret_cast<uint8_t*>(g_frame), kLcdWidth, kLcdHeight, S::kFormat, kLcdWidth * 2);
  const fixel::RendererLimits& limits = S::kLimits;  // baked by fixel-scenegen (limits_for)
  const int rc = fw::render_and_report(S::kScene, limits, fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither),
                                       fb, g_arena, sizeof g_arena, "lcd");
  if (rc != 0) return rc;
  fw::report_memory();
  fw::frame_done_and_idle();
}
