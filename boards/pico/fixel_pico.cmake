# fixel_pico: fixel on a Raspberry Pi Pico (README.md beside this file says what it owns).
# In a Pico SDK project, after pico_sdk_init():
#
#   include(<fixel>/boards/pico/fixel_pico.cmake)
#   target_link_libraries(my_app fixel_pico)
#
# It adds fixel's core (unless the project already has fixel::core) and the INTERFACE
# library fixel_pico (SDK style: its sources compile into each program that links it), and
# two helpers:
#   fixel_pico_bake_scene(<target> <scene.json> <namespace> <header>): bakes a scene JSON
#     into constant data at build time with FIXEL_SCENEGEN (fixel's host tool), as
#     <binary dir>/generated/<header>, namespace fw::scenes::<namespace>, on <target>'s
#     include path.
#   fixel_pico_add_bin(<target>): also writes <binary dir>/<target>.bin, the raw flash image
#     (for loaders and the emulator; the SDK's .uf2 needs picotool).
#   fixel_pico_cores(<target> [CORES 1|2] [CORE1 launch|inline]): how many cores render each
#     frame of <target> (default: the cache options below); sets FIXEL_PICO_CORES for
#     fixel::pico::CoresRenderer and, with 2, adds DualCore and pico_multicore.
# Options (cache): FIXEL_PICO_OUTPUT dma|blocking, FIXEL_PICO_LINE_BUFFERS 2..8,
# FIXEL_PICO_LINE_BYTES (each buffer; at least a panel line: 480 for 240 px RGB565),
# FIXEL_PICO_CORES 1|2 and FIXEL_PICO_CORE1 launch|inline (fixel_pico_cores' defaults).
include_guard(GLOBAL)
set(FIXEL_PICO_DIR ${CMAKE_CURRENT_LIST_DIR})
get_filename_component(_fixel_pico_root ${CMAKE_CURRENT_LIST_DIR}/../.. ABSOLUTE)
set(FIXEL_DIR ${_fixel_pico_root} CACHE PATH "fixel source tree")
if(NOT TARGET fixel::core)
  add_subdirectory(${FIXEL_DIR}/core ${CMAKE_BINARY_DIR}/fixel_core)
endif()

# Line output: dma (the renderer fills FIXEL_PICO_LINE_BUFFERS buffers that the DMA sends
# while the next line renders) or blocking (each line waited for on the wire).
set(FIXEL_PICO_OUTPUT dma CACHE STRING "line output: dma or blocking")
set_property(CACHE FIXEL_PICO_OUTPUT PROPERTY STRINGS dma blocking)
set(FIXEL_PICO_LINE_BUFFERS 2 CACHE STRING "line buffers for dma output (2..8)")
set(FIXEL_PICO_LINE_BYTES 480 CACHE STRING "bytes of each line buffer: a panel line (480: 240 px RGB565)")
if(FIXEL_PICO_OUTPUT STREQUAL "blocking")
  set(_fixel_pico_buffers 0)
elseif(FIXEL_PICO_OUTPUT STREQUAL "dma" AND FIXEL_PICO_LINE_BUFFERS GREATER_EQUAL 2 AND FIXEL_PICO_LINE_BUFFERS LESS_EQUAL 8)
  set(_fixel_pico_buffers ${FIXEL_PICO_LINE_BUFFERS})
else()
  message(FATAL_ERROR "FIXEL_PICO_OUTPUT='${FIXEL_PICO_OUTPUT}' FIXEL_PICO_LINE_BUFFERS='${FIXEL_PICO_LINE_BUFFERS}': "
          "expected dma with 2..8 buffers, or blocking")
endif()

add_library(fixel_pico INTERFACE)
target_sources(fixel_pico INTERFACE ${FIXEL_PICO_DIR}/src/clocks.cpp ${FIXEL_PICO_DIR}/src/spi_bus.cpp
               ${FIXEL_PICO_DIR}/src/st7789_display.cpp)
target_include_directories(fixel_pico INTERFACE ${FIXEL_PICO_DIR}/include)
target_compile_definitions(fixel_pico INTERFACE FIXEL_PICO_LINE_BUFFERS=${_fixel_pico_buffers}
                           FIXEL_PICO_LINE_BYTES=${FIXEL_PICO_LINE_BYTES})
target_link_libraries(fixel_pico INTERFACE fixel::core pico_stdlib hardware_spi hardware_dma hardware_pll
                      hardware_clocks hardware_irq hardware_sync)

# Cores: 2 (the default) renders the top half of each frame on core 0 and the bottom half on
# core 1 (dual_core.hpp); 1 renders it on core 0 alone. CORE1 inline renders core 1's half
# on core 0 first, without starting core 1: for an emulator with core 0 only.
set(FIXEL_PICO_CORES 2 CACHE STRING "cores that render each frame: 1 or 2")
set_property(CACHE FIXEL_PICO_CORES PROPERTY STRINGS 1 2)
set(FIXEL_PICO_CORE1 launch CACHE STRING "with 2 cores: launch (multicore_launch_core1) or inline (core 0 renders both halves)")
set_property(CACHE FIXEL_PICO_CORE1 PROPERTY STRINGS launch inline)
function(fixel_pico_cores target)
  cmake_parse_arguments(arg "" "CORES;CORE1" "" ${ARGN})
  if(NOT arg_CORES)
    set(arg_CORES ${FIXEL_PICO_CORES})
  endif()
  if(NOT arg_CORE1)
    set(arg_CORE1 ${FIXEL_PICO_CORE1})
  endif()
  if(arg_CORES STREQUAL "1")
    target_compile_definitions(${target} PRIVATE FIXEL_PICO_CORES=1)
  elseif(arg_CORES STREQUAL "2" AND arg_CORE1 MATCHES "^(launch|inline)$")
    target_sources(${target} PRIVATE ${FIXEL_PICO_DIR}/src/dual_core.cpp)
    if(arg_CORE1 STREQUAL "inline")
      target_compile_definitions(${target} PRIVATE FIXEL_PICO_CORES=2 FIXEL_PICO_CORE1_INLINE=1)
    else()
      # Core 1's stack: all of SCRATCH_X (4 KiB) instead of the SDK's 2 KiB. The renderer
      # needs more than 2 KiB: core 0 reaches 2,656 B on one core and 2,912 B inline
      # (rp2040js, lowest SP over 3 frames), and core 1 runs the same path.
      target_compile_definitions(${target} PRIVATE FIXEL_PICO_CORES=2 FIXEL_PICO_CORE1_INLINE=0
                                 PICO_CORE1_STACK_SIZE=0x1000)
      target_link_libraries(${target} pico_multicore)
    endif()
  else()
    message(FATAL_ERROR "fixel_pico_cores(${target}): CORES='${arg_CORES}' CORE1='${arg_CORE1}': "
            "expected CORES 1, or 2 with CORE1 launch or inline")
  endif()
endfunction()

set(FIXEL_SCENEGEN "" CACHE FILEPATH "the fixel-scenegen host tool (from a host build of fixel)")
function(fixel_pico_bake_scene target json namespace header)
  if(NOT EXISTS "${FIXEL_SCENEGEN}")
    message(FATAL_ERROR "FIXEL_SCENEGEN='${FIXEL_SCENEGEN}' is not a file: build fixel's host tool "
            "(cmake -S <fixel> -B build && cmake --build build --target fixel-scenegen) and pass "
            "-DFIXEL_SCENEGEN=<path to fixel-scenegen>")
  endif()
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_custom_command(OUTPUT ${gen}/${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
    COMMAND ${FIXEL_SCENEGEN} --scene ${json} --name ${namespace} --out ${gen}/${header}
    DEPENDS ${FIXEL_SCENEGEN} ${json}
    COMMENT "fixel-scenegen ${json} -> ${header}"
    VERBATIM)
  add_custom_target(${target}_${namespace} DEPENDS ${gen}/${header})
  add_dependencies(${target} ${target}_${namespace})
  target_include_directories(${target} PRIVATE ${gen})
endfunction()

function(fixel_pico_add_bin target)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${target}> ${CMAKE_CURRENT_BINARY_DIR}/${target}.bin
    VERBATIM)
endfunction()
