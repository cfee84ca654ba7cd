# tests/fuzz: libFuzzer targets for every parser and the rasterizer (issue 8).
#
#   targets/<name>.cpp     one entry point each (FIXEL_FUZZ_TARGET, fuzz_target.hpp)
#   corpus/<name>/         committed seed inputs (small, hand-made)
#   regression/<name>/     inputs that once found a bug; replayed forever
#
# Two builds use the same entry points:
#  - here (GCC, the host build, ASan + UBSan under the host preset): test_fuzz_replay runs
#    every seed and regression input through its target (label unit);
#  - clang/ (an ExternalProject configured with clang++, see clang/CMakeLists.txt for why):
#    one libFuzzer executable fuzz_<name> per target, which CTest runs for
#    FIXEL_FUZZ_SECONDS each under label fuzz (run-fuzzer.cmake).
file(GLOB FIXEL_FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp)

add_executable(test_fuzz_replay replay.cpp registry.cpp ${FIXEL_FUZZ_TARGET_SOURCES})
target_compile_options(test_fuzz_replay PRIVATE ${FIXEL_HOST_FLAGS})
target_include_directories(test_fuzz_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_fuzz_replay PRIVATE fixel_test_main fixel::core fixel::fixel_reference
                      fixel::fixel_host fixel::fixel_devsim ${FIXEL_BOARD_LIBS})
# One CTest test per target, label unit (registered by hand rather than catch_discover_tests,
# with a Catch2 filter each). Not labelled fuzz, so that `ctest -LE fuzz` skips only the
# timed fuzzer runs; those replay the same seeds and regression inputs first anyway.
set(_replay_cases "every fuzz target has a replay case and a seed corpus")
foreach(src IN LISTS FIXEL_FUZZ_TARGET_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  list(APPEND _replay_cases "replay ${name}")
endforeach()
foreach(case IN LISTS _replay_cases)
  add_test(NAME "fuzz.replay: ${case}" COMMAND test_fuzz_replay "${case}"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("fuzz.replay: ${case}" PROPERTIES LABELS unit TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "No tests ran")
endforeach()

if(NOT FIXEL_WITH_FUZZ)
  return()
endif()

# Per-target run time: about 5 minutes for all targets together by default.
set(FIXEL_FUZZ_SECONDS 55 CACHE STRING "Seconds each libFuzzer target runs under ctest -L fuzz")
find_program(FIXEL_CLANG clang NAMES clang clang-14)
include(ExternalProject)
set(FIXEL_FUZZ_BUILD_DIR ${CMAKE_BINARY_DIR}/fuzz-clang)
ExternalProject_Add(fixel_fuzzers
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/clang
  BINARY_DIR ${FIXEL_FUZZ_BUILD_DIR}
  CMAKE_GENERATOR ${CMAKE_GENERATOR}
  CMAKE_ARGS
    -DCMAKE_CXX_COMPILER=${FIXEL_CLANGXX}
    -DCMAKE_C_COMPILER=${FIXEL_CLANG}
    -DCMAKE_BUILD_TYPE=Debug
    "-DCMAKE_CXX_FLAGS_DEBUG="
    -DFIXEL_ROOT=${PROJECT_SOURCE_DIR}
  # Two jobs: the machine's budget (the parent's -j does not reach a sub-build).
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${FIXEL_FUZZ_BUILD_DIR} -j 2
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  USES_TERMINAL_BUILD ON)

# Largest input per target; the parsers get whole small files, the binary formats less.
set(_fuzz_max_len_mipi_dbi 1024)
set(_fuzz_max_len_gud_descriptor 512)
foreach(src IN LISTS FIXEL_FUZZ_TARGET_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  set(max_len 8192)
  if(DEFINED _fuzz_max_len_${name})
    set(max_len ${_fuzz_max_len_${name}})
  endif()
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND}
      -DFUZZER=${FIXEL_FUZZ_BUILD_DIR}/fuzz_${name} -DNAME=${name}
      -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
      -DREGRESSION=${CMAKE_CURRENT_SOURCE_DIR}/regression/${name}
      -DWORK=${CMAKE_BINARY_DIR}/fuzz-work/${name}
      -DSECONDS=${FIXEL_FUZZ_SECONDS} -DMAX_LEN=${max_len} -DRSS_MB=2048 -DTIMEOUT=10
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzzer.cmake)
  math(EXPR _fuzz_timeout "${FIXEL_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${_fuzz_timeout})
endforeach()
