# libFuzzer targets (CLUTTERPLAN_FUZZ=ON, clang): one per loader of untrusted input. Each also
# becomes a CTest test `fuzz.<target>` (label `fuzz`): a deterministic run of
# CLUTTERPLAN_FUZZ_RUNS inputs (seed 1) from the seed corpus. docs/hardening.md has the long run.
set(CLUTTERPLAN_FUZZ_RUNS 20000 CACHE STRING "Inputs each fuzz.<target> test runs")

set(seed_dirs_scene_loader "${PROJECT_SOURCE_DIR}/scenes" "${PROJECT_SOURCE_DIR}/scenes/pushes")
set(seed_dirs_push_file_loader "${PROJECT_SOURCE_DIR}/scenes/pushes")
set(seed_dirs_plan_file_loaders "${PROJECT_SOURCE_DIR}/tests/fuzz/seeds/plan_files")
set(seed_dirs_push_table_reader "${PROJECT_SOURCE_DIR}/tests/fuzz/seeds/push_table")
# Damage descriptions, as for the push tables (fuzz_targets.hpp, damaged()).
set(seed_dirs_refined_rows_reader "${PROJECT_SOURCE_DIR}/tests/fuzz/seeds/push_table")

foreach(target scene_loader push_file_loader plan_file_loaders push_table_reader
               refined_rows_reader)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE clutterplan::clutterplan)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  if(CLUTTERPLAN_BUILD_TESTS)
    add_test(NAME fuzz.${target}
             COMMAND ${CMAKE_COMMAND}
                     -DFUZZER=$<TARGET_FILE:fuzz_${target}>
                     -DWORK_DIR=${PROJECT_BINARY_DIR}/test-scratch/fuzz_${target}
                     "-DSEED_DIRS=${seed_dirs_${target}}"
                     "-DREGRESSION_DIR=${PROJECT_SOURCE_DIR}/tests/fuzz/regressions/${target}"
                     -DRUNS=${CLUTTERPLAN_FUZZ_RUNS}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
    set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 900)
  endif()
endforeach()
