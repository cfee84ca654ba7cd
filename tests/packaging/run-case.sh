#!/usr/bin/env bash
# One packaging test: tests/packaging/run-case.sh <case>, from CTest (CMakeLists.txt here
# sets the environment). Each case configures, builds and runs a consumer of fixel's core
# in a scratch directory under the build tree and compares its frame line with the host
# render of the same scene by the project's own build (fixel_cube_reference): they must be
# identical, and the consumer's own checks (fixel_cube.hpp) must pass. Exit 77 (CTest: not
# run) when a tool the case needs is missing.
set -euo pipefail
case_name=$1
: "${FIXEL_ROOT:?}" "${SCRATCH:?}" "${REFERENCE:?}" "${GENERATOR:?}" "${HOST_CXX:?}"
examples=$FIXEL_ROOT/examples

skip() { echo "not run: $*"; exit 77; }
fail() { echo "FAIL (packaging.$case_name): $*" >&2; exit 1; }
need() { command -v "$1" > /dev/null || skip "$1 not found"; }

dir=$SCRATCH/$case_name
rm -rf "$dir"
mkdir -p "$dir"
launcher=()
if [ -n "${CCACHE:-}" ]; then
  launcher=("-DCMAKE_CXX_COMPILER_LAUNCHER=$CCACHE" "-DCMAKE_C_COMPILER_LAUNCHER=$CCACHE")
fi
# The warning set of the core, for the consumers' own code (the headers must be clean).
warnings="-Wall -Wextra -Wconversion -Wsign-conversion -Wshadow"

# configure <source> <build dir> <cmake args...>; logs next to the build dir.
configure() {
  local src=$1 bld=$2
  shift 2
  cmake -S "$src" -B "$bld" -G "$GENERATOR" "${launcher[@]}" "$@" > "$bld.configure.log" 2>&1 ||
    { cat "$bld.configure.log"; fail "configuring $src failed"; }
}
build() {
  cmake --build "$1" -j2 > "$1.build.log" 2>&1 || { cat "$1.build.log"; fail "building $1 failed"; }
}
no_warnings() {
  if grep -n "warning:" "$1"; then fail "compiler warnings in $1"; fi
}
# A core-only configure must not look for any host dependency.
no_host_deps() {
  if grep -nE "Found (PNG|nlohmann_json|tinyobjloader|CLI11|Catch2)|libgpiod|libusb" "$1"; then
    fail "a core-only configure looked for host dependencies ($1)"
  fi
}
# installed_ok <prefix>: the files of the install, and no architecture flag forced on consumers.
installed_ok() {
  local p=$1 f
  for f in include/fixel/renderer.hpp include/fixel/fixed.hpp lib/libfixel_core.a \
           lib/cmake/fixel/fixelConfig.cmake lib/cmake/fixel/fixelConfigVersion.cmake \
           lib/cmake/fixel/fixelTargets.cmake lib/pkgconfig/fixel-core.pc; do
    [ -f "$p/$f" ] || fail "install into $p lacks $f"
  done
  if grep -nE -- "-m(cpu|fpu|float-abi|thumb|arch)" "$p"/lib/cmake/fixel/*.cmake "$p/lib/pkgconfig/fixel-core.pc"; then
    fail "the installed package forces architecture flags on its consumers"
  fi
}
# same_frame <command...>: the command's line equals the host reference's line.
same_frame() {
  local want got
  want=$("$REFERENCE") || fail "the host reference render failed: $want"
  got=$("$@") || fail "the consumer's frame failed its own checks: $got"
  echo "host reference: $want"
  echo "consumer:       $got"
  [[ $want == "FIXEL CUBE hash="*" ok=1" ]] || fail "unexpected reference line"
  [ "$got" = "$want" ] || fail "the consumer's frame differs from the host render"
}

release=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=$HOST_CXX")
case $case_name in
  release-install)  # plain -O3 Release of the top level with FIXEL_CORE_ONLY, no FIXEL_WERROR
    configure "$FIXEL_ROOT" "$dir/build" "${release[@]}" -DFIXEL_CORE_ONLY=ON
    no_host_deps "$dir/build.configure.log"
    build "$dir/build"
    no_warnings "$dir/build.build.log"
    rm -rf "$SCRATCH/prefix-top"
    cmake --install "$dir/build" --prefix "$SCRATCH/prefix-top" > "$dir/install.log"
    installed_ok "$SCRATCH/prefix-top"
    echo "installed into $SCRATCH/prefix-top"
    ;;
  install-core)  # core/ on its own, warnings as errors (the flags of add-subdirectory: ccache shares)
    configure "$FIXEL_ROOT/core" "$dir/build" "${release[@]}" -DFIXEL_WERROR=ON "-DCMAKE_CXX_FLAGS=$warnings -Werror"
    build "$dir/build"
    rm -rf "$SCRATCH/prefix-core"
    cmake --install "$dir/build" --prefix "$SCRATCH/prefix-core" > "$dir/install.log"
    installed_ok "$SCRATCH/prefix-core"
    echo "installed into $SCRATCH/prefix-core"
    ;;
  add-subdirectory)
    configure "$examples/consumers/add-subdirectory" "$dir/build" "${release[@]}" -DFIXEL_WERROR=ON \
      "-DCMAKE_CXX_FLAGS=$warnings -Werror" "-DFIXEL_SOURCE_DIR=$FIXEL_ROOT"
    build "$dir/build"
    same_frame "$dir/build/fixel_cube"
    ;;
  fetch-content)  # the flags of release-install (ccache shares the core's objects)
    configure "$examples/consumers/fetch-content" "$dir/build" "${release[@]}" "-DFIXEL_SOURCE_DIR=$FIXEL_ROOT"
    no_host_deps "$dir/build.configure.log"
    build "$dir/build"
    no_warnings "$dir/build.build.log"
    same_frame "$dir/build/fixel_cube"
    ;;
  find-package)  # the host consumer of the plain Release install: -O3, no -Werror, no warnings
    configure "$examples/consumers/find-package" "$dir/build" "${release[@]}" "-DCMAKE_CXX_FLAGS=$warnings" \
      "-DCMAKE_PREFIX_PATH=$SCRATCH/prefix-top"
    build "$dir/build"
    no_warnings "$dir/build.build.log"
    same_frame "$dir/build/fixel_cube"
    ;;
  pkg-config)
    need pkg-config
    need make
    export PKG_CONFIG_PATH=$SCRATCH/prefix-core/lib/pkgconfig
    echo "pkg-config --cflags --libs fixel-core: $(pkg-config --cflags --libs fixel-core)"
    cxx=$HOST_CXX
    [ -n "${CCACHE:-}" ] && cxx="$CCACHE $HOST_CXX"
    make -f "$examples/consumers/pkg-config/Makefile" OUT="$dir" CXX="$cxx" > "$dir/make.log" 2>&1 ||
      { cat "$dir/make.log"; fail "make failed"; }
    same_frame "$dir/fixel_cube"
    ;;
  clang)  # the core and a consumer with clang, -Wall -Wextra -Wconversion ... -Werror
    need clang++
    configure "$examples/consumers/add-subdirectory" "$dir/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_COMPILER=clang++ -DFIXEL_WERROR=ON "-DCMAKE_CXX_FLAGS=$warnings -Werror" \
      "-DFIXEL_SOURCE_DIR=$FIXEL_ROOT"
    build "$dir/build"
    same_frame "$dir/build/fixel_cube"
    ;;
  m4f-qemu)  # the installed hard-float core in a Cortex-M4F image under QEMU mps2-an386
    need arm-none-eabi-gcc
    need qemu-system-arm
    [ -n "${ARM_M4F_BUILD:-}" ] || skip "no ARM sub-builds in this build (FIXEL_FIRMWARE=OFF)"
    [ -f "$ARM_M4F_BUILD/core/libfixel_core.a" ] || fail "no hard-float core build in $ARM_M4F_BUILD"
    cmake --install "$ARM_M4F_BUILD" --prefix "$dir/prefix" > "$dir/install.log"
    installed_ok "$dir/prefix"
    cmake -DNM=arm-none-eabi-nm -DOBJDUMP=arm-none-eabi-objdump -DFILE="$dir/prefix/lib/libfixel_core.a" \
      -P "$FIXEL_ROOT/cmake/check-no-float.cmake"
    attrs=$(arm-none-eabi-readelf -A "$dir/prefix/lib/libfixel_core.a")
    [[ $attrs == *"Tag_ABI_VFP_args: VFP registers"* ]] || fail "the installed archive is not hard float"
    configure "$examples/m4f-baremetal" "$dir/build" -DCMAKE_BUILD_TYPE=Release \
      "-DCMAKE_TOOLCHAIN_FILE=$FIXEL_ROOT/cmake/toolchain-arm-none-eabi.cmake" \
      -DFIXEL_ARM_CPU=cortex-m4 -DFIXEL_ARM_FPU=fpv4-sp-d16 -DFIXEL_ARM_FLOAT_ABI=hard \
      "-DCMAKE_PREFIX_PATH=$dir/prefix" "-DFIXEL_SOURCE_DIR=$FIXEL_ROOT"
    build "$dir/build"
    no_warnings "$dir/build.build.log"
    # The semihosting console goes to QEMU's stderr; -icount makes the run deterministic.
    run_m4f() {
      timeout 60 qemu-system-arm -M mps2-an386 -icount shift=0 -display none -monitor none \
        -serial none -nodefaults -semihosting-config enable=on,target=native \
        -kernel "$dir/build/m4f_cube.elf" 2>&1 | grep "^FIXEL"
      return "${PIPESTATUS[0]}"
    }
    same_frame run_m4f
    ;;
  *)
    fail "unknown case"
    ;;
esac
