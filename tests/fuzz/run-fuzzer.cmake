# Runs one libFuzzer target for a bounded time (ctest, label fuzz):
#   cmake -DFUZZER=<exe> -DNAME=<target> -DSEEDS=<dir> -DREGRESSION=<dir> -DWORK=<dir>
#         -DSECONDS=<n> [-DMAX_LEN=<bytes>] [-DRSS_MB=<n>] [-DTIMEOUT=<s>] -P run-fuzzer.cmake
# The fuzzer starts from the committed seeds and regression inputs (read only) and writes what
# it learns into WORK/corpus, which persists between runs. A crash, leak, timeout, sanitizer
# report or out-of-memory fails the test and leaves the input in WORK/ (artifact_prefix); copy
# it to tests/fuzz/regression/<target>/ once fixed. WORK/result.json records the run
# (seconds, executions, corpus size) for tests/fuzz/README.md.
foreach(v FUZZER NAME SEEDS WORK SECONDS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run-fuzzer.cmake: ${v} is not set")
  endif()
endforeach()
if(NOT DEFINED MAX_LEN)
  set(MAX_LEN 4096)
endif()
if(NOT DEFINED RSS_MB)
  set(RSS_MB 2048)
endif()
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 10)
endif()
# A fixed seed makes a run repeatable: CI explores the same inputs, in the same order, as the
# developer run that came before it (only how far it gets depends on the machine's speed).
if(NOT DEFINED SEED)
  set(SEED 1)
endif()
if(NOT EXISTS ${FUZZER})
  message(FATAL_ERROR "${FUZZER} does not exist: build the fixel_fuzzers target first")
endif()

file(MAKE_DIRECTORY ${WORK}/corpus)
set(dirs ${WORK}/corpus ${SEEDS})
if(DEFINED REGRESSION AND IS_DIRECTORY ${REGRESSION})
  list(APPEND dirs ${REGRESSION})
endif()
string(TIMESTAMP t0 "%s" UTC)
execute_process(
  COMMAND ${FUZZER} ${dirs} -seed=${SEED} -max_total_time=${SECONDS} -max_len=${MAX_LEN} -rss_limit_mb=${RSS_MB}
          -timeout=${TIMEOUT} -print_final_stats=1 -artifact_prefix=${WORK}/
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
string(TIMESTAMP t1 "%s" UTC)
math(EXPR elapsed "${t1} - ${t0}")
set(log "${out}${err}")
file(WRITE ${WORK}/last-run.log "${log}")

set(execs 0)
if(log MATCHES "stat::number_of_executed_units: ([0-9]+)")
  set(execs ${CMAKE_MATCH_1})
endif()
set(rate 0)
if(log MATCHES "stat::average_exec_per_sec: +([0-9]+)")
  set(rate ${CMAKE_MATCH_1})
endif()
set(cov 0)
if(log MATCHES ".*cov: ([0-9]+)")
  set(cov ${CMAKE_MATCH_1})
endif()
file(GLOB corpus_files ${WORK}/corpus/*)
list(LENGTH corpus_files corpus_n)
string(TIMESTAMP now "%Y-%m-%dT%H:%M:%SZ" UTC)
file(WRITE ${WORK}/result.json
  "{\"target\": \"${NAME}\", \"seconds\": ${elapsed}, \"executions\": ${execs}, \"exec_per_sec\": ${rate}, \"coverage\": ${cov}, \"corpus\": ${corpus_n}, \"exit_code\": ${rc}, \"when\": \"${now}\"}\n")
message(STATUS "fuzz ${NAME}: ${execs} executions in ${elapsed} s (${rate}/s), coverage ${cov}, corpus ${corpus_n}")

if(NOT rc EQUAL 0)
  string(REGEX MATCH "(==[0-9]+==ERROR|SUMMARY|FUZZ_CHECK failed|deadly signal|ERROR: libFuzzer)[^\n]*" first "${log}")
  file(GLOB artifacts ${WORK}/crash-* ${WORK}/leak-* ${WORK}/timeout-* ${WORK}/oom-*)
  string(LENGTH "${log}" len)
  set(tail "${log}")
  if(len GREATER 6000)
    math(EXPR from "${len} - 6000")
    string(SUBSTRING "${log}" ${from} 6000 tail)
  endif()
  message("${tail}")
  message(FATAL_ERROR "fuzz ${NAME} found a problem (exit ${rc}): ${first}\nreproducer(s): ${artifacts}\n"
                      "rerun: ${FUZZER} <file>; full log: ${WORK}/last-run.log")
endif()
