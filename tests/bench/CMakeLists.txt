find_package(benchmark REQUIRED)
# Google Benchmark programs: not part of the default test run. Run them by hand as
# docs/benchmarks.md says.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/framework/src)
  target_link_libraries(${name} PRIVATE clutterplan::clutterplan benchmark::benchmark fmt::fmt)
endforeach()

# The cross-checker benchmark drives the Box2D engine directly.
if(TARGET bench_checker)
  target_link_libraries(bench_checker PRIVATE clutterplan_box2d_engine)
endif()
