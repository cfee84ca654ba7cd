# fixel::core, the portable renderer. Freestanding C++17: no exceptions, no
# RTTI, no heap, no stdio, no libm. The same sources build for the host and
# for every ARM target; see core/README.md for what each header owns.
#
# This directory also builds on its own (add_subdirectory(<fixel>/core) from a
# firmware project, or cmake -S core), so it defines what it needs when the top
# level did not. It adds no architecture flags: the CPU, FPU and float ABI are
# the builder's (toolchain file or CMAKE_CXX_FLAGS), so the archive links with
# the consumer's own code.
cmake_minimum_required(VERSION 3.16)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/FixelVersion.cmake)
  project(fixel_core VERSION ${FIXEL_VERSION} LANGUAGES CXX)
endif()
set(FIXEL_CMAKE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../cmake)
if(NOT DEFINED FIXEL_CORE_FLAGS)
  include(${FIXEL_CMAKE_DIR}/FixelCoreFlags.cmake)
endif()
file(GLOB_RECURSE FIXEL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE FIXEL_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp)
# Internal headers (src/<job>/*.hpp): parts of the one translation unit of their folder that
# includes them (render/frame_loop.cpp, raster/span.cpp), listed for IDEs, never installed.
file(GLOB_RECURSE FIXEL_CORE_INTERNAL_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)

add_library(fixel_core STATIC ${FIXEL_CORE_SOURCES} ${FIXEL_CORE_HEADERS} ${FIXEL_CORE_INTERNAL_HEADERS})
add_library(fixel::core ALIAS fixel_core)
set_target_properties(fixel_core PROPERTIES EXPORT_NAME core)
target_include_directories(fixel_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(fixel_core PUBLIC cxx_std_17)
target_compile_options(fixel_core PRIVATE ${FIXEL_CORE_FLAGS})
# Build options (fixel/config.hpp), e.g. -DFIXEL_CONFIG_DEFINES="FIXEL_CONFIG_SHADING_PHONG=0":
# PUBLIC, because the options change types (LightingEnv's light array), so every file that
# includes a core header must see the same ones.
set(FIXEL_CONFIG_DEFINES "" CACHE STRING "fixel/config.hpp options (NAME=VALUE list) for the core and its users")
target_compile_definitions(fixel_core PUBLIC ${FIXEL_CONFIG_DEFINES})
# Consumers (tests, host tools) include core headers too; they must compile
# cleanly under -Wconversion there as well, so the headers carry no warnings.

if(CMAKE_CROSSCOMPILING)
  # The build itself fails if the ARM archive needs float, libm or the heap, or
  # (hard float) contains VFP arithmetic (the disassembly check is ARM-only).
  set(_fixel_objdump "")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(arm|ARM|cortex)")
    set(_fixel_objdump ${CMAKE_OBJDUMP})
  endif()
  add_custom_command(TARGET fixel_core POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${_fixel_objdump} -DFILE=$<TARGET_FILE:fixel_core>
            -P ${FIXEL_CMAKE_DIR}/check-no-float.cmake
    COMMENT "Checking fixel_core (${CMAKE_SYSTEM_PROCESSOR} ${FIXEL_ARM_CPU}) for float/libm/heap symbols and VFP arithmetic"
    VERBATIM)
  if(COMMAND fixel_feature)
    fixel_feature("core no-float check" ON "post-build on ${FIXEL_ARM_CPU}")
  endif()
endif()

# cmake --install: headers, the archive, fixelConfig.cmake (fixel::core) and fixel-core.pc.
include(${FIXEL_CMAKE_DIR}/FixelCoreInstall.cmake)
