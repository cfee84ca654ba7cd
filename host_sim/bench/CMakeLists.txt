# fixel-bench: Google Benchmark microbenchmarks (Debian's libbenchmark-dev). Every
# host_sim/bench/*.cpp is part of it; benchmark::benchmark_main provides main().
# Wall-clock figures are for ratios within one run (fixed vs the double reference), not tests.
file(GLOB FIXEL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(FIXEL_BENCH_SOURCES)
  add_executable(fixel-bench ${FIXEL_BENCH_SOURCES})
  target_compile_options(fixel-bench PRIVATE ${FIXEL_HOST_FLAGS})
  target_link_libraries(fixel-bench PRIVATE fixel::fixel_host fixel::fixel_reference fixel::core
                        benchmark::benchmark benchmark::benchmark_main)
endif()

# fixel-sweep: the scaling sweeps with their tables, JSON and log-log PNG charts
# (sweep/*.cpp, kept out of fixel-bench's glob above); see run-benchmarks.sh.
file(GLOB FIXEL_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp)
if(FIXEL_SWEEP_SOURCES)
  add_executable(fixel-sweep ${FIXEL_SWEEP_SOURCES})
  target_compile_options(fixel-sweep PRIVATE ${FIXEL_HOST_FLAGS})
  target_include_directories(fixel-sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fixel-sweep PRIVATE fixel::fixel_host CLI11::CLI11)
  # A smoke run (label unit) that only checks the tool works: tiny sizes, one frame.
  if(FIXEL_TESTS)
    add_test(NAME bench.fixel-sweep-smoke
             COMMAND fixel-sweep --quick --frames 1 --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-smoke)
    set_tests_properties(bench.fixel-sweep-smoke PROPERTIES LABELS unit TIMEOUT 120)
  endif()
endif()
