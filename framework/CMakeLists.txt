# The framework library. Its layers, lowest first, are listed in docs/architecture.md and in
# CLUTTERPLAN_LAYERS below; a layer includes only headers of its own or lower layers, which the
# test `architecture.layering` checks.
set(CLUTTERPLAN_LAYERS core geometry collision scene mechanics pushdb planning io viz
    CACHE INTERNAL "Framework layers, lowest first")

set(framework_sources "")
foreach(layer IN LISTS CLUTTERPLAN_LAYERS)
  file(GLOB layer_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp")
  list(APPEND framework_sources ${layer_sources})
endforeach()

add_library(clutterplan SHARED ${framework_sources})
add_library(clutterplan::clutterplan ALIAS clutterplan)
set_target_properties(clutterplan PROPERTIES
  OUTPUT_NAME clutterplan
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_features(clutterplan PUBLIC cxx_std_20)
target_compile_definitions(clutterplan
  PRIVATE CLUTTERPLAN_BUILDING_FRAMEWORK
          CLUTTERPLAN_VERSION_STRING="${PROJECT_VERSION}")
target_compile_options(clutterplan PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
target_include_directories(clutterplan
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Public dependencies appear in public headers; the others stay private to the library.
target_link_libraries(clutterplan
  PUBLIC Eigen3::Eigen
  PRIVATE fcl box2d::box2d yaml-cpp fmt::fmt spdlog::spdlog TBB::tbb nlohmann_json::nlohmann_json
          Boost::headers ${CMAKE_DL_LIBS})
