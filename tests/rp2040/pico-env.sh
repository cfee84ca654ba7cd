# Sourced by run-test.sh and estimate-test.sh (the rp2040 tests): the tool checks, the
# Pico SDK build of one project in WORK/<name> (configured once, then incremental: the
# SDK is compiled the first time only), and rp2040js installed with `npm ci` from the
# committed package-lock.json into WORK/emu with the harness scripts and a copy of the boot
# ROM (what fixel-sim estimate --cpu cortex-m0plus runs; npm's cache is WORK/npm-cache).
# Both tests share WORK (CTest RESOURCE_LOCK rp2040_work keeps them apart).

not_run() {
  echo "rp2040: NOT RUN: $*"
  exit 77
}

# check_tools SDK BOOTROM: exit 77 when something the tests need is missing.
check_tools() {
  [ -f "$1/pico_sdk_init.cmake" ] || not_run "no Pico SDK at '$1' (set PICO_SDK_PATH)"
  [ -f "$2" ] || not_run "no RP2040 boot ROM at '$2' (set FIXEL_RP2040_BOOTROM)"
  command -v arm-none-eabi-gcc >/dev/null || not_run "arm-none-eabi-gcc not found"
  command -v node >/dev/null || not_run "node not found"
  command -v npm >/dev/null || not_run "npm not found"
}

# build_pico_project NAME SOURCE_DIR WORK SDK GENERATOR [CMAKE_ARGS...]: WORK/NAME.
# Configured again only when the SDK, the arguments or the generator changed.
build_pico_project() {
  local name=$1 dir=$2 work=$3 sdk=$4 generator=$5
  shift 5
  local out="$work/$name" config="$sdk|$generator|$*"
  mkdir -p "$work"
  if [ ! -f "$out/CMakeCache.txt" ] || [ "$(cat "$work/$name-config.txt" 2>/dev/null)" != "$config" ]; then
    rm -rf "$out"
    cmake -S "$dir" -B "$out" -G "$generator" -DPICO_SDK_PATH="$sdk" -DPICO_NO_PICOTOOL=1 \
      -DCMAKE_BUILD_TYPE=Release "$@" >"$work/$name-configure.log" 2>&1 ||
      { cat "$work/$name-configure.log"; echo "rp2040: configuring $dir failed"; exit 1; }
    echo "$config" >"$work/$name-config.txt"
  fi
  cmake --build "$out" --parallel 2 >"$work/$name-build.log" 2>&1 ||
    { tail -n 40 "$work/$name-build.log"; echo "rp2040: building $dir failed"; exit 1; }
}

# build_example SOURCE_DIR WORK SDK GENERATOR SCENEGEN: examples/pico in WORK/pico, with
# fixel_pico_spin on one core (the figures of its README) and the two two-core variants in
# the same tree (run-test.sh and two-cores-test.sh pass the same arguments: one build).
build_example() {
  build_pico_project pico "$1/examples/pico" "$2" "$3" "$4" -DFIXEL_SCENEGEN="$5" -DFIXEL_PICO_CORES=1 \
    -DFIXEL_PICO_TWO_CORE_IMAGES=ON
}

# install_emulator SOURCE_DIR WORK BOOTROM
install_emulator() {
  local src=$1 work=$2 bootrom=$3
  mkdir -p "$work/emu"
  cp "$src/tests/rp2040/package.json" "$src/tests/rp2040/package-lock.json" "$src/tests/rp2040/"*.mjs "$work/emu/"
  cp "$bootrom" "$work/emu/bootrom-b1.bin"
  if ! cmp -s "$work/emu/package-lock.json" "$work/emu/installed-lock.json" ||
     [ ! -f "$work/emu/node_modules/rp2040js/package.json" ]; then
    (cd "$work/emu" && npm ci --cache "$work/npm-cache" --prefer-offline --no-audit --no-fund) ||
      not_run "npm ci could not install rp2040js (registry unreachable and not in $work/npm-cache)"
    cp "$work/emu/package-lock.json" "$work/emu/installed-lock.json"
  fi
}
