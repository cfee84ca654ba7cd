# The libFuzzer sub-build: a project of its own, configured by tests/fuzz/CMakeLists.txt as an
# ExternalProject with clang++ (the main host build uses GCC, and libFuzzer needs clang).
#
# Why a separate project that globs the sources itself rather than a second configure of the
# whole tree: every library the fuzzers exercise must be compiled with coverage
# instrumentation (-fsanitize=fuzzer-no-link) and the sanitizers, and only the handful of
# libraries the targets link are needed. Warnings are not errors here: the GCC build already
# enforces them, and a clang-only warning in a parser must not stop the fuzzers from building.
#
# Inputs (cache): FIXEL_ROOT = the fixel source tree.
cmake_minimum_required(VERSION 3.25)
project(fixel_fuzzers LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT FIXEL_ROOT)
  message(FATAL_ERROR "FIXEL_ROOT (the fixel source tree) is not set")
endif()
set(FUZZ_DIR ${FIXEL_ROOT}/tests/fuzz)

find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)

set(FUZZ_FLAGS -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-sanitize=vptr)
# Libraries: coverage instrumentation without libFuzzer's main.
add_compile_options(${FUZZ_FLAGS} -fsanitize=fuzzer-no-link)

function(fuzz_glob_library name)
  set(srcs "")
  foreach(pattern IN LISTS ARGN)
    file(GLOB_RECURSE more CONFIGURE_DEPENDS ${pattern})
    list(APPEND srcs ${more})
  endforeach()
  add_library(${name} STATIC ${srcs})
endfunction()

# core (freestanding flags as in the main build, minus -Werror)
fuzz_glob_library(fuzz_core ${FIXEL_ROOT}/core/src/*.cpp)
target_include_directories(fuzz_core PUBLIC ${FIXEL_ROOT}/core/include)
target_compile_options(fuzz_core PRIVATE -fno-exceptions -fno-rtti)

# host_sim's libraries, one static archive (only the members a target needs are linked)
fuzz_glob_library(fuzz_host ${FIXEL_ROOT}/host_sim/model/*.cpp ${FIXEL_ROOT}/host_sim/reference/*.cpp
                  ${FIXEL_ROOT}/host_sim/src/*.cpp ${FIXEL_ROOT}/host_sim/devsim/*.cpp)
target_include_directories(fuzz_host PUBLIC ${FIXEL_ROOT}/host_sim)
target_compile_definitions(fuzz_host PRIVATE FIXEL_CONSOLEFONT_DIR="/usr/share/consolefonts")
target_link_libraries(fuzz_host PUBLIC fuzz_core PNG::PNG nlohmann_json::nlohmann_json
                      tinyobjloader::tinyobjloader CLI11::CLI11)

# Host board code the targets parse with: the GUD protocol and display (over the UsbPort
# seam, so libusb itself is not needed), when they exist.
file(GLOB FUZZ_BOARD_SOURCES CONFIGURE_DEPENDS ${FIXEL_ROOT}/boards/gud/*.cpp
     ${FIXEL_ROOT}/boards/usb/usb_port.cpp ${FIXEL_ROOT}/boards/usb/fault_port.cpp)
set(FUZZ_BOARD_LIB "")
if(FUZZ_BOARD_SOURCES)
  add_library(fuzz_boards STATIC ${FUZZ_BOARD_SOURCES})
  target_include_directories(fuzz_boards PUBLIC ${FIXEL_ROOT}/boards)
  target_link_libraries(fuzz_boards PUBLIC fuzz_host)
  set(FUZZ_BOARD_LIB fuzz_boards)
endif()

# One executable per target: fuzz_<name>, libFuzzer's main.
file(GLOB FUZZ_TARGETS CONFIGURE_DEPENDS ${FUZZ_DIR}/targets/*.cpp)
add_custom_target(fixel_fuzzers ALL)
foreach(src IN LISTS FUZZ_TARGETS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(fuzz_${name} ${src} ${FUZZ_DIR}/libfuzzer_main.cpp ${FUZZ_DIR}/registry.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${FUZZ_DIR})
  target_link_libraries(fuzz_${name} PRIVATE fuzz_host ${FUZZ_BOARD_LIB})
  target_link_options(fuzz_${name} PRIVATE ${FUZZ_FLAGS} -fsanitize=fuzzer)
  add_dependencies(fixel_fuzzers fuzz_${name})
endforeach()
