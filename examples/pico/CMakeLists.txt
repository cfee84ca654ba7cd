# fixel on a Raspberry Pi Pico (RP2040): a lit model turned a step per frame, rendered by
# the fixel core into an ST7789 240x240 panel over SPI0 with DMA. See README.md. The board
# side (SPI + DMA bus, clocks, panel and line buffers) is boards/pico's fixel_pico library.
#
#   cmake -S examples/pico -B build/pico -DPICO_SDK_PATH=<sdk> \
#         -DFIXEL_SCENEGEN=<host build>/.../fixel-scenegen
#   cmake --build build/pico          # -> build/pico/fixel_pico_spin.uf2 / .elf / .bin
cmake_minimum_required(VERSION 3.13)

set(PICO_BOARD pico CACHE STRING "Pico SDK board")
include(${CMAKE_CURRENT_LIST_DIR}/../../boards/pico/pico_sdk_import.cmake)
project(fixel_pico_spin C CXX ASM)
set(CMAKE_CXX_STANDARD 17)
pico_sdk_init()
include(${CMAKE_CURRENT_LIST_DIR}/../../boards/pico/fixel_pico.cmake)

set(FIXEL_PICO_SCENE ${CMAKE_CURRENT_LIST_DIR}/scene/pico-torus.json CACHE FILEPATH
    "scene JSON to bake (240x240 rgb565_be)")
# fixel_pico_spin: the image, on FIXEL_PICO_CORES cores (fixel_pico.cmake; 2 by default).
function(spin_image name)
  add_executable(${name} src/main.cpp)
  fixel_pico_bake_scene(${name} ${FIXEL_PICO_SCENE} pico_scene scene_pico.hpp)
  target_include_directories(${name} PRIVATE src ${FIXEL_DIR}/firmware/common)
  target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -fno-exceptions -fno-rtti>)
  target_link_libraries(${name} fixel_pico)
  fixel_pico_cores(${name} ${ARGN})
  # Reports go out on UART0 (GP0); USB stdio is not used.
  pico_enable_stdio_uart(${name} 1)
  pico_enable_stdio_usb(${name} 0)
  pico_add_extra_outputs(${name})
  fixel_pico_add_bin(${name})
endfunction()
spin_image(fixel_pico_spin)
# The two-core variants in the same build tree, for tests/rp2040 (which builds fixel_pico_spin
# with one core): fixel's core library is compiled once for all three.
option(FIXEL_PICO_TWO_CORE_IMAGES "also build fixel_pico_spin_2cores and fixel_pico_spin_2cores_inline" OFF)
if(FIXEL_PICO_TWO_CORE_IMAGES)
  spin_image(fixel_pico_spin_2cores CORES 2 CORE1 launch)
  spin_image(fixel_pico_spin_2cores_inline CORES 2 CORE1 inline)
endif()
