# A Cortex-M4F hard-float image for QEMU's mps2-an386 (Cortex-M4 with FPU) that links an
# INSTALLED fixel through its CMake package:
#
#   cmake --preset cortex-m4f && cmake --build --preset cortex-m4f
#   cmake --install build/cortex-m4f --prefix /tmp/fixel-m4f
#   cmake -S examples/m4f-baremetal -B build/m4f-example \
#     -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-arm-none-eabi.cmake \
#     -DFIXEL_ARM_CPU=cortex-m4 -DFIXEL_ARM_FPU=fpv4-sp-d16 -DFIXEL_ARM_FLOAT_ABI=hard \
#     -DCMAKE_PREFIX_PATH=/tmp/fixel-m4f
#   cmake --build build/m4f-example
#   qemu-system-arm -M mps2-an386 -icount shift=0 -nographic -semihosting \
#     -kernel build/m4f-example/m4f_cube.elf
#
# The start-up code (vector table, Reset_Handler, which enables the FPU in a hard-float
# build, .data/.bss), the semihosting console and the linker script are fixel's own
# firmware runtime (firmware/common, firmware/ld), compiled here from the source tree; a
# real project brings its vendor's start-up instead, with the same FPU enable
# (docs/porting-hard-float.md).
cmake_minimum_required(VERSION 3.16)
project(fixel_m4f_baremetal LANGUAGES CXX)

find_package(fixel 0.1 CONFIG REQUIRED)

set(FIXEL_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/../.. CACHE PATH "fixel source tree (firmware runtime)")
set(_fw ${FIXEL_SOURCE_DIR}/firmware)

add_executable(m4f_cube main.cpp
  ${_fw}/common/startup_cortexm.cpp ${_fw}/common/runtime.cpp ${_fw}/common/semihost.cpp)
set_target_properties(m4f_cube PROPERTIES SUFFIX ".elf")
target_include_directories(m4f_cube PRIVATE ${_fw}/common ${CMAKE_CURRENT_LIST_DIR}/../consumers/common)
target_compile_options(m4f_cube PRIVATE -Wall -Wextra -fno-exceptions -fno-rtti -fno-threadsafe-statics)
target_link_libraries(m4f_cube PRIVATE fixel::core)
target_link_options(m4f_cube PRIVATE -L${_fw}/ld -T${_fw}/ld/mps2.ld --specs=nano.specs
  -Wl,--no-warn-rwx-segments)
