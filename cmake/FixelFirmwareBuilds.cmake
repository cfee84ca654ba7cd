# Drives one cross sub-build per ARM core (and per RISC-V target, below) from the
# host build, so that a host `cmake --build` also builds core + firmware for every
# emulated board, and a host `ctest` can boot them under QEMU. The sub-build trees
# live in <build>/arm/<cpu>/ and <build>/riscv/<target>/ and are rebuilt incrementally (BUILD_ALWAYS just re-runs
# ninja there, which is a no-op when nothing changed).
include(ExternalProject)

# sub-build -> core and build type. Cortex-M0 is the size-constrained target
# (-Os); cortex-m0-o2 builds only the benchmark harness at -O2, so that the M0
# instruction counts can be compared with the M3's at the same optimisation.
# cortex-m4f is the core alone, hard float (what a Cortex-M4F firmware project
# installs and links; examples/m4f-baremetal and tests/packaging use it); every
# other sub-build is soft float.
# cortex-m0-min is the minimal configuration of fixel/config.hpp (Gouraud, RGB565, one
# directional light on the fast lighting path, no clipping, no band sets) at -Os, only the micro:bit line app: its size and its S1 frame are tested (tests/qemu).
set(FIXEL_ARM_TARGETS cortex-m0 cortex-m3 cortex-m4 arm926ej-s cortex-m0-o2 cortex-m4f cortex-m0-min cortex-m33)
set(_bt_cortex-m0 MinSizeRel)
set(_bt_cortex-m3 Release)
set(_bt_cortex-m4 Release)
set(_bt_arm926ej-s Release)
set(_bt_cortex-m0-o2 Release)
set(_cpu_cortex-m0-o2 cortex-m0)
set(_apps_cortex-m0-o2 bench)
set(_bt_cortex-m4f Release)
set(_cpu_cortex-m4f cortex-m4)
set(_fpu_cortex-m4f fpv4-sp-d16)
set(_abi_cortex-m4f hard)
set(_core_only_cortex-m4f ON)
# cortex-m33: the two-core S1 on mps2-an521 (firmware/dual_core) only, at -O2, without the
# DSP extension: QEMU's SSE-200 gives core 0 neither DSP nor FPU (armsse.c CPU0_DSP), and both
# cores run the same image.
set(_bt_cortex-m33 Release)
set(_cpu_cortex-m33 cortex-m33+nodsp)
set(_apps_cortex-m33 dual_core)
set(_bt_cortex-m0-min MinSizeRel)
set(_cpu_cortex-m0-min cortex-m0)
set(_apps_cortex-m0-min lines_scene)
# "|" separates the list (ExternalProject LIST_SEPARATOR).
include(${CMAKE_CURRENT_LIST_DIR}/FixelConfigMinimal.cmake)
string(JOIN "|" _config_cortex-m0-min ${FIXEL_CONFIG_MINIMAL})

# fixel_cross_build(<target> <binary dir> <build type> <apps> <cmake args...>): one cross
# sub-build of this tree (core + firmware) as the ExternalProject <target>; <apps> is the
# FIXEL_FW_APPS list (empty: all), the cmake args name the toolchain file and its core.
function(fixel_cross_build target dir build_type apps)
  ExternalProject_Add(${target}
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${dir}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS
      ${ARGN}
      -DCMAKE_BUILD_TYPE=${build_type}
      "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"
      "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG"
      -DFIXEL_WERROR=${FIXEL_WERROR}
      -DFIXEL_HOST_BINARY_DIR=${CMAKE_BINARY_DIR}
      "-DFIXEL_FW_APPS=${apps}"
    LIST_SEPARATOR "|"
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  # A core-only build needs no generated scene, so it need not wait for the host tools.
  if(TARGET fixel_host_tools AND NOT "-DFIXEL_CORE_ONLY=ON" IN_LIST ARGN)
    add_dependencies(${target} fixel_host_tools)
  endif()
endfunction()

foreach(t IN LISTS FIXEL_ARM_TARGETS)
  set(cpu ${t})
  if(_cpu_${t})
    set(cpu ${_cpu_${t}})
  endif()
  set(abi soft)
  if(_abi_${t})
    set(abi ${_abi_${t}})
  endif()
  set(core_only OFF)
  if(_core_only_${t})
    set(core_only ON)
  endif()
  set(FIXEL_ARM_BUILD_DIR_${t} ${CMAKE_BINARY_DIR}/arm/${t})
  fixel_cross_build(fixel_arm_${t} ${FIXEL_ARM_BUILD_DIR_${t}} ${_bt_${t}} "${_apps_${t}}"
    -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchain-arm-none-eabi.cmake
    -DFIXEL_ARM_CPU=${cpu}
    -DFIXEL_ARM_FLOAT_ABI=${abi}
    "-DFIXEL_ARM_FPU=${_fpu_${t}}"
    -DFIXEL_CORE_ONLY=${core_only}
    "-DFIXEL_CONFIG_DEFINES=${_config_${t}}")
endforeach()

# fixel_no_float_test(<name> <nm> <archive> [<objdump>]): cmake/check-no-float.cmake on
# <archive> as a CTest test (label unit); with <objdump> also the disassembly (no VFP
# arithmetic in a hard-float ARM archive).
function(fixel_no_float_test name nm archive)
  set(objdump "")
  if(ARGC GREATER 3)
    set(objdump ${ARGV3})
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DNM=${nm} -DOBJDUMP=${objdump} -DFILE=${archive}
            -P ${PROJECT_SOURCE_DIR}/cmake/check-no-float.cmake)
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

# RISC-V without an FPU (RV32IMC, the ESP32-C3 / CH32V class), with Debian's
# riscv64-unknown-elf-gcc and picolibc (cmake/toolchain-riscv32-elf.cmake), in
# <build>/riscv/<target>/: rv32imc at -O2 like the M3/M4, and rv32imc-os, the benchmark
# harness only, at -Os like the M0. Skipped with a message when the toolchain or picolibc is
# missing; the RISC-V qemu tests then report SKIP.
set(FIXEL_RISCV_TARGETS rv32imc rv32imc-os)
set(_bt_rv32imc Release)
set(_bt_rv32imc-os MinSizeRel)
set(_arch_rv32imc-os rv32imc)
set(_apps_rv32imc-os bench)
find_program(FIXEL_RISCV_GCC riscv64-unknown-elf-gcc)
set(FIXEL_RISCV_FIRMWARE OFF)
set(_rv_why "riscv64-unknown-elf-gcc not found (apt-get install gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf)")
if(FIXEL_RISCV_GCC)
  execute_process(COMMAND ${FIXEL_RISCV_GCC} -print-file-name=picolibc.specs
                  OUTPUT_VARIABLE _rv_picolibc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(IS_ABSOLUTE "${_rv_picolibc}" AND EXISTS "${_rv_picolibc}")
    set(FIXEL_RISCV_FIRMWARE ON)
    string(JOIN ", " _rv_list ${FIXEL_RISCV_TARGETS})
    set(_rv_why "${FIXEL_RISCV_GCC}, picolibc (${_rv_list})")
  else()
    set(_rv_why "picolibc for riscv64-unknown-elf not found (apt-get install picolibc-riscv64-unknown-elf)")
  endif()
endif()
if(NOT FIXEL_RISCV_FIRMWARE)
  message(STATUS "fixel: RISC-V firmware skipped: ${_rv_why}")
endif()
if(COMMAND fixel_feature)
  fixel_feature("riscv firmware" ${FIXEL_RISCV_FIRMWARE} "${_rv_why}")
endif()
if(FIXEL_RISCV_FIRMWARE)
  foreach(t IN LISTS FIXEL_RISCV_TARGETS)
    set(arch ${t})
    if(_arch_${t})
      set(arch ${_arch_${t}})
    endif()
    set(FIXEL_RISCV_BUILD_DIR_${t} ${CMAKE_BINARY_DIR}/riscv/${t})
    fixel_cross_build(fixel_riscv_${t} ${FIXEL_RISCV_BUILD_DIR_${t}} ${_bt_${t}} "${_apps_${t}}"
      -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchain-riscv32-elf.cmake
      -DFIXEL_RISCV_ARCH=${arch})
    if(_apps_${t})
      continue()  # a harness-only build: its core is the same sources as ${arch}'s
    endif()
    fixel_no_float_test(core_no_float_${t} riscv64-unknown-elf-nm
                        ${FIXEL_RISCV_BUILD_DIR_${t}}/core/libfixel_core.a)
    # The check itself must see RISC-V soft float: a probe archive of float and double code
    # (firmware/riscv/float_probe.cpp) has to be rejected, naming libgcc's soft-float calls.
    fixel_no_float_test(no_float_check_catches_${t}_float riscv64-unknown-elf-nm
                        ${FIXEL_RISCV_BUILD_DIR_${t}}/probe/libfw_float_probe.a)
    set_tests_properties(no_float_check_catches_${t}_float PROPERTIES
      PASS_REGULAR_EXPRESSION "forbidden symbols: .*__adddf3.*__addsf3.*__divdf3.*__divsf3.*__extendsfdf2.*__fixdfsi.*__fixsfsi.*__floatsidf.*__floatsisf.*__muldf3.*__mulsf3")
  endforeach()
endif()
# The same no-float check as the cross build's post-build step, visible in ctest
# (on the hard-float archive also the disassembly: no VFP arithmetic).
foreach(cpu cortex-m0 cortex-m3 cortex-m4f)
  fixel_no_float_test(core_no_float_${cpu} arm-none-eabi-nm ${FIXEL_ARM_BUILD_DIR_${cpu}}/core/libfixel_core.a
                      arm-none-eabi-objdump)
endforeach()

# Core code size on Cortex-M0 at -Os (the cortex-m0 sub-build is MinSizeRel),
# tables (.rodata) excluded, every archive member counted. Reported, not a test
# gate:
#   cmake --build <build> --target fixel_core_size_m0
add_custom_target(fixel_core_size_m0
  COMMAND ${CMAKE_COMMAND} -DSIZE=arm-none-eabi-size
          -DFILE=${FIXEL_ARM_BUILD_DIR_cortex-m0}/core/libfixel_core.a
          -P ${PROJECT_SOURCE_DIR}/firmware/core-size.cmake
  DEPENDS fixel_arm_cortex-m0
  COMMENT "fixel core text size on Cortex-M0 -Os"
  VERBATIM)

# The scene -> const C++ data generator and the generated scene headers.
include(${PROJECT_SOURCE_DIR}/firmware/scenegen/host.cmake)
