// fixel-show --board B --scene S [--frames N | --spin] [--sim]
// Renders a scene file to a board of boards/boards.json on a Linux host, line
// by line straight into the panel driver, and reports frames per second and
// the split between render time and transfer time (time spent inside the
// panel's line sink), plus bytes on the wire per frame against the minimum.
// --sim runs the same driver on the board's device simulators instead of the
// hardware (and checks that the glass shows exactly the rendered frame). The
// host's frame rate says nothing about a device, so --sim reports instead the
// board's MCU estimate (boards.json "mcu": cpu, mhz, bus_hz; src/estimate.hpp:
// one frame on the emulated core under QEMU), or says that the board names no MCU.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "common/board_desc.hpp"
#include "fixel/renderer.hpp"
#include "model/errors.hpp"
#include "model/fixed_convert.hpp"
#include "show/real_board.hpp"
#include "show/simulated_board.hpp"
#include "src/core_scene.hpp"
#include "src/estimate.hpp"
#include "src/renderers.hpp"

using namespace fixel;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<bool> g_stop{false};

// Forwards to the panel and measures the time spent in it (the transfer).
class TimedSink final : public LineSink {
 public:
  explicit TimedSink(LineSink& inner) : inner_(inner) {}
  bool begin_frame(const FrameInfo& i) noexcept override { return timed([&] { return inner_.begin_frame(i); }); }
  bool write_lines(uint16_t y, uint16_t n, const uint8_t* d) noexcept override { return timed([&] { return inner_.write_lines(y, n, d); }); }
  void end_frame(bool ok) noexcept override { timed([&] { inner_.end_frame(ok); return true; }); }
  double seconds = 0;

 private:
  template <class F>
  bool timed(F f) {
    const auto t0 = Clock::now();
    const bool r = f();
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }
  LineSink& inner_;
};

// Turns every object about the world Y axis by `a` radians from its original pose.
void spin(host::CoreScene& cs, const std::vector<Mat4<Q16_16>>& original, double a) {
  const double c = std::cos(a), s = std::sin(a);
  const double ry[3][3] = {{c, 0, s}, {0, 1, 0}, {-s, 0, c}};
  for (size_t i = 0; i < cs.objects.size(); ++i) {
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 4; ++k) {
        double v = 0;
        for (int j = 0; j < 3; ++j) v += ry[r][j] * to_double(original[i].m[j][k]);
        cs.objects[i].model.m[r][k] = to_fixed_sat<Q16_16>(v);
      }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fixel-show: render a scene to a real (or simulated) display and report fps"};
  std::string board_name, scene_path, boards_path = boards::default_boards_path();
  int frames = 100;
  bool spin_forever = false, sim = false, list = false;
  app.add_option("--board", board_name, "board name from boards.json (see --list)");
  app.add_option("--scene", scene_path, "scene JSON file (host_sim/README.md)");
  app.add_option("--frames", frames, "frames to render")->check(CLI::Range(1, 1000000));
  app.add_flag("--spin", spin_forever, "turn the scene and run until Ctrl-C");
  app.add_flag("--sim", sim, "use the board's device simulators instead of the hardware");
  app.add_option("--boards-file", boards_path, "board table (default: the shipped boards.json or $FIXEL_BOARDS)");
  app.add_flag("--list", list, "list the boards and exit");
  app.footer("Examples:\n  fixel-show --board rpi-st7789-240x240 --scene host_sim/scenes/s1-sphere.json --spin\n"
             "  fixel-show --board ft232h-ili9341 --scene host_sim/scenes/default.json --frames 200\n"
             "  fixel-show --board linux-fbdev --scene host_sim/scenes/default.json --sim --frames 10");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // Bad input is exit 2, as in fixel-sim (CLI11's own codes are 105, 106, ...).
    std::fprintf(stderr, "fixel-show: %s (fixel-show --help)\n", e.what());
    return 2;
  }
  try {
    const auto table = boards::load_boards(boards_path);
    if (list) {
      for (const auto& [n, d] : table) std::printf("%-26s %-8s %s\n", n.c_str(), d.transport.c_str(), d.description.c_str());
      return 0;
    }
    auto names = [&] {
      std::string n;
      for (const auto& b : table) n += (n.empty() ? "" : ", ") + b.first;
      return n;
    };
    if (board_name.empty() || scene_path.empty())
      throw boards::BoardError(std::string(board_name.empty() ? "--board" : "--scene") +
                               " is required (boards: " + names() + ")");
    const auto it = table.find(board_name);
    if (it == table.end()) throw boards::BoardError("unknown board '" + board_name + "' (boards: " + names() + ")");
    const boards::BoardDesc& d = it->second;

    std::unique_ptr<boards::RealBoard> real;
    std::unique_ptr<boards::SimulatedBoard> simb;
    if (sim) simb = boards::make_simulated_board(d);
    else real = boards::open_real_board(d);
    display::Panel& panel = sim ? simb->panel() : real->panel();
    if (sim && panel.init() != display::BusStatus::ok) throw boards::BoardError("simulated panel init failed");

    host::LoadedScene ls = host::load_scene_and_meshes(scene_path);
    ls.scene.width = panel.width();
    ls.scene.height = panel.height();
    ls.scene.format = panel.format();
    auto cs = host::make_core_scene(ls, panel.format());
    std::vector<uint8_t> arena(Renderer::arena_bytes(cs->limits));
    Renderer renderer(cs->limits, arena.data(), arena.size());
    if (!renderer.ok()) throw boards::BoardError("renderer arena too small");
    std::vector<Mat4<Q16_16>> original;
    for (const auto& o : cs->objects) original.push_back(o.model);

    std::signal(SIGINT, [](int) { g_stop = true; });
    TimedSink timed(panel);
    const uint64_t wire0 = sim ? simb->wire_bytes() : real->wire_bytes();
    const auto t0 = Clock::now();
    int done = 0, failed = 0;
    for (int f = 0; (spin_forever || f < frames) && !g_stop; ++f) {
      if (spin_forever) spin(*cs, original, f * (2 * M_PI / 120));
      RenderStats st{};
      if (!renderer.render(cs->scene, cs->target, timed, &st)) {
        if (st.failed_limit != FrameLimit::sink) {  // the scene or limits: no frame will do
          char why[160];
          describe_failure(st, why, sizeof why);
          std::fprintf(stderr, "fixel-show: frame incomplete: %s\n", why);
          return 3;
        }
        ++failed;
        std::fprintf(stderr, "frame %d failed: %s %s\n", f, display::bus_status_name(panel.last_status()),
                     sim ? "" : real->last_error().c_str());
        if (!sim && !real->recover()) throw boards::BoardError("the display is gone: " + real->last_error());
        continue;
      }
      ++done;
    }
    const double total = std::chrono::duration<double>(Clock::now() - t0).count();
    const double per = done ? total / done : 0, xfer = done ? timed.seconds / done : 0;
    const uint64_t wire = (sim ? simb->wire_bytes() : real->wire_bytes()) - wire0;
    const uint64_t minimum = uint64_t(line_bytes(panel.format(), panel.width())) * panel.height();
    if (!sim) {
      std::printf("board %s (%s), %ux%u %s: %d frames (%d failed) in %.3f s = %.1f fps\n", d.name.c_str(),
                  d.transport.c_str(), panel.width(), panel.height(), pixel_format_name(panel.format()), done, failed,
                  total, done / (total > 0 ? total : 1));
      std::printf("per frame: render %.3f ms (%.0f %%), transfer %.3f ms (%.0f %%)\n", (per - xfer) * 1e3,
                  per > 0 ? 100 * (per - xfer) / per : 0, xfer * 1e3, per > 0 ? 100 * xfer / per : 0);
    } else {
      std::printf("board %s (%s, simulated), %ux%u %s: %d frames (%d failed) through the simulated panel\n",
                  d.name.c_str(), d.transport.c_str(), panel.width(), panel.height(),
                  pixel_format_name(panel.format()), done, failed);
    }
    int estimate_status = 0;
    if (sim && d.mcu_cpu.empty()) {
      std::printf("board %s names no MCU (boards.json \"mcu\": cpu, mhz, bus_hz): no device frame rate; "
                  "this host ran %.1f fps, which is not the device's\n",
                  d.name.c_str(), done / (total > 0 ? total : 1));
    } else if (sim) {
      host::EstimateRequest er;
      if (!host::parse_estimate_cpu(d.mcu_cpu, er.cpu))
        throw boards::BoardError("boards." + d.name + ".mcu.cpu: unknown core '" + d.mcu_cpu +
                                 "' (known: " + host::estimate_cpu_list() + ")");
      er.mhz = d.mcu_mhz;
      er.bus_mhz = d.mcu_bus_hz / 1e6;
      for (size_t i = 0; i < cs->objects.size(); ++i) cs->objects[i].model = original[i];  // the scene's own pose
      try {
        const host::Estimate e = host::run_estimate(*cs, er);
        std::ostringstream report;
        host::print_estimate(report, scene_path, *cs, er, e);
        std::fputs(report.str().c_str(), stdout);
      } catch (const host::ToolMissing& e) {
        std::fprintf(stderr, "fixel-show: no device estimate: %s\n", e.what());
        estimate_status = 4;
      } catch (const host::FrameDiffers& e) {
        std::fprintf(stderr, "fixel-show: no device estimate: %s\n", e.what());
        estimate_status = 1;
      }
    }
    if (wire && done)
      std::printf("wire: %.0f bytes per frame, minimum %llu (pixels only), overhead %.3f %%\n", double(wire) / done,
                  (unsigned long long)minimum, 100.0 * (double(wire) / done - double(minimum)) / double(minimum));
    if (sim) {
      for (const auto& e : simb->errors()) std::fprintf(stderr, "simulator: %s\n", e.c_str());
      if (!simb->display_problem().empty()) std::fprintf(stderr, "simulator: panel %s\n", simb->display_problem().c_str());
      if (!simb->errors().empty() || !simb->display_problem().empty()) return 1;
    }
    return failed ? 1 : estimate_status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fixel-show: %s\n", e.what());
    return 2;
  }
}
