#!/bin/sh
# Reruns every benchmark and regenerates host_sim/bench/PERFORMANCE.md (the README's
# performance section) and the charts and JSON in host_sim/bench/results/.
#
#   host_sim/bench/run-benchmarks.sh [BUILD_DIR] [QEMU_BUILD_DIR]
#
# BUILD_DIR (default build/bench) gets a Release -O2 host build of fixel-bench and
# fixel-sweep. QEMU_BUILD_DIR, if given, is a host build with the firmware sub-builds
# (e.g. build/host; configured as a Release host build with firmware if it does not exist
# yet): the bench harness is built for Cortex-M0 (-Os and -O2), M3 and M4, its
# `qemu.bench_*` tests run (QEMU -icount shift=0 on mps2-an385/an386, each frame checked
# against the host's), and their instruction counts go into PERFORMANCE.md; the script
# fails if that gives no M0 or M3 figures.
# Steps: Google Benchmark microbenchmarks (JSON); the scaling sweeps on the wall clock
# (fixed and float in the same run, only their ratio is quoted); the same sweeps under
# callgrind (one counted frame per point: instructions per frame, covered pixel, triangle).
# Needs valgrind (and for QEMU_BUILD_DIR arm-none-eabi-gcc and qemu-system-arm). Measured on the
# 2-core development machine, both build directories new: 7 minutes when quiet, 18.5 minutes at
# nice 19 under load.
set -eu
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$SRC/build/bench}
QEMU_BUILD=${2:-}
OUT=$SRC/host_sim/bench/results
JOBS=${FIXEL_JOBS:-2}

cmake -S "$SRC" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG" \
  -DFIXEL_FIRMWARE=OFF -DFIXEL_TESTS=OFF -DFIXEL_WITH_FUZZ=OFF -DFIXEL_WITH_BENCH=ON >/dev/null
cmake --build "$BUILD" --target fixel-bench fixel-sweep -j "$JOBS"
BENCH=$BUILD/host_sim/bench/fixel-bench
SWEEP=$BUILD/host_sim/bench/fixel-sweep
mkdir -p "$OUT"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# First, so that a broken firmware build stops the script before the long host runs.
if [ -n "$QEMU_BUILD" ]; then
  echo "== Cortex-M instruction counts (QEMU -icount shift=0, firmware bench harness on mps2)"
  if [ ! -f "$QEMU_BUILD/CMakeCache.txt" ]; then
    cmake -S "$SRC" -B "$QEMU_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFIXEL_FIRMWARE=ON \
      -DFIXEL_TESTS=ON -DFIXEL_WITH_QEMU=ON -DFIXEL_WITH_FUZZ=OFF >/dev/null
  fi
  # The harness (bench.elf of the M0 -Os, M0 -O2, M3 and M4 sub-builds) and the host side
  # that boots it and checks each frame against the host's render (tests/qemu).
  # And the RV32IMC -O2 / -Os sub-builds where the RISC-V toolchain is there (their bench
  # tests then run on qemu-system-riscv32 -M virt, counted with instret).
  rv_targets=""
  if ninja -C "$QEMU_BUILD" -t targets all 2>/dev/null | grep -q '^fixel_riscv_rv32imc:'; then
    rv_targets="fixel_riscv_rv32imc fixel_riscv_rv32imc-os"
  fi
  cmake --build "$QEMU_BUILD" -j "$JOBS" --target qemu_check fixel_arm_cortex-m0 fixel_arm_cortex-m0-o2 \
    fixel_arm_cortex-m3 fixel_arm_cortex-m4 $rv_targets
  if ! ctest --test-dir "$QEMU_BUILD" -R '^qemu[.]bench_' --no-tests=error -V >"$TMP/qemu.log" 2>&1; then
    tail -n 40 "$TMP/qemu.log"
    echo "run-benchmarks.sh: the QEMU bench tests failed (log above)" >&2
    exit 1
  fi
  grep -E '^([0-9]+: )?PASS bench: ' "$TMP/qemu.log" | sed 's/^[0-9]*: //' >"$OUT/qemu-icount.txt"
  for core in M0-Os M3; do  # a SKIP (no qemu, no toolchain) passes ctest but gives no figures
    if ! grep -q "^PASS bench: $core " "$OUT/qemu-icount.txt"; then
      echo "run-benchmarks.sh: no $core figures from the QEMU bench (see $TMP/qemu.log)" >&2
      cat "$TMP/qemu.log" >&2
      exit 1
    fi
  done
  cat "$OUT/qemu-icount.txt"
fi

echo "== microbenchmarks"
"$BENCH" --benchmark_min_time=0.1 --benchmark_out="$OUT/microbench.json" --benchmark_out_format=json

echo "== sweeps, wall clock (fixed and float reference in the same run)"
"$SWEEP" --out "$OUT" --frames 7

echo "== sweeps, callgrind instruction counts"
valgrind --tool=callgrind --callgrind-out-file="$TMP/cg.%p" -q \
  "$SWEEP" --out "$OUT" --callgrind-prefix "$TMP/cg"

"$SWEEP" --report "$OUT" --report-out "$SRC/host_sim/bench/PERFORMANCE.md" \
  --report-command "host_sim/bench/run-benchmarks.sh${QEMU_BUILD:+ BUILD_DIR QEMU_BUILD_DIR}"
echo "wrote $SRC/host_sim/bench/PERFORMANCE.md and $OUT/"
