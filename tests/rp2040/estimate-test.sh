#!/usr/bin/env bash
# The rp2040 estimate test (registered by CMakeLists.txt beside this file): builds the Pico
# scene runner (boards/pico/scene_runner) in WORK/pico-runner and rp2040js in WORK/emu
# (pico-env.sh), then runs `fixel-sim estimate --cpu cortex-m0plus` on SCENE, which counts
# the frame's RP2040 cycles under rp2040js and fails unless the frame's hash and covered
# pixels equal the host render's. Exit 77 (not run) when the SDK, the boot ROM, the ARM
# compiler, node or npm is missing.
#
# usage: estimate-test.sh SOURCE_DIR WORK_DIR SDK_DIR BOOTROM GENERATOR FIXEL_SIM SCENE
set -euo pipefail
src=$1 work=$2 sdk=$3 bootrom=$4 generator=$5 sim=$6 scene=$7
. "$src/tests/rp2040/pico-env.sh"

check_tools "$sdk" "$bootrom"
build_pico_project pico-runner "$src/boards/pico/scene_runner" "$work" "$sdk" "$generator"
install_emulator "$src" "$work" "$bootrom"
out=$("$sim" estimate --scene "$scene" --cpu cortex-m0plus --mhz 133 --bus-mhz 62.5 --rp2040-dir "$work")
echo "$out"
grep -q "cycles/frame" <<<"$out" || { echo "rp2040: the estimate reports no cycle count"; exit 1; }
