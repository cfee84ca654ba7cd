#!/usr/bin/env bash
# The rp2040 CTest test (registered by CMakeLists.txt beside this file):
#   1. builds examples/pico against the Pico SDK in WORK/pico (pico-env.sh), the image
#      fixel_pico_spin on one core (FIXEL_PICO_CORES=1; two-cores-test.sh checks the others);
#   2. installs rp2040js into WORK/emu (pico-env.sh);
#   3. runs the firmware under rp2040js (run.mjs): SPI0 bytes + D/C -> WORK/spi.log; the
#      CPU may wait for the link or a line buffer at most 5 % of a frame (DMA overlap);
#   4. rp2040_check replays the log into fixel's ST7789 simulator and compares every
#      frame with the host render.
# Exit 77 (CTest: not run) when the SDK, the boot ROM, the ARM compiler, node or npm is
# missing, or when rp2040js cannot be installed.
#
# usage: run-test.sh SOURCE_DIR WORK_DIR SDK_DIR BOOTROM SCENEGEN CHECK FRAMES GENERATOR
set -euo pipefail
src=$1 work=$2 sdk=$3 bootrom=$4 scenegen=$5 check=$6 frames=$7 generator=$8
. "$src/tests/rp2040/pico-env.sh"

check_tools "$sdk" "$bootrom"
build_example "$src" "$work" "$sdk" "$generator" "$scenegen"
install_emulator "$src" "$work" "$bootrom"

# 3. The emulated run; 4. the comparison.
node "$work/emu/run.mjs" --bootrom "$bootrom" --image "$work/pico/fixel_pico_spin.bin" \
  --log "$work/spi.log" --uart "$work/uart.txt" --frames "$frames" --max-cycles $((frames * 50000000)) \
  --max-wait-percent 5
"$check" --log "$work/spi.log" --uart "$work/uart.txt" --frames "$frames"
