# RP2040 tests (label rp2040): the Pico example (examples/pico) built against the Pico SDK,
# run under the rp2040js emulator, its SPI bytes replayed into fixel's ST7789 simulator
# and compared with the host render (run-test.sh says how); and fixel-sim estimate on the
# RP2040 (estimate-test.sh). Not run (exit 77, CTest
# SKIP_RETURN_CODE) where the SDK, the boot ROM, the ARM compiler, node or npm is missing.
#
# PICO_SDK_PATH and FIXEL_RP2040_BOOTROM: cache variables, else the environment variables
# of the same names, else the fixtures beside the repository (../shared/...) if they exist.
# An empty cache value is looked for again at every configure, a found one is kept.
set(_shared ${PROJECT_SOURCE_DIR}/../shared)
set(_default_PICO_SDK_PATH ${_shared}/pico-sdk)
set(_default_FIXEL_RP2040_BOOTROM ${_shared}/rp2040/bootrom-b1.bin)
set(_doc_PICO_SDK_PATH "Raspberry Pi Pico SDK for the rp2040 test")
set(_doc_FIXEL_RP2040_BOOTROM "RP2040 B1 boot ROM image (16 KiB) for the rp2040 test")
foreach(_v PICO_SDK_PATH FIXEL_RP2040_BOOTROM)
  if(NOT ${_v})
    set(_found "")
    if(DEFINED ENV{${_v}})
      set(_found "$ENV{${_v}}")
    elseif(EXISTS ${_default_${_v}})
      get_filename_component(_found ${_default_${_v}} REALPATH)
    endif()
    set(${_v} "${_found}" CACHE STRING "${_doc_${_v}}" FORCE)
  endif()
endforeach()
set(FIXEL_RP2040_FRAMES 3 CACHE STRING "frames the rp2040 test renders under the emulator")

# The host side: the same baked scene as the example, rendered by the host's core.
include(${PROJECT_SOURCE_DIR}/firmware/scenegen/tool.cmake)
set(_json ${PROJECT_SOURCE_DIR}/examples/pico/scene/pico-torus.json)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${_gen}/scene_pico.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
  COMMAND fixel-scenegen --scene ${_json} --name pico_scene --out ${_gen}/scene_pico.hpp
  DEPENDS fixel-scenegen ${_json}
  COMMENT "fixel-scenegen pico-torus.json -> scene_pico.hpp (host check)"
  VERBATIM)
add_executable(rp2040_check rp2040_check.cpp ${_gen}/scene_pico.hpp)
target_compile_options(rp2040_check PRIVATE ${FIXEL_HOST_FLAGS})
target_include_directories(rp2040_check PRIVATE ${_gen} ${PROJECT_SOURCE_DIR}/examples/pico/src ${PROJECT_SOURCE_DIR}/boards/pico/include
                           ${PROJECT_SOURCE_DIR}/firmware/common)
target_link_libraries(rp2040_check PRIVATE fixel::core fixel::fixel_devsim)

add_test(NAME rp2040.pico_spin_st7789
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                 "${PICO_SDK_PATH}" "${FIXEL_RP2040_BOOTROM}" $<TARGET_FILE:fixel-scenegen>
                 $<TARGET_FILE:rp2040_check> ${FIXEL_RP2040_FRAMES} "${CMAKE_GENERATOR}")
# The first run compiles the SDK (about 1.5 min on 2 cores); later runs only emulate.
set_tests_properties(rp2040.pico_spin_st7789 PROPERTIES LABELS rp2040 TIMEOUT 600 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK rp2040_work)

# The two-core variants of the example, from the same build tree (two-cores-test.sh): the
# image that starts core 1 compiled, linked and its symbols checked (rp2040js has no core 1);
# the inline one (both halves through DualCore on core 0) run and compared with the host.
add_test(NAME rp2040.pico_two_cores
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/two-cores-test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                 "${PICO_SDK_PATH}" "${FIXEL_RP2040_BOOTROM}" $<TARGET_FILE:fixel-scenegen>
                 $<TARGET_FILE:rp2040_check> ${FIXEL_RP2040_FRAMES} "${CMAKE_GENERATOR}")
set_tests_properties(rp2040.pico_two_cores PROPERTIES LABELS rp2040 TIMEOUT 600 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK rp2040_work)

# fixel-sim estimate --cpu cortex-m0plus: S1's frame counted in RP2040 cycles on rp2040js by
# the Pico scene runner (boards/pico/scene_runner, built here like the example), its hash
# checked against the host's. The same work directory is fixel-sim's default --rp2040-dir.
add_test(NAME rp2040.estimate_s1_cortex-m0plus
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/estimate-test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                 "${PICO_SDK_PATH}" "${FIXEL_RP2040_BOOTROM}" "${CMAKE_GENERATOR}" $<TARGET_FILE:fixel-sim>
                 ${PROJECT_SOURCE_DIR}/host_sim/scenes/s1-sphere.json)
set_tests_properties(rp2040.estimate_s1_cortex-m0plus PROPERTIES LABELS rp2040 TIMEOUT 600 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK rp2040_work)
