# Runs one libFuzzer target for a fixed number of executions (ctest, label fuzz):
#   cmake -DFUZZER=<exe> -DNAME=<target> -DSEEDS=<dir> -DREGRESSION=<dir> -DWORK=<dir>
#         -DRUNS=<n> [-DMAX_LEN=<bytes>] [-DRSS_MB=<n>] [-DTIMEOUT=<s>] [-DSEED=<n>]
#         -P run-fuzzer.cmake
# Deterministic: one process, -seed=1, -runs=RUNS, -reload=0, no address randomisation
# (setarch -R), and every run starts from the same
# inputs (the committed seeds and regression files, read only, and an emptied
# WORK/corpus that receives what this run learns), so every CI run on every machine
# executes exactly the same inputs in the same order; only the wall time differs. No time
# limit (ctest's TIMEOUT is the safety net), because a time limit is what made runs differ.
# A crash, leak, timeout, sanitizer report or out-of-memory fails the test and leaves the
# input in WORK/ (artifact_prefix); copy it to tests/fuzz/regression/<target>/ once
# fixed. WORK/result.json records the run (executions, seconds, coverage, corpus size) for
# tests/fuzz/README.md. For a long campaign by hand, see README.md ("Long campaigns").
foreach(v FUZZER NAME SEEDS WORK RUNS)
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
if(NOT DEFINED SEED)
  set(SEED 1)
endif()
if(NOT EXISTS ${FUZZER})
  message(FATAL_ERROR "${FUZZER} does not exist: build the fixel_fuzzers target first")
endif()

# A fresh scratch corpus each time: a corpus that grew in earlier runs would change what
# this run executes.
file(REMOVE_RECURSE ${WORK}/corpus)
file(GLOB old_artifacts ${WORK}/crash-* ${WORK}/leak-* ${WORK}/timeout-* ${WORK}/oom-* ${WORK}/slow-unit-*)
if(old_artifacts)
  file(REMOVE ${old_artifacts})
endif()
file(MAKE_DIRECTORY ${WORK}/corpus)
set(dirs ${WORK}/corpus ${SEEDS})
if(DEFINED REGRESSION AND IS_DIRECTORY ${REGRESSION})
  list(APPEND dirs ${REGRESSION})
endif()
# Two things would still make the run depend on the machine: -reload (re-reads the corpus
# directory every second, so what it finds depends on speed), and address randomisation
# (libFuzzer's table of recent comparisons also records pointer operands, which become
# mutation material). -reload=0 and setarch -R (no ASLR, where the kernel allows it).
set(launcher "")
find_program(SETARCH setarch)
if(SETARCH)
  execute_process(COMMAND ${SETARCH} -R true RESULT_VARIABLE no_aslr_rc OUTPUT_QUIET ERROR_QUIET)
  if(no_aslr_rc EQUAL 0)
    set(launcher ${SETARCH} -R)
  endif()
endif()
if(NOT launcher)
  message(WARNING "setarch -R is not available: this fuzz run may differ slightly from others")
endif()
string(TIMESTAMP t0 "%s" UTC)
execute_process(
  COMMAND ${launcher} ${FUZZER} ${dirs} -seed=${SEED} -runs=${RUNS} -reload=0 -max_len=${MAX_LEN}
          -rss_limit_mb=${RSS_MB} -timeout=${TIMEOUT} -print_final_stats=1 -artifact_prefix=${WORK}/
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
# The last status line ("#N DONE cov: C ft: F corp: ..."): the same for every run of the
# same build, which is how to check that two runs executed the same inputs.
set(cov 0)
set(ft 0)
if(log MATCHES ".*cov: ([0-9]+) ft: ([0-9]+)")
  set(cov ${CMAKE_MATCH_1})
  set(ft ${CMAKE_MATCH_2})
endif()
file(GLOB corpus_files ${WORK}/corpus/*)
list(LENGTH corpus_files corpus_n)
string(TIMESTAMP now "%Y-%m-%dT%H:%M:%SZ" UTC)
file(WRITE ${WORK}/result.json
  "{\"target\": \"${NAME}\", \"runs\": ${RUNS}, \"seed\": ${SEED}, \"seconds\": ${elapsed}, \"executions\": ${execs}, \"exec_per_sec\": ${rate}, \"coverage\": ${cov}, \"features\": ${ft}, \"new_corpus\": ${corpus_n}, \"exit_code\": ${rc}, \"when\": \"${now}\"}\n")
message(STATUS "fuzz ${NAME}: ${execs} executions (-runs=${RUNS} -seed=${SEED}) in ${elapsed} s (${rate}/s), "
               "coverage ${cov}, features ${ft}, ${corpus_n} new corpus inputs")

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
