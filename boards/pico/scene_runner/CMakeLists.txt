# The Pico scene runner behind fixel-sim estimate --cpu cortex-m0plus (docs/estimate.md):
# a Pico SDK program that reads a serialized scene from flash at run time (any scene file,
# not a baked one), renders one frame while tests/rp2040/estimate.mjs counts its RP2040
# cycles under rp2040js, and checks it. Built by tests/rp2040/build-pico.sh.
#
#   cmake -S boards/pico/scene_runner -B build/pico-runner -DPICO_SDK_PATH=<sdk> -DPICO_NO_PICOTOOL=1
#   cmake --build build/pico-runner    # -> fixel_pico_scene_runner.bin
cmake_minimum_required(VERSION 3.13)

set(PICO_BOARD pico CACHE STRING "Pico SDK board")
include(${CMAKE_CURRENT_LIST_DIR}/../pico_sdk_import.cmake)
project(fixel_pico_scene_runner C CXX ASM)
set(CMAKE_CXX_STANDARD 17)
pico_sdk_init()
include(${CMAKE_CURRENT_LIST_DIR}/../fixel_pico.cmake)

add_executable(fixel_pico_scene_runner scene_runner.cpp ${FIXEL_DIR}/firmware/common/scene_blob.cpp)
target_include_directories(fixel_pico_scene_runner PRIVATE ${FIXEL_DIR}/firmware/common)
target_compile_options(fixel_pico_scene_runner PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -fno-exceptions -fno-rtti>)
target_link_libraries(fixel_pico_scene_runner fixel_pico)
pico_enable_stdio_uart(fixel_pico_scene_runner 1)
pico_enable_stdio_usb(fixel_pico_scene_runner 0)
pico_add_extra_outputs(fixel_pico_scene_runner)
fixel_pico_add_bin(fixel_pico_scene_runner)
