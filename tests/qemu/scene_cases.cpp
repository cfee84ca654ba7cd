// QEMU cases that render real scenes: the firmware's picture (screendump or
// streamed lines) must equal, byte for byte, what the same fixel core renders
// on the host from the same generated scene data (firmware/scenegen) with the
// same target and limits (firmware/common/scene_util.hpp, app_config.hpp).
// Built only when the host build generates the scene headers
// (FIXEL_HAVE_SCENES); otherwise these cases report SKIP.
#include "scene_cases.hpp"

#include <cstdio>
#include <functional>
#include <sstream>
#include <vector>

#include "case_util.hpp"
#include "decode.hpp"

#if FIXEL_HAVE_SCENES
#include "app_config.hpp"
#include "devsim/ssd0323_sim.hpp"
#include "fixel/checksum_sink.hpp"
#include "fixel/framebuffer.hpp"
#include "fixel/renderer.hpp"
#include "scene_lcd_scene.hpp"
#include "scene_oled_sphere.hpp"
#include "scene_oled_torus.hpp"
#include "scene_s1_sphere.hpp"
#include "scene_util.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"
#endif

namespace fixel::qemu {

#if FIXEL_HAVE_SCENES
namespace {

struct HostFrame {
  std::vector<uint8_t> bytes;  // height lines of line_bytes(format, width)
  RenderStats stats;
  bool ok = false;
};

HostFrame host_render(const Scene& scene, uint16_t w, uint16_t h, PixelFormat f, bool dither, uint32_t verts,
                      uint32_t tris, uint16_t max_active) {
  HostFrame out;
  const size_t lb = line_bytes(f, w);
  out.bytes.assign(lb * h, 0);
  const auto limits = fw::scene_limits(w, h, f, scene.object_count, verts, tris, max_active);
  std::vector<uint8_t> arena(Renderer::arena_bytes(limits));
  Renderer r(limits, arena.data(), arena.size());
  FramebufferSink fb(out.bytes.data(), w, h, f, lb);
  out.ok = r.ok() && r.render(scene, fw::scene_target(w, h, f, dither), fb, &out.stats) && fb.done();
  return out;
}

bool host_ok(const HostFrame& hf, std::string* why) {
  if (!hf.ok || hf.stats.capacity_dropped != 0 || hf.stats.pixels_covered == 0) {
    *why = "host render failed or empty (covered=" + std::to_string(hf.stats.pixels_covered) +
           ", dropped=" + std::to_string(hf.stats.capacity_dropped) + ", refused=" +
           std::to_string(hf.stats.frame_refused) + ", aborted=" + std::to_string(hf.stats.sink_aborted) + ")";
    return false;
  }
  return true;
}

// "FIXEL STATS <name> ..." must say ok=1, capacity_dropped=0 and
// pixels_shaded == pixels_covered == the host's count.
bool check_stats(const std::string& out, const std::string& name, const RenderStats& host, std::string* why) {
  const std::string key = "FIXEL STATS " + name + " ";
  const size_t p = out.find(key);
  if (p == std::string::npos) {
    *why = "no " + key + "line: " + tail(out);
    return false;
  }
  const std::string l = out.substr(p, out.find('\n', p) - p);
  long ok = 0, covered = -1, shaded = -2, dropped = -1;
  line_value(l, "ok", &ok);
  line_value(l, "pixels_covered", &covered);
  line_value(l, "pixels_shaded", &shaded);
  line_value(l, "capacity_dropped", &dropped);
  if (ok != 1 || dropped != 0 || covered != shaded || covered != static_cast<long>(host.pixels_covered)) {
    *why = "guest stats disagree: " + l + " (host pixels_covered=" + std::to_string(host.pixels_covered) + ")";
    return false;
  }
  return true;
}

// Replays the guest's logged SSD0323 traffic ("FIXEL SPI ...") into host_sim's
// simulator and returns its visible 128x64 levels.
bool replay_ssd0323(const std::string& out, std::vector<uint8_t>* grey, std::string* why) {
  devsim::Ssd0323Sim sim;
  std::istringstream in(out);
  std::string l;
  size_t writes = 0, bytes = 0;
  while (std::getline(in, l)) {
    if (l.rfind("FIXEL SPI ", 0) != 0) continue;
    std::istringstream ls(l.substr(10));
    std::string kind, hex;
    ls >> kind >> hex;
    if (kind == "reset") {
      sim.reset_line(hex == "1", 0);
      continue;
    }
    std::vector<uint8_t> b(hex.size() / 2);
    for (size_t i = 0; i < b.size(); ++i) b[i] = static_cast<uint8_t>(std::stoi(hex.substr(2 * i, 2), nullptr, 16));
    sim.spi_bytes(kind == "d", b.data(), b.size(), 0);
    ++writes;
    bytes += b.size();
  }
  if (writes == 0) {
    *why = "no SSD0323 traffic logged by the guest";
    return false;
  }
  if (!sim.errors().empty() || !sim.display_problem().empty()) {
    *why = "SSD0323 simulator objects: " + (sim.errors().empty() ? sim.display_problem() : sim.errors().front());
    return false;
  }
  const std::vector<uint8_t> v = sim.visible();
  grey->assign(128 * 64, 0);
  for (size_t i = 0; i < grey->size(); ++i) (*grey)[i] = static_cast<uint8_t>(i % 2 ? v[i / 2] & 15 : v[i / 2] >> 4);
  *why = std::to_string(bytes) + " bytes in " + std::to_string(writes) + " writes";
  return true;
}

template <int Which>
int oled_scene(const Args& a, std::string* why) {
  namespace S1 = fw::scenes::oled_sphere;
  namespace S2 = fw::scenes::oled_torus;
  const fixel::Scene& scene = Which == 0 ? S1::kScene : S2::kScene;
  const uint32_t verts = Which == 0 ? S1::kVertexCount : S2::kVertexCount;
  const uint32_t tris = Which == 0 ? S1::kTriangleCount : S2::kTriangleCount;
  static_assert(S1::kWidth == 128 && S1::kHeight == 64 && S2::kWidth == 128 && S2::kHeight == 64, "OLED size");
  static_assert(S1::kFormat == S2::kFormat && S1::kDither == S2::kDither, "same target");
  namespace S = fw::scenes::oled_sphere;
  const HostFrame hf =
      host_render(scene, S::kWidth, S::kHeight, S::kFormat, S::kDither, verts, tris, fw::app::kOledMaxActive);
  if (!host_ok(hf, why)) return 1;
  std::vector<uint8_t> want(128 * 64);
  for (int i = 0; i < 128 * 64; ++i) {
    const uint8_t b = hf.bytes[static_cast<size_t>(i / 2)];
    want[static_cast<size_t>(i)] = static_cast<uint8_t>(i % 2 ? b & 15 : b >> 4);
  }
  std::vector<uint8_t> got;
  std::string out;
  if (!oled_screen(a, &got, why, &out)) return 1;
  if (!check_stats(out, "oled", hf.stats, why)) return 1;
  std::string w;
  if (!compare_exact(got, want, 128, &w)) {
    *why = "QEMU OLED vs host render: " + w;
    return 1;
  }
  std::vector<uint8_t> sim;
  std::string traffic;
  if (!replay_ssd0323(out, &sim, &traffic)) {
    *why = traffic;
    return 1;
  }
  if (!compare_exact(sim, got, 128, &w)) {
    *why = "SSD0323 simulator vs QEMU OLED, same bytes: " + w;
    return 1;
  }
  *why = "QEMU OLED == host render == SSD0323 simulator fed the guest's " + traffic + "; " + w + ", " +
         std::to_string(hf.stats.pixels_covered) + " covered";
  return check_memory(out, why) ? 0 : 1;
}

int lcd_scene(const Args& a, std::string* why) {
  namespace S = fw::scenes::lcd_scene;
  const HostFrame hf = host_render(S::kScene, S::kWidth, S::kHeight, S::kFormat, S::kDither, S::kVertexCount,
                                   S::kTriangleCount, fw::app::kLcdMaxActive);
  if (!host_ok(hf, why)) return 1;
  std::vector<uint16_t> want(static_cast<size_t>(S::kWidth * S::kHeight));
  for (size_t i = 0; i < want.size(); ++i)
    want[i] = static_cast<uint16_t>(hf.bytes[2 * i] | (hf.bytes[2 * i + 1] << 8));  // rgb565_le
  std::vector<uint16_t> got;
  std::string out;
  if (!lcd_screen(a, S::kWidth, S::kHeight, &got, why, &out)) return 1;
  if (!check_stats(out, "lcd", hf.stats, why)) return 1;
  if (!compare_exact(got, want, S::kWidth, why)) return 1;
  *why += "; " + std::to_string(hf.stats.pixels_covered) + " covered";
  return check_memory(out, why) ? 0 : 1;
}

int lines_scene(const Args& a, std::string* why) {
  namespace S = fw::scenes::s1_sphere;
  std::string out;
  if (!run_to_exit(a, a.get("machine", "microbit"), {}, 0, &out, why)) return 1;
  std::string summary;
  // --modes gouraud: a guest built without Phong (fixel/config.hpp) renders Gouraud only.
  const std::string modes = a.get("modes", "gouraud,phong");
  for (auto mode : {Shading::gouraud, Shading::phong}) {
    const std::string name = mode == Shading::gouraud ? "gouraud" : "phong";
    if (modes.find(name) == std::string::npos) {  // compiled out: the guest must report the refusal
      const std::string want = "FIXEL REFUSED " + name + ": shading mode " + name + " is compiled out";
      if (out.find(want) == std::string::npos) {
        *why = name + ": no \"" + want + "\" line from the guest";
        return 1;
      }
      summary += (summary.empty() ? "" : "; ") + name + " refused";
      continue;
    }
    const HostFrame hf = host_render(S::scene_with(mode), S::kWidth, S::kHeight, S::kFormat, S::kDither, S::kVertexCount,
                                     S::kTriangleCount, fw::app::kLinesMaxActive);
    if (!host_ok(hf, why)) return 1;
    std::vector<uint8_t> got;
    if (!frame_from_lines(out, name, S::kWidth, S::kHeight, 2, &got, why)) return 1;
    if (!check_stats(out, name, hf.stats, why)) return 1;
    std::string w;
    if (!compare_exact(got, hf.bytes, S::kWidth * 2, &w)) {
      *why = name + ": " + w + " (byte positions)";
      return 1;
    }
    summary += (summary.empty() ? "" : "; ") + name + " identical (" + std::to_string(hf.stats.pixels_covered) + " covered)";
  }
  if (modes.find("gouraud") == std::string::npos && modes.find("phong") == std::string::npos) {
    *why = "--modes " + modes + " names neither gouraud nor phong";
    return 1;
  }
  *why = summary;
  // --ram-limit: the micro:bit's 16 KiB budget on a board with more RAM (riscv32 virt).
  return check_memory(out, why, std::stol(a.get("ram-limit", "0"))) ? 0 : 1;
}

int bench(const Args& a, std::string* why) {
  namespace S = fw::scenes::s1_sphere;
  std::string out;
  if (!run_to_exit(a, a.get("machine", "mps2-an385"), {"-icount", "shift=0"}, 0, &out, why)) return 1;
  std::ostringstream summary;
  summary << a.get("label", "") << " S1 240x240:";
  struct Case {
    Shading mode;
    bool affine;  // RenderTarget::affine (screen-linear Gouraud colours)
    const char* name;
  };
  for (const Case& c : {Case{Shading::flat, false, "flat"}, Case{Shading::gouraud, false, "gouraud"},
                        Case{Shading::gouraud, true, "gouraud-affine"}, Case{Shading::phong, false, "phong"}}) {
    const std::string name = c.name;
    const Scene& scene = S::scene_with(c.mode);
    const auto limits = fw::scene_limits(S::kWidth, S::kHeight, S::kFormat, S::kObjectCount, S::kVertexCount, S::kTriangleCount,
                                         fw::app::kBenchMaxActive);
    std::vector<uint8_t> arena(Renderer::arena_bytes(limits));
    Renderer r(limits, arena.data(), arena.size());
    ChecksumSink sum;
    RenderStats st;
    auto target = fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither);
    target.affine = c.affine;
    if (!r.render(scene, target, sum, &st)) {
      *why = "host render failed";
      return 1;
    }
    const std::string key = "FIXEL BENCH mode=" + name + " ";
    const size_t p = out.find(key);
    if (p == std::string::npos) {
      *why = "no " + key + "line: " + tail(out);
      return 1;
    }
    const std::string l = out.substr(p, out.find('\n', p) - p);
    long instr = 0, covered = 0, hash = 0, wrapped = 1;
    line_value(l, "instructions", &instr);
    line_value(l, "pixels_covered", &covered);
    line_value(l, "hash", &hash);
    line_value(l, "wrapped", &wrapped);
    if (wrapped || covered != static_cast<long>(st.pixels_covered) || static_cast<uint32_t>(hash) != sum.hash()) {
      *why = name + ": guest frame differs from the host's: " + l + " (host covered=" +
             std::to_string(st.pixels_covered) + " hash=" + std::to_string(sum.hash()) + ")";
      return 1;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, " %s %ld instr/frame = %.1f instr/covered px (%ld px, frame bit-exact);",
                  name.c_str(), instr, static_cast<double>(instr) / static_cast<double>(covered), covered);
    summary << buf;
  }
  const size_t p = out.find("FIXEL BENCH lighting ");
  if (p != std::string::npos) {
    const std::string l = out.substr(p, out.find('\n', p) - p);
    long n = 0, instr = 0;
    line_value(l, "evaluations", &n);
    line_value(l, "instructions", &instr);
    if (n > 0) {
      char buf[96];
      std::snprintf(buf, sizeof buf, " lighting %.1f instr/evaluation (fixel::shade)", static_cast<double>(instr) / n);
      summary << buf;
    }
  }
  *why = summary.str();
  return 0;
}

// The generated header against host_sim itself: host_sim loads the same scene
// JSON and converts it (make_core_scene) exactly as `fixel-sim render` does;
// its frame must equal the frame rendered from the generated constants, in
// every shading mode. So the firmware's pictures equal fixel-sim's. No QEMU.
template <class Frame>
bool same_as_fixel_sim(const std::string& json, const Frame& render_generated, std::string* why) {
  try {
    const auto ls = host::load_scene_and_meshes(json);
    for (auto mode : {Shading::flat, Shading::gouraud, Shading::phong}) {
      host::LoadedScene l2 = ls;
      host::override_shading(l2.scene, mode == Shading::flat      ? host::ShadingSpec::flat
                                       : mode == Shading::gouraud ? host::ShadingSpec::gouraud
                                                                  : host::ShadingSpec::phong);
      const auto cs = host::make_core_scene(l2, l2.scene.format);
      host::CoreFrame cf(*cs);
      const RenderStats st = cf.render(cs->scene.background);
      const HostFrame hf = render_generated(mode);
      if (!host_ok(hf, why)) return false;
      std::string w;
      if (st.pixels_covered != hf.stats.pixels_covered || !compare_exact(cf.pixels(), hf.bytes, 1, &w)) {
        *why = json + ": generated data renders differently from host_sim's conversion (" + w + ")";
        return false;
      }
    }
  } catch (const std::exception& e) {
    *why = json + ": " + e.what();
    return false;
  }
  return true;
}

int scenegen_matches(const Args& a, std::string* why) {
  const std::string dir = a.get("scenes");
  auto gen = [](const Scene& (*with)(Shading), uint16_t w, uint16_t h, PixelFormat f, bool d, uint32_t v, uint32_t t) {
    return [=](Shading m) { return host_render(with(m), w, h, f, d, v, t, 254); };
  };
  using namespace fw::scenes;
  struct Item {
    const char* file;
    std::function<HostFrame(Shading)> render;
  } items[] = {
      {"s1-sphere.json", gen(s1_sphere::scene_with, s1_sphere::kWidth, s1_sphere::kHeight, s1_sphere::kFormat,
                             s1_sphere::kDither, s1_sphere::kVertexCount, s1_sphere::kTriangleCount)},
      {"oled-sphere.json", gen(oled_sphere::scene_with, oled_sphere::kWidth, oled_sphere::kHeight, oled_sphere::kFormat,
                               oled_sphere::kDither, oled_sphere::kVertexCount, oled_sphere::kTriangleCount)},
      {"lcd-scene.json", gen(lcd_scene::scene_with, lcd_scene::kWidth, lcd_scene::kHeight, lcd_scene::kFormat,
                             lcd_scene::kDither, lcd_scene::kVertexCount, lcd_scene::kTriangleCount)},
  };
  const std::string only = a.get("only");  // a comma-separated subset, for debugging
  std::string done;
  for (const auto& it : items) {
    if (!only.empty() && only.find(it.file) == std::string::npos) continue;
    if (!same_as_fixel_sim(dir + "/" + it.file, it.render, why)) return 1;
    done += std::string(done.empty() ? "" : ", ") + it.file;
  }
  // The S1 the firmware renders is host_sim's own S1 (host_sim/scenes/s1-sphere.json).
  const std::string s1 = a.get("s1");
  if (!s1.empty() && (only.empty() || only.find("s1-sphere.json") != std::string::npos)) {
    if (!same_as_fixel_sim(s1, items[0].render, why)) return 1;
    done += ", " + s1;
  }
  *why = done + ": generated constants render identically to host_sim's own conversion, flat/gouraud/phong";
  return 0;
}

}  // namespace

void add_scene_cases(std::map<std::string, Case>* m) {
  (*m)["scenegen-matches-fixel-sim"] = scenegen_matches;
  (*m)["oled-scene"] = oled_scene<0>;
  (*m)["oled-torus"] = oled_scene<1>;
  (*m)["lcd-scene"] = lcd_scene;
  (*m)["lines-scene"] = lines_scene;
  (*m)["bench"] = bench;
}

#else

void add_scene_cases(std::map<std::string, Case>* m) {
  for (const char* n : {"oled-scene", "oled-torus", "lcd-scene", "lines-scene", "bench", "scenegen-matches-fixel-sim"})
    (*m)[n] = [](const Args&, std::string* why) {
      *why = "no generated scene data in this build (FIXEL_FIRMWARE=OFF)";
      return kSkip;
    };
}

#endif

}  // namespace fixel::qemu
