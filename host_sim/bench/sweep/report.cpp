// PERFORMANCE.md generation (report.hpp). Every figure comes from the result files; nothing
// here is a hard-coded measurement.
#include "sweep/report.hpp"

#include "sweep/peers.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fixel::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool load(const fs::path& p, json& out) {
  std::ifstream f(p);
  if (!f) return false;
  out = json::parse(f, nullptr, false);
  return !out.is_discarded();
}

std::string num(double v, int prec = 1) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}

std::string big(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.0f", v);
  std::string s = b, r;
  int n = 0;
  for (auto it = s.rbegin(); it != s.rend(); ++it) {
    if (n && n % 3 == 0 && *it != '-') r.insert(r.begin(), ',');
    r.insert(r.begin(), *it);
    ++n;
  }
  return r;
}

const json* find_point(const json& sweeps, const std::string& sweep, const std::string& mode, double x) {
  if (!sweeps.contains(sweep)) return nullptr;
  for (const auto& m : sweeps[sweep])
    if (m["shading"] == mode)
      for (const auto& p : m["points"])
        if (std::fabs(p["x"].get<double>() - x) < 0.5) return &p;
  return nullptr;
}

// fixel's instructions per input triangle on the peers' sphere, beside theirs (peers.hpp).
void per_triangle_section(std::ostream& o, const json& si, const std::string& img) {
  o << "\nPer input triangle on the " << big(kPeerSphereTriangles)
    << "-triangle sphere, against the peers' figures counted the same way (Gouraud) and the target of "
    << big(kTargetPerTriangle) << ". Chart: `per-triangle-ir.png`.\n\n";
  o << "![per-triangle cost](" << img << "per-triangle-ir.png)\n\n| renderer | instructions per triangle |\n| --- | ---: |\n";
  for (const char* mode : {"flat", "gouraud", "phong"})
    if (const json* p = find_point(si, "triangles", mode, kPeerSphereTriangles))
      o << "| fixel " << mode << " | " << big((*p)["instructions_per_triangle"]) << " |\n";
  for (const auto& peer : kPeersPerTriangle)
    o << "| " << peer.name << " gouraud | " << big(peer.instructions_per_triangle) << " |\n";
}

void sweep_tables(std::ostream& o, const json& ir, const json& ns, const std::string& img) {
  const json empty = json::object();
  const json& si = ir.contains("sweeps") ? ir["sweeps"] : empty;
  const json& sn = ns.contains("sweeps") ? ns["sweeps"] : empty;
  const char* names[] = {"resolution", "triangles", "lights"};
  const char* what[] = {"S1's sphere (48 x 24, 2208 triangles) at 120^2 .. 960^2",
                        "UV spheres of 100 .. 65k triangles at 240 x 240 (65534 is the most the core renders per frame)",
                        "S1 at 240 x 240 with 1, 2, 4 and 8 directional lights"};
  for (int k = 0; k < 3; ++k) {
    const std::string name = names[k];
    const json& src = si.contains(name) ? si : sn;
    if (!src.contains(name)) continue;
    o << "\n### " << name << " sweep\n\n" << what[k] << ". ";
    o << "Chart: `" << name << "-ir.png` (instructions, callgrind) and `" << name << "-ns.png` (wall clock).\n\n";
    o << "![" << name << " sweep](" << img << name << (si.contains(name) ? "-ir" : "-ns") << ".png)\n\n";
    o << "| shading | x | side | triangles | covered px | ram_bytes | instructions/frame | per covered px | per triangle | float/fixed (wall) |\n";
    o << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const auto& m : src[name]) {
      const std::string mode = m["shading"];
      for (const auto& p : m["points"]) {
        const double x = p["x"];
        const json* pi = find_point(si, name, mode, x);
        const json* pn = find_point(sn, name, mode, x);
        o << "| " << mode << " | " << big(x) << " | " << p["side"].get<int>() << " | " << big(p["triangles_in"].get<double>())
          << " | " << big(p["pixels_covered"].get<double>()) << " | " << big(p["ram_bytes"].get<double>()) << " | ";
        if (pi) o << big((*pi)["instructions"]) << " | " << num((*pi)["instructions_per_pixel"]) << " | "
                  << num((*pi)["instructions_per_triangle"]) << " | ";
        else o << "- | - | - | ";
        if (pn && pn->contains("float_over_fixed")) o << num((*pn)["float_over_fixed"], 2) << " |\n";
        else o << "- |\n";
      }
    }
    o << "\nGrowth (least-squares slope of log cost over log x; 1 = linear):";
    for (const auto& m : src[name]) o << " " << m["shading"].get<std::string>() << " " << num(m["growth_exponent"], 2) << ";";
    o << " measured on " << (si.contains(name) ? "instructions" : "wall clock") << ".\n";
    if (name == "triangles" && si.contains(name)) per_triangle_section(o, si, img);
  }
}


// The Cortex-M table from the firmware bench harness's lines (tests/qemu, case bench), as
// run-benchmarks.sh collects them into qemu-icount.txt:
//   PASS bench: <label> S1 240x240: flat <n> instr/frame = <x> instr/covered px (<px> px, ...); ...
//   ... lighting <y> instr/evaluation (fixel::shade)
// The bench harness's frames, in its order (firmware/bench/bench.cpp).
constexpr const char* kQemuModes[] = {"flat", "gouraud", "gouraud-affine", "phong"};

void qemu_section(std::ostream& o, const fs::path& file) {
  std::ifstream q(file);
  struct Col {
    std::string label;
    std::map<std::string, std::pair<std::string, std::string>> mode;  // per px, per frame
    std::string lighting;
    std::string covered;
  };
  std::vector<Col> cols;
  std::string line;
  const std::string head = "PASS bench: ";
  while (q && std::getline(q, line)) {
    if (line.rfind(head, 0) != 0) continue;
    Col c;
    c.label = line.substr(head.size(), line.find(' ', head.size()) - head.size());
    for (const char* md : kQemuModes) {
      const size_t at = line.find(std::string(" ") + md + " ");
      if (at == std::string::npos) continue;
      double frame = 0, per_px = 0, px = 0;
      if (std::sscanf(line.c_str() + at + 1 + std::strlen(md), " %lf instr/frame = %lf instr/covered px (%lf px", &frame,
                      &per_px, &px) != 3)
        continue;
      c.mode[md] = {num(per_px), big(frame)};
      c.covered = big(px);
    }
    const size_t at = line.find(" lighting ");
    double per_eval = 0;
    if (at != std::string::npos && std::sscanf(line.c_str() + at, " lighting %lf instr/evaluation", &per_eval) == 1)
      c.lighting = num(per_eval);
    if (!c.mode.empty()) cols.push_back(c);
  }
  if (cols.empty()) {
    o << "\n### Cortex-M\n\nInstruction counts on Cortex-M0/M3/M4 (QEMU `-icount shift=0`, mps2-an385/an386) are in\n"
         "firmware/README.md; `run-benchmarks.sh BUILD_DIR QEMU_BUILD_DIR` collects them into this file.\n";
    return;
  }
  o << "\n### Cortex-M and RV32IMC (QEMU `-icount shift=0`, firmware bench harness on mps2-an385 / an386 and "
       "riscv32 virt)\n\n"
       "S1 at 240 x 240 RGB565, whole frame: instructions per covered pixel (per frame in brackets);\n"
       "each frame's hash and pixel count equal the host's (tests/qemu, case bench). M0 code\n"
       "runs on the AN385's Cortex-M3 model: QEMU counts instructions, not cycles. RV32IMC code runs\n"
       "on qemu-system-riscv32 -M virt, counted with the instret CSR. gouraud-affine\n"
       "is the Gouraud frame with RenderTarget::affine (screen-linear colours: the same span loop, with\n"
       "a denominator that is constant over each triangle).\n\n| mode |";
  for (const auto& c : cols) o << " " << c.label << " |";
  o << "\n| --- |";
  for (size_t i = 0; i < cols.size(); ++i) o << " ---: |";
  o << "\n";
  for (const char* md : kQemuModes) {
    o << "| " << md << " |";
    for (const auto& c : cols) {
      const auto it = c.mode.find(md);
      o << " " << (it == c.mode.end() ? std::string("-") : it->second.first + " (" + it->second.second + ")") << " |";
    }
    o << "\n";
  }
  o << "| one fixel::shade() call |";
  for (const auto& c : cols) o << " " << (c.lighting.empty() ? std::string("-") : c.lighting) << " |";
  o << "\n\nCovered pixels: " << cols.front().covered << ".\n";
}
}  // namespace

void write_report(const std::string& results, const std::string& out, const std::string& command,
                  const std::string& image_prefix) {
  const fs::path dir(results);
  json ir, ns, micro;
  const bool have_ir = load(dir / "sweep-ir.json", ir), have_ns = load(dir / "sweep-ns.json", ns);
  const bool have_micro = load(dir / "microbench.json", micro);
  if (!have_ir && !have_ns && !have_micro) throw std::runtime_error("no results in " + results);
  std::ostringstream o;
  o << "<!-- Generated by host_sim/bench/run-benchmarks.sh (fixel-sweep --report); do not edit by hand. -->\n";
  o << "## Performance\n\n";
  o << "Regenerate with `" << command << "`. Host figures: x86-64, g++ -O2. Instruction counts are\n"
       "callgrind's (deterministic); wall-clock time appears only as the ratio float/fixed measured in\n"
       "the same run (the double reference renders the same scene, same coverage).\n";

  if (have_ir) {
    o << "\n### S1 (240 x 240, 48 x 24 sphere, one directional light, infinite viewer), whole frame\n\n";
    o << "| mode | instructions per covered pixel | per triangle | covered pixels | target |\n| --- | ---: | ---: | ---: | --- |\n";
    for (const char* mode : {"flat", "gouraud", "phong"}) {
      const json* p = find_point(ir["sweeps"], "resolution", mode, 240.0 * 240.0);
      if (!p) continue;
      const std::string goal = std::string(mode) == "gouraud" ? "<= 110" : std::string(mode) == "phong" ? "<= 180" : "-";
      o << "| " << mode << " | " << num((*p)["instructions_per_pixel"]) << " | " << num((*p)["instructions_per_triangle"])
        << " | " << big((*p)["pixels_covered"]) << " | " << goal << " |\n";
    }
    o << "\nPeers on the same scene, counted the same way (flat / Gouraud / Phong): " << kPeersS1Text << ".\n";
  }
  sweep_tables(o, ir, ns, image_prefix);

  if (have_micro && micro.contains("benchmarks")) {
    // Wall-clock time only as a ratio: every figure is in units of one double-precision
    // reference lighting evaluation (Phong, one directional light) measured in the same run.
    // (Counters are stored in seconds per pixel or triangle; cpu_time in ns.)
    double unit = 0;
    for (const auto& b : micro["benchmarks"])
      if (b["name"] == "BM_shade_reference/phong_dir1") unit = b["cpu_time"];
    o << "\n### Microbenchmarks (Google Benchmark)\n\n";
    if (unit > 0) {
      o << "CPU time in units of one double-reference lighting evaluation (`BM_shade_reference/phong_dir1`,\n"
           "same run); per-pixel and per-triangle figures likewise.\n\n";
      o << "| benchmark | per iteration | per pixel | per triangle |\n| --- | ---: | ---: | ---: |\n";
      for (const auto& b : micro["benchmarks"]) {
        if (b.value("run_type", "iteration") != "iteration") continue;
        o << "| " << b["name"].get<std::string>() << " | " << num(b["cpu_time"].get<double>() / unit, 2) << " | "
          << (b.contains("ns_per_pixel") ? num(b["ns_per_pixel"].get<double>() * 1e9 / unit, 3) : std::string("-")) << " | "
          << (b.contains("ns_per_triangle") ? num(b["ns_per_triangle"].get<double>() * 1e9 / unit, 2) : std::string("-"))
          << " |\n";
      }
    }
  }

  qemu_section(o, dir / "qemu-icount.txt");
  std::ofstream f(out);
  if (!f) throw std::runtime_error("cannot write " + out);
  f << o.str();
}

}  // namespace fixel::bench
