# clutterplan_add_plugin(<target> SOURCES <file>...
#                        [NAME <plugin name>] [LINK_LIBRARIES <lib>...]
#                        [OUTPUT_DIRECTORY <dir>] [INSTALL_DESTINATION <dir>] [NO_INSTALL])
#
# Builds one clutterplan plugin as a MODULE library named clutterplan_<NAME>.so (NAME defaults to
# <target> without a leading "clutterplan_"; it should be the name the plugin declares), with
# hidden visibility, linked to clutterplan::clutterplan. It lands in
# <project build dir>/<libdir>/clutterplan/plugins, the folder the app searches relative to itself,
# and installs to <libdir>/clutterplan/plugins. The same function serves plugins/ in the
# clutterplan tree and projects that call find_package(clutterplan); docs/plugins.md has an example.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(clutterplan_add_plugin target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_INSTALL" "NAME;OUTPUT_DIRECTORY;INSTALL_DESTINATION"
                        "SOURCES;LINK_LIBRARIES")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "clutterplan_add_plugin(${target}): unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "clutterplan_add_plugin(${target}): SOURCES is required")
  endif()
  if(NOT TARGET clutterplan::clutterplan)
    message(FATAL_ERROR "clutterplan_add_plugin(${target}): no target clutterplan::clutterplan; "
                        "call find_package(clutterplan) first")
  endif()
  if(NOT arg_NAME)
    string(REGEX REPLACE "^clutterplan_" "" arg_NAME "${target}")
  endif()
  if(NOT arg_OUTPUT_DIRECTORY)
    set(arg_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/clutterplan/plugins")
  endif()
  if(NOT arg_INSTALL_DESTINATION)
    set(arg_INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/clutterplan/plugins")
  endif()

  add_library(${target} MODULE ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE clutterplan::clutterplan ${arg_LINK_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "clutterplan_${arg_NAME}"
    SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${arg_OUTPUT_DIRECTORY}"
    # The host has libclutterplan loaded already; the RPATH is for ldd and other loaders.
    INSTALL_RPATH_USE_LINK_PATH ON)
  if(NOT IS_ABSOLUTE "${arg_INSTALL_DESTINATION}")
    file(RELATIVE_PATH to_libdir "/${arg_INSTALL_DESTINATION}" "/${CMAKE_INSTALL_LIBDIR}")
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/${to_libdir}")
  endif()
  if(NOT arg_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION "${arg_INSTALL_DESTINATION}")
  endif()
endfunction()
