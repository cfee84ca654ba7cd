#!/bin/sh
# Reruns every benchmark and regenerates host_sim/bench/PERFORMANCE.md (the README's
# performance section) and the charts and JSON in host_sim/bench/results/.
#
#   host_sim/bench/run-benchmarks.sh [BUILD_DIR] [QEMU_BUILD_DIR]
#
# BUILD_DIR (default build/bench) gets a Release -O2 host build of fixel-bench and
# fixel-sweep. QEMU_BUILD_DIR, if given, is a host build with the firmware sub-builds
# (e.g. build/host): its `qemu.bench_*` tests are run and their -icount lines collected.
# Steps: Google Benchmark microbenchmarks (JSON); the scaling sweeps on the wall clock
# (fixed and float in the same run, only their ratio is quoted); the same sweeps under
# callgrind (one counted frame per point: instructions per frame, covered pixel, triangle).
# Needs valgrind. Takes about 10-20 minutes on 2 cores, mostly callgrind.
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

echo "== microbenchmarks"
"$BENCH" --benchmark_min_time=0.1 --benchmark_out="$OUT/microbench.json" --benchmark_out_format=json

echo "== sweeps, wall clock (fixed and float reference in the same run)"
"$SWEEP" --out "$OUT" --frames 7

echo "== sweeps, callgrind instruction counts"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$TMP/cg.%p" -q \
  "$SWEEP" --out "$OUT" --callgrind-prefix "$TMP/cg"

if [ -n "$QEMU_BUILD" ]; then
  echo "== Cortex-M instruction counts (QEMU -icount)"
  ctest --test-dir "$QEMU_BUILD" -R 'qemu\.bench' -V 2>&1 | grep -E 'instr/(frame|covered|evaluation)' \
    | sed 's/^[0-9]*: //' > "$OUT/qemu-icount.txt" || true
fi

"$SWEEP" --report "$OUT" --report-out "$SRC/host_sim/bench/PERFORMANCE.md" \
  --report-command "host_sim/bench/run-benchmarks.sh${QEMU_BUILD:+ BUILD_DIR $QEMU_BUILD}"
echo "wrote $SRC/host_sim/bench/PERFORMANCE.md and $OUT/"
