# The framework library. Its layers, lowest first, are listed in docs/architecture.md and in
# CLUTTERPLAN_LAYERS below; a layer includes only headers of its own or lower layers, which the
# test `architecture.layering` checks.
set(CLUTTERPLAN_LAYERS core geometry collision scene mechanics pushdb planning io task viz experiments
    CACHE INTERNAL "Framework layers, lowest first")

set(framework_sources "")
foreach(layer IN LISTS CLUTTERPLAN_LAYERS)
  file(GLOB layer_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp")
  list(APPEND framework_sources ${layer_sources})
endforeach()

configure_file(include/clutterplan/core/version_config.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/clutterplan/core/version_config.hpp @ONLY)

add_library(clutterplan SHARED ${framework_sources})
add_library(clutterplan::clutterplan ALIAS clutterplan)
set_target_properties(clutterplan PROPERTIES
  OUTPUT_NAME clutterplan
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
# A cold build compiles the sources in batches of a few files of a layer (CMake's unity build):
# Eigen, fmt and the standard library are parsed once per batch, not once per file.
option(CLUTTERPLAN_UNITY_BUILD "Compile the library in batches of sources (faster cold builds)" ON)
if(CLUTTERPLAN_UNITY_BUILD)
  set_target_properties(clutterplan PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  # Its class holds a type of its anonymous namespace, which GCC (-Wsubobject-linkage) only
  # accepts in a file compiled on its own.
  set_source_files_properties(src/planning/plugin_loader.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
target_compile_features(clutterplan PUBLIC cxx_std_20)
target_compile_definitions(clutterplan PRIVATE CLUTTERPLAN_BUILDING_FRAMEWORK)
target_compile_options(clutterplan PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
# The library's hot loops at -O3 in a Release build (the bootstrap builds the rest at -O2 to keep
# a cold build short); calls between its own exported functions bound inside it (interposing
# them is not supported), so they can be inlined; no errno from the maths functions. None of it
# changes a result (docs/benchmarks.md, "Compiler options").
target_compile_options(clutterplan PRIVATE $<$<CONFIG:Release>:-O3> -fno-semantic-interposition
                                           -fno-math-errno)
option(CLUTTERPLAN_WERROR "Treat the library's compiler warnings as errors (CI turns it on)" OFF)
if(CLUTTERPLAN_WERROR)
  target_compile_options(clutterplan PRIVATE -Werror)
endif()
target_include_directories(clutterplan
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Public dependencies appear in public headers; the others stay private to the library.
target_link_libraries(clutterplan
  PUBLIC Eigen3::Eigen
  PRIVATE fcl yaml-cpp fmt::fmt spdlog::spdlog TBB::tbb nlohmann_json::nlohmann_json
          Boost::headers clutterplan_deps::ompl ${CMAKE_DL_LIBS})

# The app finds plugins relative to itself: <bindir>/<this>/ (the build tree mirrors the install).
file(RELATIVE_PATH clutterplan_plugin_dir_from_bindir "/${CMAKE_INSTALL_BINDIR}"
     "/${CMAKE_INSTALL_LIBDIR}/clutterplan/plugins")
set_property(SOURCE src/planning/plugin_search_path.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             CLUTTERPLAN_PLUGIN_DIR_FROM_BINDIR="${clutterplan_plugin_dir_from_bindir}")

# Install and export, so out-of-tree plugins can find_package(clutterplan) (docs/plugins.md).
include(CMakePackageConfigHelpers)
set(CLUTTERPLAN_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/clutterplan")
set(CLUTTERPLAN_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/clutterplan/plugins")
set_target_properties(clutterplan PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS clutterplan EXPORT clutterplanTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT clutterplanTargets NAMESPACE clutterplan::
        DESTINATION ${CLUTTERPLAN_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/clutterplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/clutterplanConfig.cmake
  INSTALL_DESTINATION ${CLUTTERPLAN_CMAKE_INSTALL_DIR}
  PATH_VARS CLUTTERPLAN_PLUGIN_INSTALL_DIR CMAKE_INSTALL_INCLUDEDIR)
# 0.x: minor versions may change the C++ interface plugins compile against.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/clutterplanConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/clutterplanConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/clutterplanConfigVersion.cmake
              cmake/ClutterplanPlugin.cmake
        DESTINATION ${CLUTTERPLAN_CMAKE_INSTALL_DIR})
