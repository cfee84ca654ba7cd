// fixel-sweep: how the cost of a frame grows with the screen, the mesh, the shading mode and
// the number of lights. Each sweep changes one parameter of S1 (sweep_scene.hpp),
// prints a table, and writes <out>/sweep.json and one log-log chart per sweep
// (<out>/<sweep>-ns.png for wall-clock time, <out>/<sweep>-ir.png for instruction counts).
//
// Two kinds of figure, never mixed:
//  - wall clock (default): the fixed core and the double reference render the same scene in
//    the same run; ns are machine-dependent, the float/fixed ratio is what to quote;
//  - instructions (run under `valgrind --tool=callgrind --callgrind-out-file=P.%p` with
//    --callgrind-prefix P): exactly one frame of the fixed core is counted per point
//    (CALLGRIND_ZERO_STATS before, CALLGRIND_DUMP_STATS_AT after; the tool reads the dump),
//    giving deterministic instructions per frame, per covered pixel and per triangle.
#include <valgrind/callgrind.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/errors.hpp"
#include "src/core_scene.hpp"
#include "sweep/loglog_plot.hpp"
#include "sweep/peers.hpp"
#include "sweep/report.hpp"
#include "sweep/sweep_scene.hpp"

namespace fixel::bench {
namespace {

using Clock = std::chrono::steady_clock;

struct Result {
  SweepPoint p;
  double x = 0;  // the swept value
  long triangles = 0, drawn = 0, covered = 0, ram = 0;
  double fixed_ns = 0, float_ns = 0;  // best of the frames
  double ir = 0;                      // instructions of one fixed frame (callgrind)
};

struct Options {
  std::string out = "sweep-out";
  std::vector<std::string> sweeps = {"resolution", "triangles", "lights"};
  int frames = 5;
  bool quick = false, no_float = false;
  std::string callgrind_prefix;
  std::string report, report_out = "PERFORMANCE.md", report_command = "host_sim/bench/run-benchmarks.sh";
  std::string image_prefix = "host_sim/bench/results/";  // charts as linked from the README
};

double best_ns(host::FrameLoop& loop, int frames) {
  loop.frame();  // warm-up
  double best = INFINITY;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    loop.frame();
    best = std::min(best, std::chrono::duration<double, std::nano>(Clock::now() - t0).count());
  }
  return best;
}

// Instructions of the last client-request dump, read back from P.<pid>.<n>.
double read_dump(const std::string& prefix, int n) {
  const std::string path = prefix + "." + std::to_string(::getpid()) + "." + std::to_string(n);
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("summary:", 0) == 0) return std::stod(line.substr(8));
  throw std::runtime_error("no callgrind dump " + path + " (run under valgrind --tool=callgrind "
                           "--callgrind-out-file=" + prefix + ".%p)");
}

Result measure(const SweepPoint& p, double x, const Options& o, int& dumps) {
  Result r;
  r.p = p;
  r.x = x;
  const host::LoadedScene ls = make_sweep_scene(p);
  const auto cs = host::make_core_scene(ls, ls.scene.format);
  host::CoreFrame frame(*cs);
  const fixel::RenderStats st = frame.render(cs->scene.background);
  r.triangles = st.triangles_in;
  r.drawn = st.triangles_drawn;
  r.covered = st.pixels_covered;
  r.ram = st.ram_bytes;
  if (!o.callgrind_prefix.empty()) {
    CALLGRIND_ZERO_STATS;
    frame.render(cs->scene.background);
    CALLGRIND_DUMP_STATS_AT("fixel-sweep frame");
    r.ir = read_dump(o.callgrind_prefix, ++dumps);
    return r;
  }
  auto fixed = host::make_fixed_loop(ls, ls.scene.format);
  r.fixed_ns = best_ns(*fixed, o.frames);
  if (!o.no_float) {
    auto ref = host::make_reference_loop(ls);
    r.float_ns = best_ns(*ref, std::max(1, o.frames / 2));
  }
  return r;
}

// Least-squares slope of log y over log x: cost ~ x^slope.
double growth(const std::vector<Result>& rs, double Result::*y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto& r : rs) {
    if (r.*y <= 0 || r.x <= 0) continue;
    const double lx = std::log(r.x), ly = std::log(r.*y);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++n;
  }
  if (n < 2) return 0;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

struct Sweep {
  std::string name, x_label;
  std::vector<std::pair<SweepPoint, double>> points;  // per shading mode below
};

Sweep make_sweep(const std::string& name, bool quick) {
  Sweep s;
  s.name = name;
  SweepPoint base;
  if (name == "resolution") {
    s.x_label = "pixels (side^2)";
    for (int side : quick ? std::vector<int>{60, 120} : std::vector<int>{120, 240, 480, 960}) {
      SweepPoint p = base;
      p.side = side;
      s.points.push_back({p, static_cast<double>(side) * side});
    }
  } else if (name == "triangles") {
    // Up to 65k, not 100k: the core renders at most 65534 triangles per frame (16-bit links).
    // 36,480 is the sphere the peers' per-triangle figures were counted on (peers.hpp).
    s.x_label = "triangles (UV sphere)";
    for (long t : quick ? std::vector<long>{100, 300} : std::vector<long>{100, 300, 1000, 3000, 10000, 36480, 65000}) {
      SweepPoint p = with_triangles(base, t);
      s.points.push_back({p, static_cast<double>(2 * p.segments * (p.rings - 1))});
    }
  } else if (name == "lights") {
    s.x_label = "directional lights";
    for (int n : quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 4, 8}) {
      SweepPoint p = base;
      p.lights = n;
      if (quick) p.side = 60;
      s.points.push_back({p, static_cast<double>(n)});
    }
  } else {
    throw host::InputError("unknown sweep \"" + name + "\" (resolution, triangles, lights)");
  }
  if (quick && name == "triangles")
    for (auto& pt : s.points) pt.first.side = 60;
  return s;
}

void plot(const std::string& path, const Sweep& sw, const std::vector<std::vector<Result>>& per_mode,
          bool instructions) {
  LogLogPlot pl;
  pl.title = "fixel: " + sw.name + " sweep, " + (instructions ? "instructions per frame (callgrind)" : "ns per frame (wall clock)");
  pl.x_label = sw.x_label;
  pl.y_label = instructions ? "instructions / frame" : "ns / frame";
  for (const auto& rs : per_mode) {
    PlotSeries fixed{std::string("fixed ") + host::to_string(rs.front().p.shading), {}, {}};
    PlotSeries ref{std::string("float ") + host::to_string(rs.front().p.shading), {}, {}};
    for (const auto& r : rs) {
      fixed.x.push_back(r.x);
      fixed.y.push_back(instructions ? r.ir : r.fixed_ns);
      ref.x.push_back(r.x);
      ref.y.push_back(r.float_ns);
    }
    pl.series.push_back(fixed);
    if (!instructions && rs.front().float_ns > 0) pl.series.push_back(ref);
  }
  host::write_png(path, pl.draw());
}

// Instructions per input triangle over the triangles sweep, with the peers' figures and the
// target on the sphere they were counted on (peers.hpp), so the gap can be seen.
void plot_per_triangle(const std::string& path, const Sweep& sw, const std::vector<std::vector<Result>>& per_mode) {
  LogLogPlot pl;
  pl.title = "fixel: instructions per input triangle (callgrind) against peers";
  pl.x_label = sw.x_label;
  pl.y_label = "instructions / triangle";
  for (const auto& rs : per_mode) {
    PlotSeries s{std::string("fixel ") + host::to_string(rs.front().p.shading), {}, {}};
    for (const auto& r : rs)
      if (r.triangles > 0) s.x.push_back(r.x), s.y.push_back(r.ir / static_cast<double>(r.triangles));
    pl.series.push_back(s);
  }
  for (const auto& peer : kPeersPerTriangle)
    pl.series.push_back({std::string(peer.name) + " gouraud", {kPeerSphereTriangles}, {peer.instructions_per_triangle}});
  const double x0 = sw.points.front().second, x1 = sw.points.back().second;
  pl.series.push_back({"target", {x0, x1}, {kTargetPerTriangle, kTargetPerTriangle}});
  host::write_png(path, pl.draw());
}

int run(const Options& o) {
  std::filesystem::create_directories(o.out);
  const bool counting = !o.callgrind_prefix.empty();
  if (counting && !RUNNING_ON_VALGRIND)
    throw host::InputError("--callgrind-prefix needs the tool to run under valgrind --tool=callgrind");
  nlohmann::ordered_json js;
  js["kind"] = counting ? "callgrind instructions" : "wall clock ns";
  js["frames"] = o.frames;
  int dumps = 0;
  for (const auto& name : o.sweeps) {
    const Sweep sw = make_sweep(name, o.quick);
    std::vector<std::vector<Result>> per_mode;
    std::cout << "\n" << sw.name << " sweep (" << (counting ? "instructions, one frame" : "ns, best of frames") << ")\n";
    std::cout << std::left << std::setw(9) << "shading" << std::right << std::setw(12) << sw.x_label.substr(0, sw.x_label.find(' '))
              << std::setw(10) << "side" << std::setw(10) << "tris" << std::setw(10) << "covered" << std::setw(8) << "RAM B";
    if (counting) std::cout << std::setw(14) << "Ir/frame" << std::setw(10) << "Ir/px" << std::setw(10) << "Ir/tri\n";
    else std::cout << std::setw(14) << "fixed ns" << std::setw(10) << "ns/px" << std::setw(14) << "float ns" << std::setw(13) << "float/fixed\n";
    for (host::ShadingSpec mode : {host::ShadingSpec::flat, host::ShadingSpec::gouraud, host::ShadingSpec::phong}) {
      std::vector<Result> rs;
      for (auto pt : sw.points) {
        pt.first.shading = mode;
        const Result r = measure(pt.first, pt.second, o, dumps);
        rs.push_back(r);
        std::cout << std::left << std::setw(9) << host::to_string(mode) << std::right << std::setw(12) << static_cast<long>(r.x) << std::setw(10)
                  << r.p.side << std::setw(10) << r.triangles << std::setw(10) << r.covered << std::setw(8) << r.ram
                  << std::fixed << std::setprecision(1);
        if (counting)
          std::cout << std::setw(14) << std::setprecision(0) << r.ir << std::setw(10) << std::setprecision(1)
                    << (r.covered ? r.ir / r.covered : 0) << std::setw(10) << (r.triangles ? r.ir / r.triangles : 0) << "\n";
        else
          std::cout << std::setw(14) << std::setprecision(0) << r.fixed_ns << std::setw(10) << std::setprecision(2)
                    << (r.covered ? r.fixed_ns / r.covered : 0) << std::setw(14) << std::setprecision(0) << r.float_ns
                    << std::setw(12) << std::setprecision(2) << (r.fixed_ns > 0 && r.float_ns > 0 ? r.float_ns / r.fixed_ns : 0)
                    << "\n";
        std::cout.unsetf(std::ios::floatfield);
        std::cout << std::setprecision(6);
      }
      const double g = counting ? growth(rs, &Result::ir) : growth(rs, &Result::fixed_ns);
      std::cout << "  " << host::to_string(mode) << ": cost grows as " << sw.name << "^" << std::setprecision(3) << g << "\n";
      nlohmann::ordered_json jm;
      jm["shading"] = host::to_string(mode);
      jm["growth_exponent"] = g;
      for (const auto& r : rs) {
        nlohmann::ordered_json jp;
        jp["x"] = r.x;
        jp["side"] = r.p.side;
        jp["segments"] = r.p.segments;
        jp["rings"] = r.p.rings;
        jp["lights"] = r.p.lights;
        jp["triangles_in"] = r.triangles;
        jp["triangles_drawn"] = r.drawn;
        jp["pixels_covered"] = r.covered;
        jp["ram_bytes"] = r.ram;
        if (counting) {
          jp["instructions"] = r.ir;
          jp["instructions_per_pixel"] = r.covered ? r.ir / r.covered : 0;
          jp["instructions_per_triangle"] = r.triangles ? r.ir / r.triangles : 0;
        } else {
          jp["fixed_ns"] = r.fixed_ns;
          if (r.float_ns > 0) jp["float_ns"] = r.float_ns, jp["float_over_fixed"] = r.float_ns / r.fixed_ns;
        }
        jm["points"].push_back(jp);
      }
      js["sweeps"][sw.name].push_back(jm);
      per_mode.push_back(rs);
    }
    plot((std::filesystem::path(o.out) / (sw.name + (counting ? "-ir.png" : "-ns.png"))).string(), sw, per_mode, counting);
    if (counting && sw.name == "triangles")
      plot_per_triangle((std::filesystem::path(o.out) / "per-triangle-ir.png").string(), sw, per_mode);
  }
  std::ofstream(std::filesystem::path(o.out) / (counting ? "sweep-ir.json" : "sweep-ns.json")) << js.dump(2) << "\n";
  return 0;
}

}  // namespace
}  // namespace fixel::bench

int main(int argc, char** argv) {
  fixel::bench::Options o;
  CLI::App app{"fixel-sweep: scaling sweeps of the fixed-point renderer (resolution, triangles, lights) x shading"};
  app.add_option("--out", o.out, "output directory for sweep-*.json and the PNG charts");
  app.add_option("--sweep", o.sweeps, "which sweeps: resolution, triangles, lights (default all)");
  app.add_option("--frames", o.frames, "frames timed per point (the best is kept)");
  app.add_flag("--quick", o.quick, "tiny sizes (smoke test)");
  app.add_flag("--no-float", o.no_float, "do not time the double reference");
  app.add_option("--callgrind-prefix", o.callgrind_prefix,
                 "count instructions: run under valgrind --tool=callgrind --callgrind-out-file=PREFIX.%p");
  app.footer("Example:\n  fixel-sweep --out sweep-out\n"
             "  valgrind --tool=callgrind --callgrind-out-file=/tmp/cg.%p fixel-sweep --callgrind-prefix /tmp/cg --out sweep-out");
  app.add_option("--report", o.report, "write the markdown report from the results in this directory instead");
  app.add_option("--report-out", o.report_out, "the report file (with --report)");
  app.add_option("--report-command", o.report_command, "the command the report says regenerates it");
  app.add_option("--image-prefix", o.image_prefix, "path of the charts as the report links them");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!o.report.empty()) {
      fixel::bench::write_report(o.report, o.report_out, o.report_command, o.image_prefix);
      return 0;
    }
    return fixel::bench::run(o);
  } catch (const std::exception& e) {
    std::cerr << "fixel-sweep: error: " << e.what() << "\n";
    return 2;
  }
}
