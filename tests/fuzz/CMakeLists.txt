# tests/fuzz: libFuzzer targets for every parser and the rasterizer.
#
#   targets/<name>.cpp     one entry point each (FIXEL_FUZZ_TARGET, fuzz_target.hpp)
#   corpus/<name>/         committed seed inputs (small, hand-made)
#   regression/<name>/     inputs that once found a bug; replayed forever
#
# Two builds use the same entry points:
#  - here (GCC, the host build, ASan + UBSan under the host preset): test_fuzz_replay runs
#    every seed and regression input through its target (label unit);
#  - clang/ (an ExternalProject configured with clang++, see clang/CMakeLists.txt for why):
#    one libFuzzer executable fuzz_<name> per target, which CTest runs for a fixed number
#    of executions each under label fuzz (run-fuzzer.cmake).
file(GLOB FIXEL_FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp)

# Generated binary seeds (seeds/, C++ so that no Python is needed): fixel-fuzz-seeds writes
# them, `cmake --build <build> --target fuzz-seeds` rewrites corpus/ with them, and the replay
# test checks that the committed files are still what the generators write.
set(FIXEL_FUZZ_SEED_SOURCES seeds/seeds.cpp seeds/raster_seeds.cpp seeds/gud_seeds.cpp)
add_executable(fixel-fuzz-seeds seeds/make_seeds.cpp ${FIXEL_FUZZ_SEED_SOURCES})
target_compile_options(fixel-fuzz-seeds PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-fuzz-seeds PRIVATE fixel_board_gud)
add_custom_target(fuzz-seeds
  COMMAND fixel-fuzz-seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus
  COMMENT "Regenerating the binary fuzz seeds in tests/fuzz/corpus/"
  VERBATIM)

add_executable(test_fuzz_replay replay.cpp registry.cpp ${FIXEL_FUZZ_TARGET_SOURCES}
               ${FIXEL_FUZZ_SEED_SOURCES})
target_compile_options(test_fuzz_replay PRIVATE ${FIXEL_HOST_FLAGS})
target_include_directories(test_fuzz_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_fuzz_replay PRIVATE fixel_test_main fixel::core fixel::fixel_reference
                      fixel::fixel_host fixel::fixel_devsim ${FIXEL_BOARD_LIBS})
# One CTest test per target, label unit (registered by hand rather than catch_discover_tests,
# with a Catch2 filter each). Not labelled fuzz, so that `ctest -LE fuzz` skips only the
# count-bounded fuzzer runs; those replay the same seeds and regression inputs first anyway.
set(_replay_cases "every fuzz target has a replay case and a seed corpus"
                  "committed binary seeds are what the generators write")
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

# Executions per target under ctest -L fuzz (count-bounded, -seed=1, one process: every CI
# run executes exactly the same inputs; run-fuzzer.cmake). Chosen so that each takes about
# 45 s on the 2 shared cores of the development machine under load (ASan + UBSan), about
# 4 minutes for all five one after the other; see README.md for the measurement.
set(_fuzz_runs_scene_json 350000)
set(_fuzz_runs_obj 110000)
set(_fuzz_runs_mipi_dbi 150000)
set(_fuzz_runs_raster 60000)
set(_fuzz_runs_gud_descriptor 1500000)
set(FIXEL_FUZZ_RUNS_SCALE 100 CACHE STRING
    "Percent of each fuzz target's default execution count that ctest -L fuzz runs")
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
  set(runs 100000)
  if(DEFINED _fuzz_runs_${name})
    set(runs ${_fuzz_runs_${name}})
  endif()
  math(EXPR runs "${runs} * ${FIXEL_FUZZ_RUNS_SCALE} / 100")
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND}
      -DFUZZER=${FIXEL_FUZZ_BUILD_DIR}/fuzz_${name} -DNAME=${name}
      -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
      -DREGRESSION=${CMAKE_CURRENT_SOURCE_DIR}/regression/${name}
      -DWORK=${CMAKE_BINARY_DIR}/fuzz-work/${name}
      -DRUNS=${runs} -DSEED=1 -DMAX_LEN=${max_len} -DRSS_MB=2048 -DTIMEOUT=10
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzzer.cmake)
  # No time limit inside the run (it would make runs differ): this timeout only stops a
  # run that is many times slower than measured.
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
