find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per folder under unit/, named clutterplan_tests_<folder>; every test case is
# visible to CTest through gtest_discover_tests.
set(CLUTTERPLAN_SOURCE_ROOT "${PROJECT_SOURCE_DIR}")
set(CLUTTERPLAN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared")

add_library(clutterplan_test_support STATIC support/test_paths.cpp)
target_include_directories(clutterplan_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(clutterplan_test_support PRIVATE
  CLUTTERPLAN_SOURCE_ROOT="${CLUTTERPLAN_SOURCE_ROOT}"
  CLUTTERPLAN_SHARED_DIR="${CLUTTERPLAN_SHARED_DIR}"
  CLUTTERPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")

file(GLOB unit_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*")
foreach(dir IN LISTS unit_dirs)
  if(NOT IS_DIRECTORY "${dir}")
    continue()
  endif()
  get_filename_component(group "${dir}" NAME)
  file(GLOB group_sources CONFIGURE_DEPENDS "${dir}/*.cpp")
  if(NOT group_sources)
    continue()
  endif()
  set(target clutterplan_tests_${group})
  add_executable(${target} ${group_sources})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/framework/src)
  target_link_libraries(${target} PRIVATE clutterplan_test_support clutterplan::clutterplan
                                          GTest::gtest_main GTest::gmock
                                          fmt::fmt yaml-cpp nlohmann_json::nlohmann_json)
  # Tests never touch the user's cache: their push database lives in the build tree.
  gtest_discover_tests(${target} TEST_PREFIX "${group}." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "CLUTTERPLAN_CACHE_DIR=${PROJECT_BINARY_DIR}/test-cache")
endforeach()
# The trajectory codec is private to the library (hidden symbols): its test compiles it in.
target_sources(clutterplan_tests_pushdb
               PRIVATE ${PROJECT_SOURCE_DIR}/framework/src/pushdb/trajectory_codec.cpp)
# So are the transits' motion check, an OMPL adapter, and the order blockers are tried in.
target_sources(clutterplan_tests_task
               PRIVATE ${PROJECT_SOURCE_DIR}/framework/src/task/clearance_motion_validator.cpp
                       ${PROJECT_SOURCE_DIR}/framework/src/task/blocker_order.cpp)
target_link_libraries(clutterplan_tests_task PRIVATE clutterplan_deps::ompl)

# Lower layers never include higher ones.
add_test(NAME architecture.layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}
                 "-DLAYERS=${CLUTTERPLAN_LAYERS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

if(CLUTTERPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The fuzz targets' code, replayed on the kept inputs in the normal build.
if(TARGET clutterplan_tests_fuzz)
  target_include_directories(clutterplan_tests_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
endif()

# The checker tests drive the Box2D engine directly and load its plugin.
if(TARGET clutterplan_tests_checker)
  target_link_libraries(clutterplan_tests_checker PRIVATE clutterplan_box2d_engine)
  add_dependencies(clutterplan_tests_checker clutterplan_box2d_checker)
endif()

# The tutorials run the app, and tutorial 7 the Python package with its interpreter.
if(TARGET clutterplan_tests_docs)
  set(tutorial_python "")
  if(TARGET clutterplan_python)
    set(tutorial_python "${CLUTTERPLAN_PYTHON_EXECUTABLE}")
    add_dependencies(clutterplan_tests_docs clutterplan_python)
  endif()
  target_compile_definitions(clutterplan_tests_docs PRIVATE
                             CLUTTERPLAN_TUTORIAL_PYTHON="${tutorial_python}")
  add_dependencies(clutterplan_tests_docs clutterplan_app)
endif()

# The CLI tests run the app.
if(TARGET clutterplan_tests_cli)
  add_dependencies(clutterplan_tests_cli clutterplan_app)
endif()

# The Python package (python/): its tests, and the tutorial scripts in docs/ run as a reader runs
# them, from the repository root without arguments. Tests compare with the app's JSON.
if(TARGET clutterplan_python)
  set(python_environment
    "PYTHONPATH=${CLUTTERPLAN_PYTHON_PACKAGE_PARENT}"
    "CLUTTERPLAN_CACHE_DIR=${PROJECT_BINARY_DIR}/test-cache"
    "CLUTTERPLAN_SOURCE_ROOT=${PROJECT_SOURCE_DIR}"
    "CLUTTERPLAN_APP=$<TARGET_FILE:clutterplan_app>")
  file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
  foreach(test_file IN LISTS python_tests)
    get_filename_component(test_name "${test_file}" NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${CLUTTERPLAN_PYTHON_EXECUTABLE} -m unittest -v ${test_name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${test_name} PROPERTIES ENVIRONMENT "${python_environment}"
                                                        TIMEOUT 300)
  endforeach()
  file(GLOB python_scripts CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/tutorials/python/*.py")
  foreach(script IN LISTS python_scripts)
    get_filename_component(script_name "${script}" NAME_WE)
    add_test(NAME docs.python.${script_name}
             COMMAND ${CLUTTERPLAN_PYTHON_EXECUTABLE} "${script}"
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(docs.python.${script_name} PROPERTIES ENVIRONMENT "${python_environment}"
                                                               TIMEOUT 300)
  endforeach()
endif()

# The API reference (docs/api): every public declaration documented, and the check can fail.
if(DOXYGEN_FOUND)
  add_test(NAME docs.api_reference
           COMMAND "${DOXYGEN_EXECUTABLE}" "${CLUTTERPLAN_API_DOCS_DIR}/Doxyfile")
  add_test(NAME docs.api_reference_detects_undocumented
           COMMAND ${CMAKE_COMMAND} "-DDOXYGEN=${DOXYGEN_EXECUTABLE}"
                   "-DDOXYFILE=${CLUTTERPLAN_API_DOCS_DIR}/Doxyfile"
                   "-DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/api_docs/undocumented.hpp"
                   "-DNAMESPACES=${PROJECT_SOURCE_DIR}/docs/api/namespaces.dox"
                   "-DSCRATCH=${PROJECT_BINARY_DIR}/test-scratch/api_docs_undocumented"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/api_docs/check_undocumented_fails.cmake)
else()
  # Skipped, not passed: bootstrap.sh installs doxygen for the suite.
  add_test(NAME docs.api_reference COMMAND ${CMAKE_COMMAND} -E echo "doxygen not found: skipped")
  set_tests_properties(docs.api_reference PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()

# The layering check must be able to fail: with the layer order reversed it reports violations.
add_test(NAME architecture.layering_check_detects_violations
         COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}
                 "-DLAYERS=experiments;viz;task;io;planning;pushdb;mechanics;scene;collision;geometry;core"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(architecture.layering_check_detects_violations PROPERTIES WILL_FAIL TRUE)

# Plugin tests. Test plugins are built like real ones but into a folder of their own (so the app's
# default search finds none of them) and never installed; see docs/plugins.md.
include(ClutterplanPlugin)
set(CLUTTERPLAN_TEST_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/plugins")
clutterplan_add_plugin(clutterplan_test_plugin_reject_all NAME reject_all
  SOURCES plugins/reject_all/reject_all.cpp
  OUTPUT_DIRECTORY "${CLUTTERPLAN_TEST_PLUGIN_DIR}" NO_INSTALL)
clutterplan_add_plugin(clutterplan_test_plugin_no_entry NAME no_entry
  SOURCES plugins/no_entry/no_entry.cpp
  OUTPUT_DIRECTORY "${CLUTTERPLAN_TEST_PLUGIN_DIR}" NO_INSTALL)
set(clutterplan_test_plugins clutterplan_test_plugin_reject_all clutterplan_test_plugin_no_entry)
foreach(variant abi_mismatch create_throws create_returns_null null_fields wrong_name
                duplicate_reject_all future_framework other_kind)
  clutterplan_add_plugin(clutterplan_test_plugin_${variant} NAME ${variant}
    SOURCES plugins/broken/broken_plugin.cpp
    OUTPUT_DIRECTORY "${CLUTTERPLAN_TEST_PLUGIN_DIR}" NO_INSTALL)
  string(TOUPPER "${variant}" variant_macro)
  target_compile_definitions(clutterplan_test_plugin_${variant} PRIVATE BROKEN_${variant_macro})
  list(APPEND clutterplan_test_plugins clutterplan_test_plugin_${variant})
endforeach()
if(TARGET clutterplan_tests_plugins)
  target_compile_definitions(clutterplan_tests_plugins PRIVATE
    CLUTTERPLAN_TEST_PLUGIN_DIR="${CLUTTERPLAN_TEST_PLUGIN_DIR}")
  add_dependencies(clutterplan_tests_plugins clutterplan_app ${clutterplan_test_plugins})
endif()

# An out-of-tree plugin built against the *installed* package and loaded by the installed app.
# Needs the whole build (it installs it), so run it after building all targets.
add_test(NAME plugins.out_of_tree
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSAMPLE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/test-scratch/out_of_tree_plugin
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin_test.cmake)
set_tests_properties(plugins.out_of_tree PROPERTIES TIMEOUT 120)

# The parallel loop's header is used directly by the core tests.
if(TARGET clutterplan_tests_core)
  target_link_libraries(clutterplan_tests_core PRIVATE TBB::tbb)
endif()

# Under ThreadSanitizer: a deliberate race in a parallel loop must be reported (the run would
# otherwise pass just as well if TSan could not see the loops' threads).
if(CLUTTERPLAN_SANITIZE MATCHES "thread")
  add_executable(clutterplan_tsan_deliberate_race tsan/deliberate_race.cpp)
  target_include_directories(clutterplan_tsan_deliberate_race PRIVATE ${PROJECT_SOURCE_DIR}/framework/src)
  target_link_libraries(clutterplan_tsan_deliberate_race PRIVATE TBB::tbb)
  add_test(NAME tsan.detects_a_race_in_a_parallel_loop COMMAND clutterplan_tsan_deliberate_race)
  set_tests_properties(tsan.detects_a_race_in_a_parallel_loop PROPERTIES
    ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1"
    PASS_REGULAR_EXPRESSION "WARNING: ThreadSanitizer: data race")
endif()
