# host_sim: everything that runs only on the host, in layers (each uses only
# those above it in this list, and the core):
#   model/      the scene model: scene files, meshes (procedural + OBJ), view
#               matrices, eye-space lights, double <-> fixed  -> fixel_scene_model
#   reference/  the double-precision reference (lighting and renderer)
#   src/        the fixed path, image I/O, comparison, the commands -> fixel_host
#   devsim/     device simulators (panels, FT232H, GUD): core only -> fixel_devsim
#   show/       boards made real or simulated, fixel-show, the panel command
#   cli/        the fixel-sim command line                    -> fixel-sim
#   bake/       the fixel-bake command line (docs/bake.md)    -> fixel-bake
# Include paths are relative to host_sim/, e.g. #include "reference/..." .
# cmake/check-layers.cmake (test unit.layers) checks the include directions.
fixel_glob_library(fixel_scene_model ${CMAKE_CURRENT_SOURCE_DIR}/model
  LINK fixel::core nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader)
fixel_glob_library(fixel_reference ${CMAKE_CURRENT_SOURCE_DIR}/reference LINK fixel::fixel_scene_model)
fixel_glob_library(fixel_devsim ${CMAKE_CURRENT_SOURCE_DIR}/devsim LINK fixel::core)
fixel_glob_library(fixel_host ${CMAKE_CURRENT_SOURCE_DIR}/src
  LINK fixel::core fixel::fixel_scene_model fixel::fixel_reference PNG::PNG ZLIB::ZLIB
       nlohmann_json::nlohmann_json)
# The sheet's bitmap font: a Linux console font from Debian's console-setup-linux.
set(FIXEL_CONSOLEFONT_DIR "/usr/share/consolefonts" CACHE PATH "Directory of PSF console fonts")
if(TARGET fixel_host)
  get_target_property(_fixel_host_type fixel_host TYPE)
  if(_fixel_host_type STREQUAL "STATIC_LIBRARY")
    target_compile_definitions(fixel_host PRIVATE FIXEL_CONSOLEFONT_DIR="${FIXEL_CONSOLEFONT_DIR}")
  endif()
endif()

# fixel-sim estimate finds the scene runner images of the firmware sub-builds here.
if(FIXEL_FIRMWARE AND TARGET fixel_host)
  target_compile_definitions(fixel_host PRIVATE FIXEL_FIRMWARE_BUILD_DIR="${CMAKE_BINARY_DIR}")
endif()
# ... and --cpu cortex-m0plus the rp2040 tests' emulator and Pico scene runner here
# (tests/rp2040/estimate-test.sh sets them up).
if(TARGET fixel_host)
  target_compile_definitions(fixel_host PRIVATE FIXEL_RP2040_WORK_DIR="${CMAKE_BINARY_DIR}/tests/rp2040")
endif()

# Host tools that the firmware sub-builds need (scene -> const C++ data
# generators) add themselves as dependencies of this target.
add_custom_target(fixel_host_tools)

# Above fixel_host: the programs that compose it with the boards (boards/ is
# configured before host_sim/). show/: fixel-show and the panel command.
add_subdirectory(show)

# cli/: fixel-sim. run_cli (cli_app.cpp) is a library so that the tests drive it.
add_library(fixel_sim_cli STATIC cli/cli_app.cpp)
target_include_directories(fixel_sim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fixel_sim_cli PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_sim_cli PUBLIC fixel::fixel_host fixel::fixel_sim_panel CLI11::CLI11)
add_library(fixel::fixel_sim_cli ALIAS fixel_sim_cli)
add_executable(fixel-sim cli/main.cpp)
target_compile_options(fixel-sim PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-sim PRIVATE fixel_sim_cli)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt AND FIXEL_WITH_BENCH)
  add_subdirectory(bench)
endif()

# bake/: fixel-bake, OBJ meshes -> a C++ header of const core data (docs/bake.md).
add_executable(fixel-bake bake/main.cpp)
target_compile_options(fixel-bake PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-bake PRIVATE fixel::fixel_host CLI11::CLI11)
include(GNUInstallDirs)
install(TARGETS fixel-bake RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
