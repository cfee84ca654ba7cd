# Bare-metal applications, built only in cross builds (cmake/toolchain-arm-none-eabi.cmake,
# cmake/toolchain-riscv32-elf.cmake).
# Each app lives in firmware/<app>/ with its own CMakeLists.txt that calls
# fixel_firmware(); the board glue lives in boards/<board>/ (cross-only code, no
# CMakeLists.txt there) and is compiled here, together with the startup code,
# vector tables and linker scripts of firmware/common/ and firmware/ld/.
# ELFs land in <sub-build>/bin/<app>.elf, where tests/qemu/ finds them.
enable_language(ASM)

set(FIXEL_FW_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(FIXEL_FW_BIN_DIR ${CMAKE_BINARY_DIR}/bin)

# Board -> cores it is built for. mps2 runs the benchmark harness; its M0
# build executes on the Cortex-M3 model (thumbv6m is a subset of thumbv7m and
# QEMU counts instructions, not cycles), which gives the M0 instruction counts.
set(_fw_cpus_lm3s6965evb cortex-m3)
set(_fw_cpus_microbit cortex-m0)
set(_fw_cpus_mps2 cortex-m0 cortex-m3 cortex-m4)
set(_fw_cpus_versatilepb arm926ej-s)
# mps2-an521: the SSE-200's two Cortex-M33 (firmware/dual_core), without DSP (core 0 has none).
set(_fw_cpus_an521 cortex-m33+nodsp)
# QEMU riscv32 virt (-bios none), RV32IMC code: line stream, benchmark, instret counting.
set(_fw_cpus_riscv_virt rv32imc)
set(FIXEL_FW_BOARDS lm3s6965evb microbit mps2 an521 versatilepb riscv_virt)
# The core this sub-build compiles for: the ARM -mcpu or the RISC-V -march.
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "riscv32")
  set(FIXEL_FW_CPU ${FIXEL_RISCV_ARCH})
else()
  set(FIXEL_FW_CPU ${FIXEL_ARM_CPU})
endif()

# Firmware is freestanding like core/: the same warning set (errors with FIXEL_WERROR=ON).
set(FIXEL_FW_FLAGS ${FIXEL_CORE_FLAGS} -fno-common)

set(_fw_common
  ${FIXEL_FW_DIR}/common/semihost.cpp
  ${FIXEL_FW_DIR}/common/runtime.cpp
  ${FIXEL_FW_DIR}/common/line_out.cpp
  ${FIXEL_FW_DIR}/common/stats_out.cpp)
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "riscv32")
  # Entry, trap report and the instret counter (firmware/riscv/); picolibc via the toolchain.
  list(APPEND _fw_common ${FIXEL_FW_DIR}/riscv/startup_riscv.S ${FIXEL_FW_DIR}/riscv/start_riscv.cpp
       ${FIXEL_FW_DIR}/riscv/instret.cpp)
  set(_fw_core_dir ${FIXEL_FW_DIR}/riscv)  # riscv/instret.hpp
elseif(FIXEL_ARM_CPU STREQUAL "arm926ej-s")
  list(APPEND _fw_common ${FIXEL_FW_DIR}/common/startup_arm926.S ${FIXEL_FW_DIR}/common/start_arm926.cpp)
else()
  list(APPEND _fw_common ${FIXEL_FW_DIR}/common/startup_cortexm.cpp)
endif()
if(NOT CMAKE_SYSTEM_PROCESSOR STREQUAL "riscv32")
  set(_fw_libc_link --specs=nano.specs)  # newlib-nano (ARM); RISC-V links picolibc
endif()

foreach(board IN LISTS FIXEL_FW_BOARDS)
  if(NOT FIXEL_FW_CPU IN_LIST _fw_cpus_${board})
    continue()
  endif()
  file(GLOB _board_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/boards/${board}/*.cpp)
  # An OBJECT library, so that the vector table and startup are always linked
  # (a static archive member nobody references would be dropped).
  add_library(fw_board_${board} OBJECT ${_fw_common} ${_board_srcs})
  target_include_directories(fw_board_${board} PUBLIC ${FIXEL_FW_DIR}/common ${_fw_core_dir}
                             ${PROJECT_SOURCE_DIR}/boards)
  target_compile_options(fw_board_${board} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${FIXEL_FW_FLAGS}>)
  target_compile_definitions(fw_board_${board} PUBLIC FIXEL_BOARD_${board}=1)
  target_link_libraries(fw_board_${board} PUBLIC fixel::core)
endforeach()

# fixel_firmware(<name> BOARD <board> SOURCES <src...> [LIBS <lib...>] [SCENES <id...>])
# Builds <name>.elf for <board> if this sub-build's core runs on it; a no-op
# otherwise, so every app can list all the boards it supports.
function(fixel_firmware name)
  cmake_parse_arguments(A "" "BOARD" "SOURCES;LIBS;INCLUDES;SCENES" ${ARGN})
  if(NOT FIXEL_FW_CPU IN_LIST _fw_cpus_${A_BOARD})
    return()
  endif()
  # FIXEL_FW_APPS (a list, empty = all) restricts a sub-build to some apps.
  if(FIXEL_FW_APPS AND NOT name IN_LIST FIXEL_FW_APPS)
    return()
  endif()
  if(A_SCENES)
    if(NOT FIXEL_SCENE_DATA_DIR)
      return()
    endif()
    list(APPEND A_INCLUDES ${FIXEL_SCENE_DATA_DIR})
  endif()
  add_executable(${name} ${A_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${FIXEL_FW_BIN_DIR})
  target_compile_options(${name} PRIVATE ${FIXEL_FW_FLAGS})
  target_include_directories(${name} PRIVATE ${A_INCLUDES})
  target_link_libraries(${name} PRIVATE fw_board_${A_BOARD} fixel::core ${A_LIBS})
  target_link_options(${name} PRIVATE
    -L${FIXEL_FW_DIR}/ld -T${FIXEL_FW_DIR}/ld/${A_BOARD}.ld
    ${_fw_libc_link} -Wl,-Map=${FIXEL_FW_BIN_DIR}/${name}.map -Wl,--no-warn-rwx-segments)
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS
    ${FIXEL_FW_DIR}/ld/${A_BOARD}.ld ${FIXEL_FW_DIR}/ld/sections.ld)
  # Sizes go into <name>.size (text data bss) for the README table; the check
  # fails the build if the image pulled in the heap, stdio or float.
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}> > ${FIXEL_FW_BIN_DIR}/${name}.size
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DFILE=$<TARGET_FILE:${name}> -DDEFINED=1
            -P ${FIXEL_FW_DIR}/check-image.cmake
    VERBATIM)
endfunction()

# Scene data generated by the host build (firmware/scenegen/host.cmake). Apps
# that render a scene call fixel_firmware(... SCENES <id>); without a host
# build (a bare cross preset) they are left out with a message.
set(FIXEL_SCENE_DATA_DIR "")
if(FIXEL_HOST_BINARY_DIR)
  set(FIXEL_SCENE_DATA_DIR ${FIXEL_HOST_BINARY_DIR}/generated/fixel_scenes)
else()
  message(STATUS "fixel firmware: no generated scene data (build through the host build); scene apps skipped")
endif()

file(GLOB _fw_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d IN LISTS _fw_dirs)
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()

# RISC-V: an archive that must fail the no-float check (see riscv/float_probe.cpp).
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "riscv32")
  add_library(fw_float_probe STATIC ${FIXEL_FW_DIR}/riscv/float_probe.cpp)
  set_target_properties(fw_float_probe PROPERTIES ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/probe)
endif()
