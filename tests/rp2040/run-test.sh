#!/usr/bin/env bash
# The rp2040 CTest test (registered by CMakeLists.txt beside this file):
#   1. builds examples/pico against the Pico SDK in WORK/pico (configured once, then
#      incremental: the SDK is compiled the first time only);
#   2. installs rp2040js with `npm ci` from the committed package-lock.json into WORK/emu
#      (again only when the lock file changed; npm's cache is WORK/npm-cache);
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

not_run() {
  echo "rp2040: NOT RUN: $*"
  exit 77
}
[ -f "$sdk/pico_sdk_init.cmake" ] || not_run "no Pico SDK at '$sdk' (set PICO_SDK_PATH)"
[ -f "$bootrom" ] || not_run "no RP2040 boot ROM at '$bootrom' (set FIXEL_RP2040_BOOTROM)"
command -v arm-none-eabi-gcc >/dev/null || not_run "arm-none-eabi-gcc not found"
command -v node >/dev/null || not_run "node not found"
command -v npm >/dev/null || not_run "npm not found"

# 1. The firmware.
# Configured again only when the SDK, the tool or the generator changed.
mkdir -p "$work"
config="$sdk|$scenegen|$generator"
if [ ! -f "$work/pico/CMakeCache.txt" ] || [ "$(cat "$work/pico-config.txt" 2>/dev/null)" != "$config" ]; then
  rm -rf "$work/pico"
  cmake -S "$src/examples/pico" -B "$work/pico" -G "$generator" -DPICO_SDK_PATH="$sdk" \
    -DPICO_NO_PICOTOOL=1 -DFIXEL_SCENEGEN="$scenegen" -DCMAKE_BUILD_TYPE=Release >"$work/pico-configure.log" 2>&1 ||
    { cat "$work/pico-configure.log"; echo "rp2040: configuring examples/pico failed"; exit 1; }
  echo "$config" >"$work/pico-config.txt"
fi
cmake --build "$work/pico" --parallel 2 >"$work/pico-build.log" 2>&1 ||
  { tail -n 40 "$work/pico-build.log"; echo "rp2040: building examples/pico failed"; exit 1; }

# 2. The emulator.
mkdir -p "$work/emu"
cp "$src/tests/rp2040/package.json" "$src/tests/rp2040/package-lock.json" "$src/tests/rp2040/run.mjs" "$work/emu/"
if ! cmp -s "$work/emu/package-lock.json" "$work/emu/installed-lock.json" ||
   [ ! -f "$work/emu/node_modules/rp2040js/package.json" ]; then
  (cd "$work/emu" && npm ci --cache "$work/npm-cache" --prefer-offline --no-audit --no-fund) ||
    not_run "npm ci could not install rp2040js (registry unreachable and not in $work/npm-cache)"
  cp "$work/emu/package-lock.json" "$work/emu/installed-lock.json"
fi

# 3. The emulated run; 4. the comparison.
node "$work/emu/run.mjs" --bootrom "$bootrom" --image "$work/pico/fixel_pico_spin.bin" \
  --log "$work/spi.log" --uart "$work/uart.txt" --frames "$frames" --max-cycles $((frames * 50000000)) \
  --max-wait-percent 5
"$check" --log "$work/spi.log" --uart "$work/uart.txt" --frames "$frames"
