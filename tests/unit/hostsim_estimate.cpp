// fixel-sim estimate without an emulator run: the bus time arithmetic, and the command's
// exits for bad input (2) and for a missing QEMU, rp2040js set-up or scene runner image (4,
// naming it).
#include <sstream>

#include "cli/cli_app.hpp"
#include "fixel_catch.hpp"
#include "src/estimate.hpp"

namespace {
struct Run {
  int rc;
  std::string out, err;
};
Run sim(std::vector<std::string> args) {
  args.insert(args.begin(), "fixel-sim");
  std::ostringstream out, err;
  const int rc = fixel::host::run_cli(args, out, err);
  return {rc, out.str(), err.str()};
}
const std::string kS1 = std::string(FIXEL_SOURCE_DIR) + "/host_sim/scenes/s1-sphere.json";
}  // namespace

TEST_CASE("estimate: bus bits are the pixels plus the window commands") {
  fixel::RenderTarget t;
  t.width = 240;
  t.height = 240;
  t.format = fixel::PixelFormat::rgb565_be;
  CHECK(fixel::host::bus_bits_per_frame(t) == 16u * 240 * 240 + 88);
  t.format = fixel::PixelFormat::mono1;
  t.width = 128;
  t.height = 64;
  CHECK(fixel::host::bus_bits_per_frame(t) == 128u * 64 + 88);
}

TEST_CASE("estimate: core names") {
  fixel::host::EstimateCpu c{};
  for (const char* n : {"cortex-m0plus", "cortex-m0", "cortex-m3", "cortex-m4", "rv32imc"}) {
    REQUIRE(fixel::host::parse_estimate_cpu(n, c));
    CHECK(std::string(fixel::host::estimate_cpu_name(c)) == n);
  }
  CHECK_FALSE(fixel::host::parse_estimate_cpu("cortex-m7", c));
}

TEST_CASE("estimate: bad input exits 2 naming the option") {
  Run r = sim({"estimate", "--scene", kS1, "--cpu", "z80"});
  CHECK(r.rc == 2);
  CHECK(r.err.find("--cpu: unknown core \"z80\"") != std::string::npos);
  r = sim({"estimate", "--scene", kS1, "--cpu", "cortex-m3", "--mhz", "0"});
  CHECK(r.rc == 2);
  CHECK(r.err.find("--mhz") != std::string::npos);
}

TEST_CASE("estimate: a missing QEMU or firmware image exits 4 naming it") {
  Run r = sim({"estimate", "--scene", kS1, "--cpu", "cortex-m3", "--qemu", "/nonexistent/qemu-system-arm"});
  CHECK(r.rc == 4);
  CHECK(r.err.find("QEMU not found: /nonexistent/qemu-system-arm") != std::string::npos);
  r = sim({"estimate", "--scene", kS1, "--cpu", "cortex-m3", "--qemu", "/bin/true", "--firmware",
           "/nonexistent/scene_runner.elf"});
  CHECK(r.rc == 4);
  CHECK(r.err.find("/nonexistent/scene_runner.elf not found") != std::string::npos);
}

TEST_CASE("estimate: cortex-m0plus without the rp2040js set-up exits 4, naming it and cortex-m0") {
  const Run r = sim({"estimate", "--scene", kS1, "--cpu", "cortex-m0plus", "--rp2040-dir", "/nonexistent/rp2040"});
  CHECK(r.rc == 4);
  // Without node the message names node; with it, the first missing file of the set-up.
  const bool named = r.err.find("node not found on PATH") != std::string::npos ||
                     r.err.find("/nonexistent/rp2040/emu/estimate.mjs not found") != std::string::npos;
  CHECK(named);
  CHECK(r.err.find("cortex-m0plus is measured on rp2040js") != std::string::npos);
  CHECK(r.err.find("--cpu cortex-m0 counts QEMU Cortex-M0 instructions") != std::string::npos);
  CHECK(r.out.find("estimate:") == std::string::npos);  // no figure from another core
}
