// Benchmark harness (mps2 and riscv32 virt). Under `-icount shift=0` each SysTick tick is 40
// instructions on mps2, each instret tick one on RISC-V (fw::icount, validated by
// firmware/icount_check). For S1 at 240x240 RGB565
// it prints, per shading mode (flat, Gouraud, Gouraud with RenderTarget::affine, Phong):
//   FIXEL BENCH mode=<m> ticks=<t> instructions=<t*per tick> pixels_covered=<n> hash=<fnv>
// where the timed frame goes to a sink that drops the lines (the transport is
// not the renderer's cost) and a second, untimed frame goes to a ChecksumSink
// whose hash the host test compares with its own render: the M0/M3/M4/RV32IMC frames
// must be bit-identical to the host's. Then the cost of one general lighting
// evaluation (fixel::shade, S1's material and light) over 1024 mesh normals:
//   FIXEL BENCH lighting evaluations=1024 ticks=<t> instructions=<t*per tick>
#include "fixel/checksum_sink.hpp"
#include "drop_sink.hpp"
#include "fixel/lighting.hpp"
#include "fixel/renderer.hpp"
#include "instruction_counter.hpp"
#include "app_config.hpp"
#include "runtime.hpp"
#include "scene_s1_sphere.hpp"
#include "scene_util.hpp"
#include "semihost.hpp"
#include "stats_out.hpp"

namespace {
namespace S = fw::scenes::s1_sphere;
namespace sh = fw::semihost;

alignas(8) uint8_t g_arena[64 * 1024];

bool bench_mode(fixel::Renderer& r, fixel::Shading mode, const char* name, bool affine = false) {
  const fixel::Scene& scene = S::scene_with(mode);
  auto target = fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither);
  target.affine = affine;
  fw::DropSink drop;
  fixel::RenderStats stats;
  bool wrapped = false;
  fw::icount::counter_start();
  const bool ok = r.render(scene, target, drop, &stats);
  const uint32_t ticks = fw::icount::counter_ticks(&wrapped);
  fixel::ChecksumSink sum;
  fixel::RenderStats stats2;
  const bool ok2 = r.render(scene, target, sum, &stats2);
  fw::report_stats(name, stats, ok);
  sh::write("FIXEL BENCH mode=");
  sh::write(name);
  sh::write(" ticks=");
  sh::write_dec(ticks);
  sh::write(" instructions=");
  sh::write_dec(ticks * fw::icount::kInstructionsPerTick);
  sh::write(" pixels_covered=");
  sh::write_dec(stats.pixels_covered);
  sh::write(" hash=");
  sh::write_dec(sum.hash());
  sh::write(" wrapped=");
  sh::write_dec(wrapped ? 1u : 0u);
  sh::write("\n");
  return ok && ok2 && !wrapped && sum.complete() && stats.capacity_dropped == 0;
}

// One general evaluation of the model per mesh normal: S1's material and its
// eye-space lighting (fixel/lighting.hpp shade(), the same call the renderer
// makes per vertex in Gouraud mode).
bool bench_lighting() {
  const fixel::Material& m = *S::kObjects[0].material;
  const fixel::LightingEnv& env = S::kScene.lighting;
  constexpr uint32_t kN = 1024;
  static_assert(S::kMesh0.vertex_count >= kN, "S1 has enough normals");
  static fixel::Vec3<fixel::Q2_30> normals[kN];
  for (uint32_t i = 0; i < kN; ++i) {
    const auto& n = S::kNormals0[i];
    normals[i] = {fixel::Q2_30::from_raw(int32_t{n.x.raw} * 32768), fixel::Q2_30::from_raw(int32_t{n.y.raw} * 32768),
                  fixel::Q2_30::from_raw(int32_t{n.z.raw} * 32768)};
  }
  const fixel::Vec3<fixel::Q16_16> p{};
  uint32_t acc = 0;
  bool wrapped = false;
  fw::icount::counter_start();
  for (uint32_t i = 0; i < kN; ++i) {
    const fixel::Rgb15 c = fixel::shade(m, env, normals[i], p);
    acc += uint32_t{c.r} + c.g + c.b;
  }
  const uint32_t ticks = fw::icount::counter_ticks(&wrapped);
  sh::write("FIXEL BENCH lighting evaluations=");
  sh::write_dec(kN);
  sh::write(" ticks=");
  sh::write_dec(ticks);
  sh::write(" instructions=");
  sh::write_dec(ticks * fw::icount::kInstructionsPerTick);
  sh::write(" checksum=");
  sh::write_dec(acc);
  sh::write("\n");
  return !wrapped;
}
}  // namespace

int main() {
  const auto limits = fw::scene_limits(S::kWidth, S::kHeight, S::kFormat, S::kObjectCount, S::kVertexCount, S::kTriangleCount, fw::app::kBenchMaxActive);
  fixel::Renderer renderer(limits, g_arena, sizeof g_arena);
  if (!renderer.ok()) return 11;
  if (!bench_mode(renderer, fixel::Shading::flat, "flat")) return 12;
  if (!bench_mode(renderer, fixel::Shading::gouraud, "gouraud")) return 13;
  if (!bench_mode(renderer, fixel::Shading::gouraud, "gouraud-affine", true)) return 16;
  if (!bench_mode(renderer, fixel::Shading::phong, "phong")) return 14;
  if (!bench_lighting()) return 15;
  fw::report_memory();  // the stack the renderer needs on this core (painted high-water mark)
  return 0;
}
