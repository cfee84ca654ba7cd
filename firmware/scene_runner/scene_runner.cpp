// Scene runner (mps2, riscv32 virt): fixel-sim estimate's guest. Reads the serialized
// scene "fixel-scene.bin" from QEMU's working directory over semihosting (SYS_OPEN, SYS_FLEN,
// SYS_READ) into a static buffer, decodes it (scene_blob.hpp), renders one frame into a
// sink that drops the lines while the instruction counter runs (fw::icount, -icount
// shift=0), renders it again into a ChecksumSink, and prints
//   FIXEL ESTIMATE instructions=<n> ticks=<t> pixels_covered=<n> hash=<fnv> wrapped=0|1 ok=0|1
// or "FIXEL ESTIMATE error=<what>" and a non-zero exit status.
// RAM (4 MiB on both boards, firmware/ld): the file, the decoded scene and the arena below.
#include "drop_sink.hpp"
#include "fixel/checksum_sink.hpp"
#include "fixel/renderer.hpp"
#include "instruction_counter.hpp"
#include "runtime.hpp"
#include "scene_blob.hpp"
#include "semihost.hpp"
#include "stats_out.hpp"

namespace {
namespace sh = fw::semihost;

constexpr size_t kFileBytes = 1280 * 1024;   // the serialized scene
constexpr size_t kPoolBytes = 1280 * 1024;   // its decoded meshes, materials and tables
constexpr size_t kArenaBytes = 1280 * 1024;  // the renderer's arena
alignas(8) uint8_t g_file[kFileBytes];
alignas(8) uint8_t g_pool[kPoolBytes];
alignas(8) uint8_t g_arena[kArenaBytes];

int fail(const char* what, uint32_t value, int status) {
  sh::write("FIXEL ESTIMATE error=");
  sh::write(what);
  sh::write(" value=");
  sh::write_dec(value);
  sh::write("\n");
  return status;
}

}  // namespace

int main() {
  const int32_t h = sh::open_read("fixel-scene.bin");
  if (h < 0) return fail("open", 0, 20);
  const int32_t len = sh::file_length(h);
  if (len <= 0 || static_cast<uint32_t>(len) > kFileBytes) return fail("file_too_large", static_cast<uint32_t>(len), 21);
  if (!sh::read(h, g_file, static_cast<size_t>(len))) return fail("read", static_cast<uint32_t>(len), 22);
  sh::close(h);

  fw::blob::Decoded d;
  const fw::blob::Error e = fw::blob::decode(g_file, static_cast<size_t>(len), g_pool, kPoolBytes, &d);
  if (e != fw::blob::Error::none) return fail(fw::blob::error_name(e), 0, 23);
  const size_t need = fixel::Renderer::arena_bytes(d.limits);
  if (need > kArenaBytes) return fail("arena_too_small", static_cast<uint32_t>(need), 24);
  fixel::Renderer renderer(d.limits, g_arena, kArenaBytes);
  if (!renderer.ok()) return fail("renderer", 0, 25);

  fw::DropSink drop;
  fixel::RenderStats stats;
  bool wrapped = false;
  fw::icount::counter_start();
  const bool ok = renderer.render(d.scene, d.target, drop, &stats);
  const uint32_t ticks = fw::icount::counter_ticks(&wrapped);
  fixel::ChecksumSink sum;
  fixel::RenderStats stats2;
  const bool ok2 = renderer.render(d.scene, d.target, sum, &stats2);
  fw::report_stats("estimate", stats, ok);
  sh::write("FIXEL ESTIMATE");
  sh::write_field("instructions", ticks * fw::icount::kInstructionsPerTick);
  sh::write_field("ticks", ticks);
  sh::write_field("pixels_covered", stats.pixels_covered);
  sh::write_field("hash", sum.hash());
  sh::write_field("wrapped", wrapped ? 1u : 0u);
  sh::write_field("ok", ok && ok2 && sum.complete() ? 1u : 0u);
  sh::write("\n");
  fw::report_memory();
  return ok && ok2 && sum.complete() && !wrapped ? 0 : 26;
}
