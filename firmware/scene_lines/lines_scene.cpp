// micro:bit: renders S1 (firmware/scenes/s1-sphere.json: the 48x24 UV sphere,
// 240x240 RGB565 big-endian) twice, in Gouraud and in Phong mode, and sends
// every finished line to the host over semihosting (firmware/common/line_out).
// The only frame-sized thing is the host's copy: the M0 holds one line.
// Then it reports .data, .bss and the painted-stack high-water mark; all of it
// must fit the nRF51's 16 KiB (tests/qemu checks).
#include "fixel/renderer.hpp"
#include "line_out.hpp"
#include "app_config.hpp"
#include "runtime.hpp"
#include "scene_s1_sphere.hpp"
#include "scene_util.hpp"
#include "semihost.hpp"
#include "stats_out.hpp"

namespace {
namespace S = fw::scenes::s1_sphere;

// As much as the 16 KiB allow beside .data, the rest of .bss and the 1 KiB
// minimum stack the linker script enforces. The app prints what
// Renderer::arena_bytes() asks for ("FIXEL ARENA need=... have=...") and
// refuses to run (exit 20) when that is more: the test then fails with the
// figures instead of the build failing for everyone.
#if FIXEL_BOARD_mps2
// The same M0 code on the mps2 model (4 MiB of RAM): proves the line stream
// bit-exact while the micro:bit build is short of RAM.
constexpr size_t kArenaBytes = 64 * 1024;
#else
constexpr size_t kArenaBytes = 13104;  // Renderer::arena_bytes(limits) on the M0, max_active 42
#endif
alignas(8) uint8_t g_arena[kArenaBytes];

// Streams each line as it is finished.
class SemihostLines final : public fixel::LineSink {
 public:
  explicit SemihostLines(const char* name) : name_(name) {}
  bool begin_frame(const fixel::FrameInfo& info) noexcept override {
    bytes_ = fixel::line_bytes(info.format, info.width);
    stride_ = info.stride;
    fw::frame_begin(name_, info.width, info.height, "rgb565be");
    return true;
  }
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override {
    for (uint16_t i = 0; i < count; ++i) fw::line_out(y + i, data + i * stride_, bytes_);
    return true;
  }
  void end_frame(bool) noexcept override { fw::frame_end(name_); }

 private:
  const char* name_;
  size_t bytes_ = 0, stride_ = 0;
};

bool render(fixel::Renderer& r, fixel::Shading mode, const char* name) {
  SemihostLines sink(name);
  fixel::RenderStats stats;
  const bool ok = r.render(S::scene_with(mode), fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither), sink, &stats);
  fw::report_stats(name, stats, ok);
  return ok && stats.capacity_dropped == 0;
}
// A mode the build compiled out (fixel/config.hpp) must be refused, not rendered: prints
// "FIXEL REFUSED <name>: <describe_failure>" for the test; false if it was not refused so.
bool refused(fixel::Renderer& r, fixel::Shading mode, const char* name) {
  SemihostLines sink(name);
  fixel::RenderStats stats;
  const bool ok = r.render(S::scene_with(mode), fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither), sink, &stats);
  char why[96];
  fixel::describe_failure(stats, why, sizeof why);
  fw::semihost::write("FIXEL REFUSED ");
  fw::semihost::write(name);
  fw::semihost::write(": ");
  fw::semihost::write(why);
  fw::semihost::write("\n");
  return !ok && stats.failed_limit == fixel::FrameLimit::shading_compiled_out;
}
}  // namespace

int main() {
  // Baked by fixel-scenegen (limits_for): max_active is S1's active_peak (each slot costs 141
  // bytes of the 16 KiB: ActiveTriangle, its x-order byte and its span bounds).
  fixel::RendererLimits limits = S::kLimits;
  // 2 bytes per vertex instead of 4 (culling moves to activation): what lets
  // S1 fit the micro:bit beside the stack; same image and stats.
  limits.compact_cache = true;
  limits.max_pending = fw::app::kLinesMaxPending;
  fw::semihost::write("FIXEL ARENA need=");
  fw::semihost::write_dec(static_cast<uint32_t>(fixel::Renderer::arena_bytes(limits)));
  fw::semihost::write(" have=");
  fw::semihost::write_dec(static_cast<uint32_t>(kArenaBytes));
  fw::semihost::write(" renderer_object=");
  fw::semihost::write_dec(static_cast<uint32_t>(sizeof(fixel::Renderer)));
  fw::semihost::write("\n");
  if (fixel::Renderer::arena_bytes(limits) > kArenaBytes) {
    fw::semihost::write("FIXEL RAM renderer arena does not fit the micro:bit's 16 KiB\n");
    return 20;
  }
  fixel::Renderer renderer(limits, g_arena, sizeof g_arena);
  if (!renderer.ok()) return 11;
  // A build without a mode (fixel/config.hpp) renders the others; the test is told which.
  if constexpr (fixel::config::kShadingGouraud) {
    if (!render(renderer, fixel::Shading::gouraud, "gouraud")) return 12;
  } else {
    if (!refused(renderer, fixel::Shading::gouraud, "gouraud")) return 14;
  }
  if constexpr (fixel::config::kShadingPhong) {
    if (!render(renderer, fixel::Shading::phong, "phong")) return 13;
  } else {
    if (!refused(renderer, fixel::Shading::phong, "phong")) return 14;
  }
  fw::report_memory();
  return 0;
}
