# Action-primitive and checker plugins, each built as an outside plugin would be: every folder
# here with a CMakeLists.txt is added, and calls clutterplan_add_plugin() (docs/plugins.md).
include(ClutterplanPlugin)

file(GLOB plugin_lists CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
list(SORT plugin_lists)
foreach(list_file IN LISTS plugin_lists)
  get_filename_component(plugin_dir "${list_file}" DIRECTORY)
  add_subdirectory("${plugin_dir}")
endforeach()
