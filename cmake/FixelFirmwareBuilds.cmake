# Drives one cross sub-build per ARM core from the host build, so that a host
# `cmake --build` also builds core + firmware for every emulated board, and a
# host `ctest` can boot them under QEMU. The sub-build trees live in
# <build>/arm/<cpu>/ and are rebuilt incrementally (BUILD_ALWAYS just re-runs
# ninja there, which is a no-op when nothing changed).
include(ExternalProject)

# cpu -> build type. Cortex-M0 is the size-constrained target (-Os).
set(FIXEL_ARM_TARGETS cortex-m0 cortex-m3 cortex-m4 arm926ej-s)
set(_bt_cortex-m0 MinSizeRel)
set(_bt_cortex-m3 Release)
set(_bt_cortex-m4 Release)
set(_bt_arm926ej-s Release)

foreach(cpu IN LISTS FIXEL_ARM_TARGETS)
  set(FIXEL_ARM_BUILD_DIR_${cpu} ${CMAKE_BINARY_DIR}/arm/${cpu})
  ExternalProject_Add(fixel_arm_${cpu}
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${FIXEL_ARM_BUILD_DIR_${cpu}}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchain-arm-none-eabi.cmake
      -DFIXEL_ARM_CPU=${cpu}
      -DCMAKE_BUILD_TYPE=${_bt_${cpu}}
      "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"
      "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG"
      -DFIXEL_HOST_BINARY_DIR=${CMAKE_BINARY_DIR}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  if(TARGET fixel_host_tools)
    add_dependencies(fixel_arm_${cpu} fixel_host_tools)
  endif()
endforeach()

# The same no-float check as the cross build's post-build step, visible in ctest.
foreach(cpu cortex-m0 cortex-m3)
  add_test(NAME core_no_float_${cpu}
    COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm
            -DFILE=${FIXEL_ARM_BUILD_DIR_${cpu}}/core/libfixel_core.a
            -P ${PROJECT_SOURCE_DIR}/cmake/check-no-float.cmake)
  set_tests_properties(core_no_float_${cpu} PROPERTIES LABELS unit)
endforeach()
