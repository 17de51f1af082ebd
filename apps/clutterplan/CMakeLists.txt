file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(clutterplan_app ${app_sources})
# One translation unit per batch of commands: every command includes CLI11, a header-only library
# whose namespace-scope validators cost ~9 s of compile time in each file that includes it.
set_target_properties(clutterplan_app PROPERTIES OUTPUT_NAME clutterplan
                      UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 14)
target_compile_options(clutterplan_app PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
target_link_libraries(clutterplan_app PRIVATE clutterplan::clutterplan CLI11::CLI11 spdlog::spdlog
                                              fmt::fmt nlohmann_json::nlohmann_json)
install(TARGETS clutterplan_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The installed app finds libclutterplan in <prefix>/<libdir>.
file(RELATIVE_PATH clutterplan_libdir_from_bindir "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(clutterplan_app PROPERTIES
  INSTALL_RPATH "$ORIGIN/${clutterplan_libdir_from_bindir}")
