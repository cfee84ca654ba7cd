# fixel: fixed-point scanline rasterizer for microcontrollers and small displays.
#
# One tree, two kinds of build:
#  - host (native): core + host_sim + boards glue + tests; it also drives the
#    Cortex-M/ARM firmware sub-builds (ExternalProject) when arm-none-eabi-gcc
#    is present, so that one `ctest` covers host, emulated boards and the
#    no-float check.
#  - cross (CMAKE_CROSSCOMPILING, toolchain file in cmake/): core + firmware.
# With FIXEL_CORE_ONLY=ON (the default when fixel is not the top-level project, e.g.
# FetchContent) only core/ is configured: no host dependency is looked for.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/cmake/FixelVersion.cmake)
project(fixel VERSION ${FIXEL_VERSION} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

include(FixelOptions)
include(FixelSummary)

add_subdirectory(core)

if(FIXEL_CORE_ONLY)
  fixel_feature("host and firmware" OFF "FIXEL_CORE_ONLY=ON")
elseif(CMAKE_CROSSCOMPILING)
  add_subdirectory(firmware)
else()
  include(FixelHostDeps)
  include(FixelHostTargets)
  enable_testing()
  add_subdirectory(boards)  # transports and board descriptions: core only
  add_subdirectory(host_sim)
  add_subdirectory(examples)
  if(FIXEL_FIRMWARE)
    include(FixelFirmwareBuilds)
  endif()
  if(FIXEL_TESTS)
    add_subdirectory(tests)
  endif()
endif()

fixel_print_summary()
