cmake_minimum_required(VERSION 3.22)
project(clutterplan VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Physics-based grasp planning through clutter")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CLUTTERPLAN_BUILD_TESTS "Build the test suite" ON)
option(CLUTTERPLAN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CLUTTERPLAN_BUILD_PYTHON "Build the Python module (pybind11; docs/python.md)" ON)

# Sanitizers for the whole build (docs/hardening.md): "address,undefined" or "thread".
set(CLUTTERPLAN_SANITIZE "" CACHE STRING "Sanitizers for the whole build, e.g. address,undefined or thread")
if(CLUTTERPLAN_SANITIZE)
  add_compile_options(-fsanitize=${CLUTTERPLAN_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${CLUTTERPLAN_SANITIZE})
endif()
# libFuzzer targets (fuzz/): clang only; the library is instrumented for coverage too.
option(CLUTTERPLAN_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(CLUTTERPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CLUTTERPLAN_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14, or use the preset 'fuzz'")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/framework/cmake")
include(ClutterplanDependencies)

# Build-tree layout mirrors the install tree, so the app finds its plugins beside it either way.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(apps)
if(CLUTTERPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The API reference of the public headers (docs/api): cmake --build build --target
# clutterplan_api_docs writes build/docs/api/html/index.html; an undocumented declaration fails.
find_package(Doxygen QUIET)
set(CLUTTERPLAN_API_DOCS_DIR "${PROJECT_BINARY_DIR}/docs/api")
if(DOXYGEN_FOUND)
  configure_file(docs/api/Doxyfile.in "${CLUTTERPLAN_API_DOCS_DIR}/Doxyfile" @ONLY)
  add_custom_target(clutterplan_api_docs
    COMMAND "${DOXYGEN_EXECUTABLE}" "${CLUTTERPLAN_API_DOCS_DIR}/Doxyfile"
    COMMENT "API reference: ${CLUTTERPLAN_API_DOCS_DIR}/html/index.html" VERBATIM)
endif()

if(CLUTTERPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CLUTTERPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()
