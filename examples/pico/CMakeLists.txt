# fixel on a Raspberry Pi Pico (RP2040): a lit model turned a step per frame, rendered
# by the fixel core into an ST7789 240x240 panel over SPI0 with DMA. See README.md.
#
#   cmake -S examples/pico -B build/pico -DPICO_SDK_PATH=<sdk> \
#         -DFIXEL_SCENEGEN=<host build>/.../fixel-scenegen
#   cmake --build build/pico          # -> build/pico/fixel_pico_spin.uf2 / .elf / .bin
cmake_minimum_required(VERSION 3.13)

set(PICO_BOARD pico CACHE STRING "Pico SDK board")
include(${CMAKE_CURRENT_LIST_DIR}/pico_sdk_import.cmake)
project(fixel_pico_spin C CXX ASM)
set(CMAKE_CXX_STANDARD 17)
pico_sdk_init()

# The renderer: fixel's core/ builds on its own as a subdirectory.
set(FIXEL_DIR ${CMAKE_CURRENT_LIST_DIR}/../.. CACHE PATH "fixel source tree")
add_subdirectory(${FIXEL_DIR}/core ${CMAKE_BINARY_DIR}/fixel_core)

# The scene, baked at build time into constant data (flash) by fixel's host tool
# fixel-scenegen (firmware/README.md), built by the host build of fixel.
set(FIXEL_SCENEGEN "" CACHE FILEPATH "the fixel-scenegen host tool (from a host build of fixel)")
set(FIXEL_PICO_SCENE ${CMAKE_CURRENT_LIST_DIR}/scene/pico-torus.json CACHE FILEPATH
    "scene JSON to bake (240x240 rgb565_be)")
if(NOT EXISTS "${FIXEL_SCENEGEN}")
  message(FATAL_ERROR "FIXEL_SCENEGEN='${FIXEL_SCENEGEN}' is not a file: build fixel's host tool "
          "(cmake -S <fixel> -B build && cmake --build build --target fixel-scenegen) and pass "
          "-DFIXEL_SCENEGEN=<path to fixel-scenegen>")
endif()
set(_gen ${CMAKE_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${_gen}/scene_pico.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
  COMMAND ${FIXEL_SCENEGEN} --scene ${FIXEL_PICO_SCENE} --name pico_scene --out ${_gen}/scene_pico.hpp
  DEPENDS ${FIXEL_SCENEGEN} ${FIXEL_PICO_SCENE}
  COMMENT "fixel-scenegen ${FIXEL_PICO_SCENE} -> scene_pico.hpp"
  VERBATIM)
add_custom_target(fixel_pico_scene DEPENDS ${_gen}/scene_pico.hpp)

# Line output: dma (the renderer fills FIXEL_PICO_LINE_BUFFERS caller-owned buffers that the
# DMA sends while the next line renders) or blocking (each line waited for on the wire).
set(FIXEL_PICO_OUTPUT dma CACHE STRING "line output: dma or blocking")
set_property(CACHE FIXEL_PICO_OUTPUT PROPERTY STRINGS dma blocking)
set(FIXEL_PICO_LINE_BUFFERS 2 CACHE STRING "line buffers for dma output (2..8)")
if(FIXEL_PICO_OUTPUT STREQUAL "blocking")
  set(_fixel_pico_buffers 0)
elseif(FIXEL_PICO_OUTPUT STREQUAL "dma" AND FIXEL_PICO_LINE_BUFFERS GREATER_EQUAL 2 AND FIXEL_PICO_LINE_BUFFERS LESS_EQUAL 8)
  set(_fixel_pico_buffers ${FIXEL_PICO_LINE_BUFFERS})
else()
  message(FATAL_ERROR "FIXEL_PICO_OUTPUT='${FIXEL_PICO_OUTPUT}' FIXEL_PICO_LINE_BUFFERS='${FIXEL_PICO_LINE_BUFFERS}': "
          "expected dma with 2..8 buffers, or blocking")
endif()
add_executable(fixel_pico_spin src/main.cpp src/pico_spi_bus.cpp)
target_compile_definitions(fixel_pico_spin PRIVATE FIXEL_PICO_LINE_BUFFERS=${_fixel_pico_buffers})
add_dependencies(fixel_pico_spin fixel_pico_scene)
target_include_directories(fixel_pico_spin PRIVATE src ${_gen} ${FIXEL_DIR}/firmware/common)
target_compile_options(fixel_pico_spin PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -fno-exceptions -fno-rtti>)
target_link_libraries(fixel_pico_spin fixel::core pico_stdlib hardware_spi hardware_dma hardware_pll hardware_clocks hardware_irq hardware_sync)
# Reports go out on UART0 (GP0); USB stdio is not used.
pico_enable_stdio_uart(fixel_pico_spin 1)
pico_enable_stdio_usb(fixel_pico_spin 0)
pico_add_extra_outputs(fixel_pico_spin)
# A raw image for loaders that take one (the emulator test loads it at flash offset 0).
add_custom_command(TARGET fixel_pico_spin POST_BUILD
  COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:fixel_pico_spin> ${CMAKE_BINARY_DIR}/fixel_pico_spin.bin
  VERBATIM)
