// See estimate.hpp.
#include "src/estimate.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <unistd.h>

#include "fixel/checksum_sink.hpp"
#include "src/qemu_process.hpp"
#include "src/scene_blob.hpp"

#ifndef FIXEL_FIRMWARE_BUILD_DIR
#define FIXEL_FIRMWARE_BUILD_DIR ""
#endif
#ifndef FIXEL_RP2040_WORK_DIR
#define FIXEL_RP2040_WORK_DIR ""
#endif

namespace fixel::host {
namespace {

struct CpuRun {
  EstimateCpu cpu;
  const char* name;
  const char* qemu;       // program ("" = not QEMU: rp2040js)
  const char* machine;    // -M
  const char* extra;      // more QEMU arguments
  const char* subbuild;   // under the build tree
  const char* package;    // Debian package with the QEMU program
};
// M0 runs as Cortex-M0 (ARMv6-M) code on the mps2-an385 model: QEMU counts instructions
// of that code, not cycles (the AN385's core is an M3 model; ARMv6-M is a subset). M0+ is
// the RP2040 under rp2040js, which counts cycles (run_rp2040).
constexpr CpuRun kRuns[] = {
    {EstimateCpu::cortex_m0plus, "cortex-m0plus", "", "", "", "", ""},
    {EstimateCpu::cortex_m0, "cortex-m0", "qemu-system-arm", "mps2-an385", "", "arm/cortex-m0", "qemu-system-arm"},
    {EstimateCpu::cortex_m3, "cortex-m3", "qemu-system-arm", "mps2-an385", "", "arm/cortex-m3", "qemu-system-arm"},
    {EstimateCpu::cortex_m4, "cortex-m4", "qemu-system-arm", "mps2-an386", "", "arm/cortex-m4", "qemu-system-arm"},
    {EstimateCpu::rv32imc, "rv32imc", "qemu-system-riscv32", "virt", "-bios none -cpu rv32,a=false,f=false,d=false",
     "riscv/rv32imc", "qemu-system-misc"},
};

const CpuRun& run_for(EstimateCpu c) {
  for (const CpuRun& r : kRuns)
    if (r.cpu == c) return r;
  return kRuns[0];
}

std::string find_on_path(const std::string& prog) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    const std::string p = (d.empty() ? "." : d) + "/" + prog;
    if (access(p.c_str(), X_OK) == 0) return p;
  }
  return "";
}

// The value of " key=<n>" in a report line; false if absent.
bool field(const std::string& line, const std::string& key, std::uint64_t* v) {
  const size_t p = line.find(" " + key + "=");
  if (p == std::string::npos) return false;
  *v = std::strtoull(line.c_str() + p + key.size() + 2, nullptr, 10);
  return true;
}

std::string last_lines(const std::string& out) {
  return out.size() > 600 ? "..." + out.substr(out.size() - 600) : out;
}

}  // namespace

bool parse_estimate_cpu(const std::string& s, EstimateCpu& out) {
  for (const CpuRun& r : kRuns)
    if (s == r.name) return out = r.cpu, true;
  return false;
}

const char* estimate_cpu_name(EstimateCpu c) { return run_for(c).name; }

std::string estimate_cpu_list() {
  std::string s;
  for (const CpuRun& r : kRuns) s += (s.empty() ? "" : ", ") + std::string(r.name);
  return s;
}

std::uint64_t bus_bits_per_frame(const fixel::RenderTarget& t) {
  return std::uint64_t{fixel::bits_per_pixel(t.format)} * t.width * t.height + kWindowCommandBits;
}

namespace {

// What the guest printed and how it ended.
struct GuestRun {
  int status = 0;
  std::string output;
};

GuestRun run_guest(const qemu::Options& o) {
  qemu::Process p(o);
  GuestRun g;
  g.status = p.wait_exit();
  g.output = p.output();
  return g;
}

std::string absolute(const std::string& p) { return std::filesystem::absolute(p).string(); }

// QEMU -icount shift=0 with firmware/scene_runner: the frame's instruction count.
GuestRun run_qemu(const CpuRun& run, const EstimateRequest& r, const std::string& blob, Estimate& e) {
  std::string qemu = r.qemu.empty() ? find_on_path(run.qemu) : r.qemu;
  if (qemu.empty() || access(qemu.c_str(), X_OK) != 0)
    throw ToolMissing(std::string("QEMU not found: ") + (r.qemu.empty() ? run.qemu + std::string(" on PATH") : r.qemu) +
                      " (apt-get install " + run.package + ")");
  e.firmware = r.firmware;
  if (e.firmware.empty()) {
    if (std::string(FIXEL_FIRMWARE_BUILD_DIR).empty())
      throw ToolMissing("no scene runner image: this build has no firmware sub-builds; give --firmware <elf>");
    e.firmware = std::string(FIXEL_FIRMWARE_BUILD_DIR) + "/" + run.subbuild + "/bin/scene_runner.elf";
  }
  if (!std::filesystem::exists(e.firmware))
    throw ToolMissing("scene runner image " + e.firmware + " not found (build the firmware sub-builds: "
                      "cmake --build <build>, FIXEL_FIRMWARE=ON)");
  e.machine = std::string("QEMU ") + run.machine + ", -icount shift=0";
  qemu::Options o;
  o.qemu = qemu;
  o.machine = run.machine;
  o.kernel = e.firmware;
  o.extra = {"-icount", "shift=0"};
  std::istringstream more(run.extra);
  for (std::string w; more >> w;) o.extra.push_back(w);
  o.timeout_s = r.timeout_s;
  o.files = {{"fixel-scene.bin", blob}};
  return run_guest(o);
}

// The RP2040 under rp2040js (tests/rp2040/estimate.mjs) with boards/pico/scene_runner,
// which the rp2040 tests build with the Pico SDK: the frame's cycle count.
GuestRun run_rp2040(const EstimateRequest& r, const std::string& blob, Estimate& e) {
  const std::string how =
      " (the rp2040 tests set it up: a host build with PICO_SDK_PATH and the RP2040 boot ROM, then "
      "ctest -R rp2040.estimate; or give --rp2040-dir; --cpu cortex-m0 counts QEMU Cortex-M0 instructions "
      "instead)";
  const std::string node = find_on_path("node");
  if (node.empty()) throw ToolMissing("cortex-m0plus is measured on rp2040js: node not found on PATH" + how);
  const std::string dir = r.rp2040_dir.empty() ? FIXEL_RP2040_WORK_DIR : r.rp2040_dir;
  if (dir.empty()) throw ToolMissing("cortex-m0plus is measured on rp2040js: this build has no rp2040 tests" + how);
  e.firmware = r.firmware.empty() ? dir + "/pico-runner/fixel_pico_scene_runner.bin" : r.firmware;
  const std::pair<const char*, std::string> needed[] = {
      {"the rp2040js harness", dir + "/emu/estimate.mjs"},
      {"rp2040js (npm)", dir + "/emu/node_modules/rp2040js/package.json"},
      {"the RP2040 boot ROM", dir + "/emu/bootrom-b1.bin"},
      {"the Pico scene runner image", e.firmware}};
  for (const auto& [what, path] : needed)
    if (!std::filesystem::exists(path))
      throw ToolMissing(std::string("cortex-m0plus is measured on rp2040js: ") + what + " " + path + " not found" +
                        how);
  e.machine = "RP2040 core 0 on rp2040js, rp2040.core.cycles";
  e.cycles = true;
  qemu::Options o;
  o.command = {node, absolute(dir + "/emu/estimate.mjs"), "--bootrom", absolute(dir + "/emu/bootrom-b1.bin"),
               "--image", absolute(e.firmware), "--scene", "fixel-scene.bin"};
  o.timeout_s = r.timeout_s;
  o.files = {{"fixel-scene.bin", blob}};
  return run_guest(o);
}

}  // namespace

Estimate run_estimate(const CoreScene& cs, const EstimateRequest& r) {
  const CpuRun& run = run_for(r.cpu);
  Estimate e;
  const std::string blob = serialize_core_scene(cs);
  const GuestRun g = r.cpu == EstimateCpu::cortex_m0plus ? run_rp2040(r, blob, e) : run_qemu(run, r, blob, e);

  // The host's own frame: the emulated one must be bit-identical.
  fixel::ChecksumSink host_sum;
  const fixel::RenderStats host = render_core_to(cs, host_sum);

  const std::string& out = g.output;
  const size_t at = out.find("FIXEL ESTIMATE ");
  const std::string line = at == std::string::npos ? "" : out.substr(at, out.find('\n', at) - at);
  std::uint64_t wrapped = 0, ok = 0, hash = 0;
  if (g.status != 0 || !field(line, e.cycles ? "cycles" : "instructions", &e.count) ||
      !field(line, "pixels_covered", &e.pixels_covered) || !field(line, "hash", &hash) ||
      (!e.cycles && !field(line, "wrapped", &wrapped)) || !field(line, "ok", &ok) || wrapped || !ok)
    throw std::runtime_error("the scene runner did not report a frame (" +
                             (g.status < 0 ? std::string("timeout or signal") : "exit status " + std::to_string(g.status)) +
                             "): " + last_lines(out));
  e.hash = static_cast<std::uint32_t>(hash);
  if (e.hash != host_sum.hash() || e.pixels_covered != host.pixels_covered) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "the emulated frame differs from the host's: hash %08x, %llu px covered (host %08x, %llu)",
                  e.hash, static_cast<unsigned long long>(e.pixels_covered), host_sum.hash(),
                  static_cast<unsigned long long>(host.pixels_covered));
    throw FrameDiffers(buf);
  }

  e.bits_per_pixel = fixel::bits_per_pixel(cs.target.format);
  e.bus_bits = bus_bits_per_frame(cs.target);
  // Cycles, or one cycle per instruction: an estimate (see print_estimate).
  e.render_ms = static_cast<double>(e.count) / (r.mhz * 1e3);
  e.bus_ms = static_cast<double>(e.bus_bits) / (r.bus_mhz * 1e3);
  e.render_bound = e.render_ms >= e.bus_ms;
  e.fps = 1000.0 / (e.render_bound ? e.render_ms : e.bus_ms);
  return e;
}

void print_estimate(std::ostream& out, const std::string& scene, const CoreScene& cs, const EstimateRequest& r,
                    const Estimate& e) {
  const fixel::RenderTarget& t = cs.target;
  char buf[400];
  std::snprintf(buf, sizeof buf, "estimate: %s, %ux%u %s, on %s (%s)\n", scene.c_str(), t.width, t.height,
                fixel::pixel_format_name(t.format), estimate_cpu_name(r.cpu), e.machine.c_str());
  out << buf;
  if (r.cpu == EstimateCpu::cortex_m0plus)
    out << "  counted as RP2040 cycles: the Pico SDK build (-O3) on rp2040js, which does not model the XIP flash "
           "cache or bus contention\n";
  if (r.cpu == EstimateCpu::cortex_m0)
    out << "  counted as Cortex-M0 (ARMv6-M) code on QEMU's mps2-an385 model: an M0 instruction count, not "
           "cycles\n";
  const char* unit = e.cycles ? "cycles" : "instructions";
  std::snprintf(buf, sizeof buf, "  render: %llu %s/frame, %.1f per covered pixel (%llu px covered)\n",
                static_cast<unsigned long long>(e.count), unit,
                e.pixels_covered ? static_cast<double>(e.count) / static_cast<double>(e.pixels_covered) : 0.0,
                static_cast<unsigned long long>(e.pixels_covered));
  out << buf;
  std::snprintf(buf, sizeof buf, "  frame hash %08x equals the host render's\n", e.hash);
  out << buf;
  if (e.cycles)
    std::snprintf(buf, sizeof buf, "  render time at %g MHz: %.2f ms (the emulator's cycles; flash wait states make it "
                  "longer on a real chip)\n", r.mhz, e.render_ms);
  else
    std::snprintf(buf, sizeof buf,
                  "  render time at %g MHz: %.2f ms (an estimate: 1 cycle per instruction assumed; wait states, "
                  "multi-cycle loads, branches and multiplies make it longer)\n",
                  r.mhz, e.render_ms);
  out << buf;
  std::snprintf(buf, sizeof buf,
                "  bus time at %g MHz: %.2f ms (%u bits/pixel x %u x %u + %llu bits of window commands)\n", r.bus_mhz,
                e.bus_ms, e.bits_per_pixel, t.width, t.height, static_cast<unsigned long long>(kWindowCommandBits));
  out << buf;
  std::snprintf(buf, sizeof buf, "  frames per second (render and bus overlapped): %.1f, bottleneck: %s\n", e.fps,
                e.render_bound ? "render" : "bus");
  out << buf;
}

}  // namespace fixel::host
