# The Box2D cross-checker. Its engine is a static library too, so tests can drive it directly;
# Box2D stays private to this folder.
find_package(box2d 2.4 REQUIRED)
add_library(clutterplan_box2d_engine STATIC box2d_replay.cpp box2d_checker.cpp)
target_include_directories(clutterplan_box2d_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clutterplan_box2d_engine PUBLIC clutterplan::clutterplan
                                               PRIVATE box2d::box2d fmt::fmt)
target_compile_options(clutterplan_box2d_engine PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
set_target_properties(clutterplan_box2d_engine PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

clutterplan_add_plugin(clutterplan_box2d_checker NAME box2d SOURCES plugin.cpp
                       LINK_LIBRARIES clutterplan_box2d_engine)
