# QEMU board tests (label qemu). One host program, qemu_check, boots a firmware
# ELF from the ARM and RISC-V sub-builds (cmake/FixelFirmwareBuilds.cmake) under
# qemu-system-arm / qemu-system-riscv32 and checks it; each case below is one
# CTest test with a timeout. A case reports SKIP (exit 77, CTest
# SKIP_RETURN_CODE: not counted as passed) when QEMU or the toolchain is missing.
file(GLOB _qemu_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# With the firmware's scene reader (freestanding), for the scene-blob round trip.
add_executable(qemu_check ${_qemu_srcs} ${PROJECT_SOURCE_DIR}/firmware/common/scene_blob.cpp)
target_compile_options(qemu_check PRIVATE ${FIXEL_HOST_FLAGS})
# firmware/common for the shared test patterns and scene code (freestanding headers).
target_include_directories(qemu_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/firmware/common
                           ${PROJECT_SOURCE_DIR}/host_sim)
target_link_libraries(qemu_check PRIVATE fixel::core fixel::fixel_devsim fixel::fixel_host)

# fixel_qemu_inputs(<qemu var> <require var> <program var> <toolchain var>): the QEMU path,
# "" when the program was not found (the cases then SKIP), and --require when the sub-build's
# toolchain is there (a missing ELF is then a failure, not a SKIP).
macro(fixel_qemu_inputs qemu_var require_var program toolchain)
  set(${qemu_var} "")
  if(${program})
    set(${qemu_var} ${${program}})
  endif()
  set(${require_var} "")
  if(${toolchain})
    set(${require_var} --require)
  endif()
endmacro()
fixel_qemu_inputs(_qemu _require FIXEL_QEMU_ARM FIXEL_FIRMWARE)

# fixel_qemu_add(<name> <case> <qemu> <elf path> <--require or ""> [extra args...])
function(fixel_qemu_add name case qemu elf require)
  add_test(NAME qemu.${name} COMMAND qemu_check ${case} --qemu "${qemu}" --elf ${elf} ${require} ${ARGN})
  set_tests_properties(qemu.${name} PROPERTIES LABELS qemu TIMEOUT 60 SKIP_RETURN_CODE 77)
endfunction()

# fixel_qemu_test(<name> <case> <cpu> <elf name> [extra args...]): an ARM sub-build's ELF.
function(fixel_qemu_test name case cpu elf)
  fixel_qemu_add(${name} ${case} "${_qemu}" "${CMAKE_BINARY_DIR}/arm/${cpu}/bin/${elf}.elf" "${_require}" ${ARGN})
endfunction()

fixel_qemu_test(oled_pattern oled-pattern cortex-m3 oled_pattern)
fixel_qemu_test(lcd_pattern lcd-pattern arm926ej-s lcd_pattern)
fixel_qemu_test(microbit_lines_pattern lines-pattern cortex-m0 lines_pattern)
fixel_qemu_test(microbit_hardfault fault cortex-m0 fault_probe)
fixel_qemu_test(versatilepb_undefined_trap fault arm926ej-s arm_trap_probe --machine versatilepb)
fixel_qemu_test(icount_m0_an385 icount cortex-m0 icount_check --machine mps2-an385)
fixel_qemu_test(icount_m3_an385 icount cortex-m3 icount_check --machine mps2-an385)
fixel_qemu_test(icount_m4_an386 icount cortex-m4 icount_check --machine mps2-an386)
fixel_qemu_test(oled_panel_pattern oled-pattern cortex-m3 oled_panel_pattern)
fixel_qemu_test(harness_timeout_kills timeout-kills cortex-m0 hang_probe)

# Scene cases: the host renders the same generated scene data with the core.
if(TARGET fixel_scene_data)
  add_dependencies(qemu_check fixel_scene_data)
  target_include_directories(qemu_check PRIVATE ${FIXEL_SCENE_DATA_DIR})
  target_compile_definitions(qemu_check PRIVATE FIXEL_HAVE_SCENES=1)
else()
  target_compile_definitions(qemu_check PRIVATE FIXEL_HAVE_SCENES=0)
endif()
fixel_qemu_test(oled_sphere oled-scene cortex-m3 oled_sphere)
fixel_qemu_test(oled_torus oled-torus cortex-m3 oled_torus)
fixel_qemu_test(lcd_scene lcd-scene arm926ej-s lcd_scene)
fixel_qemu_test(microbit_s1_lines lines-scene cortex-m0 lines_scene)
# The same M0 line-streaming app on the mps2-an385 model (4 MiB RAM).
fixel_qemu_test(m0_s1_lines_on_mps2 lines-scene cortex-m0 lines_scene_mps2 --machine mps2-an385)
# The minimal configuration of fixel/config.hpp (cortex-m0-min, cmake/FixelConfigMinimal.cmake:
# Gouraud, RGB565, one directional light on the fast lighting path, no clipping, no band sets,
# no crowded-row path, the compact screen cache): S1 Gouraud on the micro:bit == the host's
# full build, and the core's linked text within FIXEL_MIN_CORE_TEXT_MAX and below the full
# build's (the options really drop code). M0 -Os, S1 line app, with the refusal check and
# describe_failure in the app: 22,976 bytes (the full build 44,008), from 32,608 with the
# first three options; the gate keeps ~2 % of margin. 16 KiB is the goal: what is left is the
# code every Gouraud frame runs (docs/guide.md, section 8).
fixel_qemu_test(microbit_s1_lines_minimal lines-scene cortex-m0-min lines_scene --modes gouraud)
set(FIXEL_MIN_CORE_TEXT_MAX 23400 CACHE STRING "most .text bytes the core may add to the minimal M0 -Os image")
set(_min_require OFF)
if(FIXEL_FIRMWARE)
  set(_min_require ON)
endif()
add_test(NAME qemu.core_text_m0_minimal
  COMMAND ${CMAKE_COMMAND} -DMAP=${CMAKE_BINARY_DIR}/arm/cortex-m0-min/bin/lines_scene.map
          -DMAX_TEXT=${FIXEL_MIN_CORE_TEXT_MAX} -DFULL_MAP=${CMAKE_BINARY_DIR}/arm/cortex-m0/bin/lines_scene.map
          -DREQUIRE=${_min_require} -P ${PROJECT_SOURCE_DIR}/firmware/core-link-size.cmake)
set_tests_properties(qemu.core_text_m0_minimal PROPERTIES LABELS qemu TIMEOUT 60
                     SKIP_REGULAR_EXPRESSION "FIXEL SKIP")
fixel_qemu_test(bench_m0_an385 bench cortex-m0 bench --machine mps2-an385 --label M0-Os)
fixel_qemu_test(bench_m0_o2_an385 bench cortex-m0-o2 bench --machine mps2-an385 --label M0-O2)
fixel_qemu_test(bench_m3_an385 bench cortex-m3 bench --machine mps2-an385 --label M3)
fixel_qemu_test(bench_m4_an386 bench cortex-m4 bench --machine mps2-an386 --label M4)
# S1 on one and on both Cortex-M33 of mps2-an521 (band_merge.hpp): the same frame hash as the
# host's, and at least 1.8x fewer instructions on the critical path (SKIP without the machine).
fixel_qemu_test(dual_core_an521 dual-core cortex-m33 dual_core --machine mps2-an521 --min-speedup 1.8)

# RV32IMC on qemu-system-riscv32 -M virt, machine mode without firmware (-bios none), on a
# CPU without the A, F and D extensions, so that an FPU instruction would trap: the same
# cases as the Cortex-M boards, from <build>/riscv/<target>/bin/.
find_program(FIXEL_QEMU_RISCV32 qemu-system-riscv32)
fixel_qemu_inputs(_qemu_rv _require_rv FIXEL_QEMU_RISCV32 FIXEL_RISCV_FIRMWARE)
# fixel_qemu_riscv_test(<name> <case> <target> <elf name> [extra args...])
function(fixel_qemu_riscv_test name case target elf)
  fixel_qemu_add(${name} ${case} "${_qemu_rv}" "${CMAKE_BINARY_DIR}/riscv/${target}/bin/${elf}.elf" "${_require_rv}"
                 --machine virt --qemu-args "-bios none -cpu rv32,a=false,f=false,d=false"
                 --qemu-name qemu-system-riscv32 --qemu-package qemu-system-misc
                 --toolchain "gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf" ${ARGN})
endfunction()
fixel_qemu_riscv_test(rv32imc_icount_virt icount rv32imc icount_check --per-tick 1)
fixel_qemu_riscv_test(rv32imc_trap_virt fault rv32imc fault_probe)
fixel_qemu_riscv_test(rv32imc_lines_pattern_virt lines-pattern rv32imc lines_pattern)
# The micro:bit's S1 app (same arena, compact cache, pending list) within the same 16 KiB.
fixel_qemu_riscv_test(rv32imc_s1_lines_virt lines-scene rv32imc lines_scene --ram-limit 16384)
fixel_qemu_riscv_test(bench_rv32imc_virt bench rv32imc bench --label RV32IMC-O2)
fixel_qemu_riscv_test(bench_rv32imc_os_virt bench rv32imc-os bench --label RV32IMC-Os)

# No QEMU: the generated scene constants render exactly like host_sim's own
# conversion of the same JSON (so the firmware pictures equal fixel-sim's).
add_test(NAME qemu.scenegen_matches_fixel_sim
         COMMAND qemu_check scenegen-matches-fixel-sim --scenes ${PROJECT_SOURCE_DIR}/firmware/scenes
                 --s1 ${PROJECT_SOURCE_DIR}/host_sim/scenes/s1-sphere.json)
set_tests_properties(qemu.scenegen_matches_fixel_sim PROPERTIES LABELS qemu TIMEOUT 120 SKIP_RETURN_CODE 77)
# No QEMU: the scene format between fixel-sim estimate and firmware/scene_runner.
add_test(NAME qemu.scene_blob_roundtrip
         COMMAND qemu_check scene-blob-roundtrip --scenes ${PROJECT_SOURCE_DIR}/host_sim/scenes)
set_tests_properties(qemu.scene_blob_roundtrip PROPERTIES LABELS qemu TIMEOUT 120)

# fixel-sim estimate: S1 on the emulated M0 and RV32IMC (scene runner images of the
# sub-builds); "not run" without QEMU, a failure when the frame differs from the host's.
# (cortex-m0plus is the RP2040 on rp2040js: tests/rp2040.)
set(_est_cpus cortex-m0)
if(FIXEL_RISCV_FIRMWARE)
  list(APPEND _est_cpus rv32imc)
endif()
foreach(cpu IN LISTS _est_cpus)
  set(_est_qemu "${_qemu}")
  if(cpu STREQUAL "rv32imc")
    set(_est_qemu "${_qemu_rv}")
  endif()
  add_test(NAME qemu.estimate_s1_${cpu}
           COMMAND fixel-sim estimate --scene ${PROJECT_SOURCE_DIR}/host_sim/scenes/s1-sphere.json --cpu ${cpu}
                   --mhz 133 --bus-mhz 62.5 --qemu "${_est_qemu}")
  set_tests_properties(qemu.estimate_s1_${cpu} PROPERTIES LABELS qemu TIMEOUT 120
                       SKIP_REGULAR_EXPRESSION "QEMU not found;this build has no firmware sub-builds")
endforeach()

# No QEMU: the decoders accept exact images only.
add_test(NAME qemu.decode_selftest COMMAND qemu_check decode-selftest)
set_tests_properties(qemu.decode_selftest PROPERTIES LABELS qemu TIMEOUT 60)
