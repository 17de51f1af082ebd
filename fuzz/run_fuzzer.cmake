# CTest fuzz.<target>: replays the kept regression inputs, then runs RUNS inputs (seed 1, so the
# run is the same every time) from the seed corpus, in a fresh working corpus.
# Usage: cmake -DFUZZER=... -DWORK_DIR=... -DSEED_DIRS=a;b -DREGRESSION_DIR=... -DRUNS=N -P run_fuzzer.cmake
foreach(var FUZZER WORK_DIR SEED_DIRS REGRESSION_DIR RUNS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: ${var} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/corpus")
# Limits: 10 s per input, 2 GiB, inputs up to 64 kB; ASan and UBSan stop at the first report.
set(limits -timeout=10 -rss_limit_mb=2048 -max_len=65536 -seed=1 -print_final_stats=1)
set(env ${CMAKE_COMMAND} -E env "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1"
        "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
if(EXISTS "${REGRESSION_DIR}")
  file(GLOB regressions "${REGRESSION_DIR}/*")
  if(regressions)
    execute_process(COMMAND ${env} "${FUZZER}" ${limits} ${regressions}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "a kept regression input fails again (${rc}):\n${out}")
    endif()
  endif()
endif()
set(seeds "")
foreach(dir IN LISTS SEED_DIRS)
  if(EXISTS "${dir}")
    list(APPEND seeds "${dir}")
  endif()
endforeach()
execute_process(COMMAND ${env} "${FUZZER}" ${limits} -runs=${RUNS}
                        "-artifact_prefix=${WORK_DIR}/" "${WORK_DIR}/corpus" ${seeds}
                WORKING_DIRECTORY "${WORK_DIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the fuzzer found a failing input (${rc}); it is in ${WORK_DIR}/:\n${out}")
endif()
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" executed "${out}")
message(STATUS "${FUZZER}: ${executed}")
