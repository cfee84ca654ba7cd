// The two-core case: firmware/dual_core on mps2-an521 (two Cortex-M33) renders S1 on one core
// and on both (band_merge.hpp); every frame's hash must equal the host's single renderer's,
// and the instructions on the critical path (the larger core's share) must be at least
// --min-speedup (1.8) times fewer than one core's for the best split of each shading mode.
// SKIP when QEMU has no mps2-an521 (or QEMU / the firmware is missing, qemu_check.cpp).
#include "dual_cases.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "case_util.hpp"
#include "decode.hpp"

#if FIXEL_HAVE_SCENES
#include "app_config.hpp"
#include "fixel/checksum_sink.hpp"
#include "fixel/renderer.hpp"
#include "scene_s1_sphere.hpp"
#include "scene_util.hpp"
#endif

namespace fixel::qemu {

#if FIXEL_HAVE_SCENES
namespace {

// Does `qemu -M help` list the machine?
bool has_machine(const std::string& qemu, const std::string& machine) {
  FILE* p = popen(("'" + qemu + "' -M help 2>/dev/null").c_str(), "r");
  if (p == nullptr) return false;
  std::string all;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p) != nullptr) all += buf;
  pclose(p);
  return all.find(machine + " ") != std::string::npos;
}

struct HostHash {
  uint32_t hash = 0, covered = 0;
};
HostHash host_hash(Shading mode) {
  namespace S = fw::scenes::s1_sphere;
  const auto limits = fw::scene_limits(S::kWidth, S::kHeight, S::kFormat, S::kObjectCount, S::kVertexCount,
                                       S::kTriangleCount, fw::app::kBenchMaxActive);
  std::vector<uint8_t> arena(Renderer::arena_bytes(limits));
  Renderer r(limits, arena.data(), arena.size());
  ChecksumSink sum;
  RenderStats st;
  HostHash h;
  if (r.render(S::scene_with(mode), fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither), sum, &st) &&
      sum.complete()) {
    h.hash = sum.hash();
    h.covered = st.pixels_covered;
  }
  return h;
}

int dual_core(const Args& a, std::string* why) {
  const std::string machine = a.get("machine", "mps2-an521");
  if (!has_machine(a.qemu, machine)) {
    *why = a.qemu + " has no " + machine + " machine";
    return kSkip;
  }
  std::string out;
  if (!run_to_exit(a, machine, {"-icount", "shift=0"}, 0, &out, why)) return 1;
  const size_t pc = out.find("FIXEL DUAL calibrate ");
  long expected = 0, cticks = 0;
  if (pc == std::string::npos || !line_value(out.substr(pc, out.find('\n', pc) - pc), "expected", &expected) ||
      !line_value(out.substr(pc, out.find('\n', pc) - pc), "ticks", &cticks) || cticks <= 0) {
    *why = "no calibration line: " + tail(out);
    return 1;
  }
  // Instructions per SysTick tick: the loop's count over its ticks, an integer (a few
  // instructions of call overhead aside).
  const long per_tick = (expected + cticks / 2) / cticks;
  if (per_tick <= 0 || std::labs(per_tick * cticks - expected) > expected / 1000) {
    *why = "calibration is not a whole number of instructions a tick: " + std::to_string(expected) + " / " +
           std::to_string(cticks);
    return 1;
  }
  const double min_speedup = std::stod(a.get("min-speedup", "1.8"));
  std::ostringstream summary;
  summary << "S1 240x240 on mps2-an521, " << per_tick << " instr/tick; instructions single -> critical path:";
  const char* names[] = {"flat", "gouraud", "phong"};
  const Shading modes[] = {Shading::flat, Shading::gouraud, Shading::phong};
  for (int m = 0; m < 3; ++m) {
    const HostHash host = host_hash(modes[m]);
    if (host.covered == 0) {
      *why = "host render failed";
      return 1;
    }
    const std::string key = std::string("FIXEL DUAL mode=") + names[m] + " ";
    double best = 0;
    int lines = 0;
    for (size_t p = out.find(key); p != std::string::npos; p = out.find(key, p + 1)) {
      const std::string l = out.substr(p, out.find('\n', p) - p);
      long run = 0, share = 0, single = 0, c0 = 0, c1 = 0, both = 0, hs = 0, hp = 0, hb = 0, cov = 0, covb = 0, ok = 0;
      const bool parsed = line_value(l, "run", &run) && line_value(l, "share", &share) &&
                          line_value(l, "single", &single) && line_value(l, "core0", &c0) &&
                          line_value(l, "core1", &c1) && line_value(l, "both", &both) &&
                          line_value(l, "hash_single", &hs) && line_value(l, "hash_split", &hp) &&
                          line_value(l, "hash_both", &hb) && line_value(l, "covered", &cov) &&
                          line_value(l, "covered_both", &covb) && line_value(l, "ok", &ok);
      const uint32_t want = host.hash;
      if (!parsed || ok != 1 || static_cast<uint32_t>(hs) != want || static_cast<uint32_t>(hp) != want ||
          static_cast<uint32_t>(hb) != want || cov != static_cast<long>(host.covered) || covb != cov) {
        *why = std::string(names[m]) + ": a frame differs from the host's (hash " + std::to_string(want) +
               ", covered " + std::to_string(host.covered) + "): " + l;
        return 1;
      }
      // The two-core frame's virtual time is both cores' instructions: their shares plus the
      // waits, which must stay small (else the shares counted alone would not be the frame's).
      const long crit = c0 > c1 ? c0 : c1;
      const double waits = static_cast<double>(both - c0 - c1) / static_cast<double>(both);
      if (c0 <= 0 || c1 <= 0 || waits < -0.001 || waits > 0.05) {
        *why = std::string(names[m]) + ": the two-core frame's count " + std::to_string(both) +
               " is not the sum of the shares " + std::to_string(c0) + " + " + std::to_string(c1) + " plus waits";
        return 1;
      }
      const double speedup = static_cast<double>(single) / static_cast<double>(crit);
      if (speedup > best) best = speedup;
      char buf[200];
      std::snprintf(buf, sizeof buf, " %s run %ld%s %.2f M -> %.2f M (%.2fx, waits %.2f %%);", names[m], run,
                    share ? " shared vertices" : "", static_cast<double>(single * per_tick) / 1e6,
                    static_cast<double>(crit * per_tick) / 1e6, speedup, 100.0 * waits);
      summary << buf;
      ++lines;
    }
    if (lines == 0) {
      *why = "no " + key + "line: " + tail(out);
      return 1;
    }
    if (best < min_speedup) {
      *why = std::string(names[m]) + ": best speed-up " + std::to_string(best) + " < " +
             std::to_string(min_speedup) + ": " + summary.str();
      return 1;
    }
  }
  summary << " frames bit-exact with the host";
  *why = summary.str();
  return 0;
}

}  // namespace

void add_dual_cases(std::map<std::string, Case>* m) { (*m)["dual-core"] = dual_core; }

#else

void add_dual_cases(std::map<std::string, Case>* m) {
  (*m)["dual-core"] = [](const Args&, std::string* why) {
    *why = "no generated scene data in this build (FIXEL_FIRMWARE=OFF)";
    return kSkip;
  };
}

#endif

}  // namespace fixel::qemu
