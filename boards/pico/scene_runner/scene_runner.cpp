// Scene runner on the RP2040: fixel-sim estimate --cpu cortex-m0plus's guest. The host
// (tests/rp2040/estimate.mjs) puts the serialized scene (docs/estimate.md) into flash at
// kSceneFlash: a 32-bit little-endian length, then the bytes. The runner decodes it
// (firmware/common/scene_blob.hpp) into RAM, renders one frame into a sink that drops the
// lines with the frame pin high (the harness counts rp2040.core.cycles from its rise to
// its fall), renders it again into a ChecksumSink, and prints over UART0
//   FIXEL ESTIMATE pixels_covered=<n> hash=<fnv> arena=<bytes> ok=0|1
// or "FIXEL ESTIMATE error=<what> value=<n>". Clocks as the Pico example's (133 MHz).
#include <stdio.h>
#include <string.h>

#include "drop_sink.hpp"
#include "fixel/checksum_sink.hpp"
#include "fixel/pico/clocks.hpp"
#include "fixel/pico/pins.hpp"
#include "fixel/renderer.hpp"
#include "scene_blob.hpp"

#include <hardware/gpio.h>
#include <hardware/regs/addressmap.h>

namespace {

constexpr uint32_t kSceneFlash = XIP_BASE + 0x100000;  // estimate.mjs: kSceneOffset
constexpr uint32_t kSceneMax = 0x100000 - 4;
// RAM: 264 KiB in all. The decoded scene (meshes, materials, tables) and the arena.
constexpr size_t kPoolBytes = 96 * 1024;
constexpr size_t kArenaBytes = 136 * 1024;
alignas(8) uint8_t g_pool[kPoolBytes];
alignas(8) uint8_t g_arena[kArenaBytes];

[[noreturn]] void fail(const char* what, unsigned long value) {
  printf("FIXEL ESTIMATE error=%s value=%lu\n", what, value);
  for (;;) tight_loop_contents();
}

}  // namespace

int main() {
  fixel::pico::setup_clocks_and_uart();
  const unsigned frame_pin = fixel::pico::Pins{}.frame;
  gpio_init(frame_pin);
  gpio_set_dir(frame_pin, GPIO_OUT);

  const auto* flash = reinterpret_cast<const uint8_t*>(kSceneFlash);
  uint32_t len = 0;
  memcpy(&len, flash, sizeof len);
  if (len == 0 || len > kSceneMax) fail("no_scene_in_flash", len);  // erased flash reads 0xffffffff
  fw::blob::Decoded d;
  const fw::blob::Error e = fw::blob::decode(flash + 4, len, g_pool, kPoolBytes, &d);
  if (e != fw::blob::Error::none) fail(fw::blob::error_name(e), len);
  const size_t need = fixel::Renderer::arena_bytes(d.limits);
  if (need > kArenaBytes) fail("arena_too_small", need);
  fixel::Renderer renderer(d.limits, g_arena, kArenaBytes);
  if (!renderer.ok()) fail("renderer", need);

  fw::DropSink drop;
  fixel::RenderStats stats;
  gpio_put(frame_pin, true);
  const bool ok = renderer.render(d.scene, d.target, drop, &stats);
  gpio_put(frame_pin, false);
  fixel::ChecksumSink sum;
  const bool ok2 = renderer.render(d.scene, d.target, sum, nullptr);
  printf("FIXEL ESTIMATE pixels_covered=%lu hash=%lu arena=%lu ok=%d\n",
         static_cast<unsigned long>(stats.pixels_covered), static_cast<unsigned long>(sum.hash()),
         static_cast<unsigned long>(need), ok && ok2 && sum.complete() ? 1 : 0);
  for (;;) tight_loop_contents();
}
