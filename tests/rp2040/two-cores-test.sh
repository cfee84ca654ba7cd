#!/usr/bin/env bash
# The rp2040 two-core test (registered by CMakeLists.txt beside this file). rp2040js runs
# core 0 only (no core 1, no SIO FIFO), so the image that starts core 1 cannot run there:
#   1. builds examples/pico in WORK/pico, as run-test.sh does (the same tree and options:
#      fixel_pico_spin on one core, and fixel_pico_spin_2cores / _2cores_inline beside it);
#   2. fixel_pico_spin_2cores (multicore_launch_core1): compiled and linked; its ELF must
#      hold the SDK's multicore_launch_core1 and fixel_pico's core 1 loop and entry, and the
#      one-core image neither, and core 1's stack must be 4 KiB;
#   3. fixel_pico_spin_2cores_inline (the same DualCore, core 1's half rendered on core 0
#      before core 0's half, then merged into the panel): run under rp2040js, its frames
#      compared with the host render by rp2040_check, bit for bit, with the combined stats.
# Exit 77 (CTest: not run) when the SDK, the boot ROM, the ARM compiler, node or npm is
# missing, or when rp2040js cannot be installed.
#
# usage: two-cores-test.sh SOURCE_DIR WORK_DIR SDK_DIR BOOTROM SCENEGEN CHECK FRAMES GENERATOR
set -euo pipefail
src=$1 work=$2 sdk=$3 bootrom=$4 scenegen=$5 check=$6 frames=$7 generator=$8
. "$src/tests/rp2040/pico-env.sh"

check_tools "$sdk" "$bootrom"
command -v arm-none-eabi-nm >/dev/null || not_run "arm-none-eabi-nm not found"
build_example "$src" "$work" "$sdk" "$generator" "$scenegen"

# 2. The symbols: name (demangled, as nm -C prints it) and the images that must hold it.
# (nm's whole output first: grep -q would close the pipe early, and pipefail count that.)
has() {
  local syms
  syms=$(arm-none-eabi-nm -C "$work/pico/$1.elf") || { echo "rp2040: arm-none-eabi-nm $1.elf failed"; exit 1; }
  grep -qF "$2" <<<"$syms"
}
bad=0
expect() {  # expect yes|no IMAGE SYMBOL
  local got=no
  has "$2" "$3" && got=yes
  if [ "$got" = "$1" ]; then echo "PASS $2: '$3' $([ "$1" = yes ] && echo present || echo absent)"
  else echo "FAIL $2: '$3' expected $([ "$1" = yes ] && echo present || echo absent)"; bad=1; fi
}
expect yes fixel_pico_spin_2cores "multicore_launch_core1"
expect yes fixel_pico_spin_2cores "fixel::pico::DualCore::core1_loop()"
expect yes fixel_pico_spin_2cores "core1_entry()"
expect yes fixel_pico_spin_2cores "fixel::render_band_producer("
expect yes fixel_pico_spin_2cores "fixel::render_band_merged("
expect no fixel_pico_spin_2cores_inline "multicore_launch_core1"
expect yes fixel_pico_spin_2cores_inline "fixel::render_band_merged("
expect no fixel_pico_spin "multicore_launch_core1"
expect no fixel_pico_spin "fixel::pico::DualCore"
# Core 1's stack: all of SCRATCH_X (fixel_pico.cmake; the renderer needs more than the SDK's 2 KiB).
stack=$(arm-none-eabi-nm -S "$work/pico/fixel_pico_spin_2cores.elf" | awk '$4 == "core1_stack" { print $2 }')
if [ -n "$stack" ] && [ $((16#$stack)) -ge 4096 ]; then echo "PASS fixel_pico_spin_2cores: core 1's stack $((16#$stack)) B"
else echo "FAIL fixel_pico_spin_2cores: core 1's stack '${stack}' (hex), expected at least 4096 B"; bad=1; fi
[ "$bad" = 0 ] || { echo "rp2040: the two-core images do not hold what they should"; exit 1; }

# 3. The inline image under the emulator. No wait limit: core 1's half is queued before
# core 0 sends anything, so core 0 then waits for the wire while it copies it out.
install_emulator "$src" "$work" "$bootrom"
node "$work/emu/run.mjs" --bootrom "$bootrom" --image "$work/pico/fixel_pico_spin_2cores_inline.bin" \
  --log "$work/spi-2cores-inline.log" --uart "$work/uart-2cores-inline.txt" --frames "$frames" \
  --max-cycles $((frames * 50000000))
grep -q "^FIXEL PICO cores=2 core1=inline shared_vertices=1" "$work/uart-2cores-inline.txt" ||
  { cat "$work/uart-2cores-inline.txt"; echo "rp2040: the inline image did not report two cores with a shared vertex pass"; exit 1; }
grep "^FIXEL PICO inline " "$work/uart-2cores-inline.txt" || true  # each half's time (the README's estimate)
"$check" --log "$work/spi-2cores-inline.log" --uart "$work/uart-2cores-inline.txt" --frames "$frames"
