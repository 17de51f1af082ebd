find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per folder under unit/, named clutterplan_tests_<folder>; every test case is
# visible to CTest through gtest_discover_tests.
set(CLUTTERPLAN_SOURCE_ROOT "${PROJECT_SOURCE_DIR}")
set(CLUTTERPLAN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared")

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
  add_executable(${target} ${group_sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support
                                               ${PROJECT_SOURCE_DIR}/framework/src)
  target_compile_definitions(${target} PRIVATE
    CLUTTERPLAN_SOURCE_ROOT="${CLUTTERPLAN_SOURCE_ROOT}"
    CLUTTERPLAN_SHARED_DIR="${CLUTTERPLAN_SHARED_DIR}"
    CLUTTERPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_link_libraries(${target} PRIVATE clutterplan::clutterplan GTest::gtest_main GTest::gmock
                                          fmt::fmt yaml-cpp nlohmann_json::nlohmann_json)
  gtest_discover_tests(${target} TEST_PREFIX "${group}." DISCOVERY_TIMEOUT 60)
endforeach()

# Lower layers never include higher ones.
add_test(NAME architecture.layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}
                 "-DLAYERS=${CLUTTERPLAN_LAYERS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

if(CLUTTERPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The CLI tests run the app.
if(TARGET clutterplan_tests_cli)
  add_dependencies(clutterplan_tests_cli clutterplan_app)
endif()

# The layering check must be able to fail: with the layer order reversed it reports violations.
add_test(NAME architecture.layering_check_detects_violations
         COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}
                 "-DLAYERS=viz;io;planning;pushdb;mechanics;scene;collision;geometry;core"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(architecture.layering_check_detects_violations PROPERTIES WILL_FAIL TRUE)
