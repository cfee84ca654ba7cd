# Drives one cross sub-build per ARM core from the host build, so that a host
# `cmake --build` also builds core + firmware for every emulated board, and a
# host `ctest` can boot them under QEMU. The sub-build trees live in
# <build>/arm/<cpu>/ and are rebuilt incrementally (BUILD_ALWAYS just re-runs
# ninja there, which is a no-op when nothing changed).
include(ExternalProject)

# sub-build -> core and build type. Cortex-M0 is the size-constrained target
# (-Os); cortex-m0-o2 builds only the benchmark harness at -O2, so that the M0
# instruction counts can be compared with the M3's at the same optimisation.
# cortex-m4f is the core alone, hard float (what a Cortex-M4F firmware project
# installs and links; examples/m4f-baremetal and tests/packaging use it); every
# other sub-build is soft float.
set(FIXEL_ARM_TARGETS cortex-m0 cortex-m3 cortex-m4 arm926ej-s cortex-m0-o2 cortex-m4f)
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
  ExternalProject_Add(fixel_arm_${t}
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${FIXEL_ARM_BUILD_DIR_${t}}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchain-arm-none-eabi.cmake
      -DFIXEL_ARM_CPU=${cpu}
      -DFIXEL_ARM_FLOAT_ABI=${abi}
      "-DFIXEL_ARM_FPU=${_fpu_${t}}"
      -DFIXEL_CORE_ONLY=${core_only}
      -DFIXEL_WERROR=${FIXEL_WERROR}
      -DCMAKE_BUILD_TYPE=${_bt_${t}}
      "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"
      "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG"
      -DFIXEL_HOST_BINARY_DIR=${CMAKE_BINARY_DIR}
      "-DFIXEL_FW_APPS=${_apps_${t}}"
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  if(TARGET fixel_host_tools AND NOT core_only)
    add_dependencies(fixel_arm_${t} fixel_host_tools)
  endif()
endforeach()

# The same no-float check as the cross build's post-build step, visible in ctest
# (on the hard-float archive also the disassembly: no VFP arithmetic).
foreach(cpu cortex-m0 cortex-m3 cortex-m4f)
  add_test(NAME core_no_float_${cpu}
    COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm -DOBJDUMP=arm-none-eabi-objdump
            -DFILE=${FIXEL_ARM_BUILD_DIR_${cpu}}/core/libfixel_core.a
            -P ${PROJECT_SOURCE_DIR}/cmake/check-no-float.cmake)
  set_tests_properties(core_no_float_${cpu} PROPERTIES LABELS unit)
endforeach()

# Core code size on Cortex-M0 at -Os (the cortex-m0 sub-build is MinSizeRel),
# tables (.rodata) excluded, every archive member counted. A goal of issue 6
# (<= 16 KiB), reported, not a test gate:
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
