# host_sim: everything that runs only on the host.
#   reference/  the double-precision reference (lighting and renderer)
#   src/        scenes, meshes, image I/O, comparison         -> fixel_host
#   devsim/     device simulators (panels, FT232H, GUD)       -> fixel_devsim
#   cli/        the fixel-sim command line                    -> fixel-sim
# Include paths are relative to host_sim/, e.g. #include "reference/..." .
fixel_glob_library(fixel_reference ${CMAKE_CURRENT_SOURCE_DIR}/reference LINK fixel::core)
fixel_glob_library(fixel_devsim ${CMAKE_CURRENT_SOURCE_DIR}/devsim LINK fixel::core)
fixel_glob_library(fixel_host ${CMAKE_CURRENT_SOURCE_DIR}/src
  LINK fixel::core fixel::fixel_reference fixel::fixel_devsim PNG::PNG ZLIB::ZLIB
       nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader CLI11::CLI11)
# The sheet's bitmap font: a Linux console font from Debian's console-setup-linux.
set(FIXEL_CONSOLEFONT_DIR "/usr/share/consolefonts" CACHE PATH "Directory of PSF console fonts")
if(TARGET fixel_host)
  get_target_property(_fixel_host_type fixel_host TYPE)
  if(_fixel_host_type STREQUAL "STATIC_LIBRARY")
    target_compile_definitions(fixel_host PRIVATE FIXEL_CONSOLEFONT_DIR="${FIXEL_CONSOLEFONT_DIR}")
  endif()
endif()

# Host tools that the firmware sub-builds need (scene -> const C++ data
# generators) add themselves as dependencies of this target.
add_custom_target(fixel_host_tools)

file(GLOB FIXEL_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(FIXEL_SIM_SOURCES)
  add_executable(fixel-sim ${FIXEL_SIM_SOURCES})
  target_compile_options(fixel-sim PRIVATE ${FIXEL_HOST_FLAGS})
  target_link_libraries(fixel-sim PRIVATE fixel::fixel_host CLI11::CLI11)
  # Board transports are linked in boards/CMakeLists.txt once they exist.
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt AND FIXEL_WITH_BENCH)
  add_subdirectory(bench)
endif()
