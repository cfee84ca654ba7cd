// "How fast will this scene be on my chip?": one frame of a CoreScene run on an emulated
// core, checked against the host's frame hash, turned into render time at a clock, the
// panel bus time at a bus clock, and frames per second with the two overlapped. The core:
// QEMU with -icount shift=0 (firmware/scene_runner reading the serialized scene over
// semihosting: an instruction count), or, for cortex-m0plus, the RP2040 under rp2040js
// (boards/pico/scene_runner reading it from flash, tests/rp2040/estimate.mjs: a cycle count).
// Used by fixel-sim estimate (cmd_estimate.cpp) and fixel-show --sim. docs/estimate.md.
#pragma once

#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>

#include "src/core_scene.hpp"

namespace fixel::host {

enum class EstimateCpu { cortex_m0plus, cortex_m0, cortex_m3, cortex_m4, rv32imc };
// "cortex-m0plus" (RP2040 cycles, rp2040js), "cortex-m0" (QEMU M0 instructions),
// "cortex-m3", "cortex-m4", "rv32imc".
bool parse_estimate_cpu(const std::string& s, EstimateCpu& out);
const char* estimate_cpu_name(EstimateCpu c);
std::string estimate_cpu_list();

struct EstimateRequest {
  EstimateCpu cpu = EstimateCpu::cortex_m3;
  double mhz = 133;        // core clock
  double bus_mhz = 62.5;   // panel bus (SPI) clock
  std::string qemu;        // QEMU program; "" = qemu-system-arm / -riscv32 on PATH
  std::string firmware;    // scene runner ELF (.bin for cortex-m0plus); "" = this build tree's
  std::string rp2040_dir;  // cortex-m0plus: where emu/ (rp2040js, estimate.mjs, boot ROM) and
                           // pico-runner/ are; "" = this build tree's tests/rp2040
  double timeout_s = 300;  // for the whole emulated run
};

// What the emulated run gave, and the figures derived from it.
struct Estimate {
  std::string machine;         // how the core was emulated, e.g. "QEMU mps2-an385"
  std::string firmware;        // the image that ran
  std::uint64_t count = 0;     // instructions (QEMU) or cycles (rp2040js) of the frame
  bool cycles = false;         // count is in core cycles
  std::uint64_t pixels_covered = 0;
  std::uint32_t hash = 0;      // the guest's frame hash (equal to the host's)
  std::uint32_t bits_per_pixel = 0;
  std::uint64_t bus_bits = 0;  // pixels plus the window commands
  double render_ms = 0, bus_ms = 0, fps = 0;
  bool render_bound = true;    // the render, not the bus, limits the frame rate
};

// The emulator (QEMU, node + rp2040js) or the scene runner image is missing (fixel-sim exits 4).
class ToolMissing : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The emulated frame's hash or covered pixels differ from the host render's (exit 1).
class FrameDiffers : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bits on the panel bus per frame: the pixels plus CASET, RASET (4 data bytes each) and
// RAMWR, 11 bytes of window commands, as the SPI panel drivers send them.
std::uint64_t bus_bits_per_frame(const fixel::RenderTarget& t);
constexpr std::uint64_t kWindowCommandBits = 11 * 8;

// Runs the frame on the emulated core and derives the figures (throws ToolMissing,
// FrameDiffers, FrameIncomplete, std::runtime_error).
Estimate run_estimate(const CoreScene& cs, const EstimateRequest& r);

// The report: counts, the assumptions, render and bus times, fps and the bottleneck.
void print_estimate(std::ostream& out, const std::string& scene, const CoreScene& cs, const EstimateRequest& r,
                    const Estimate& e);

}  // namespace fixel::host
