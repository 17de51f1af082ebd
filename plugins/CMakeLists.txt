# Action-primitive and checker plugins, each built as an outside plugin would be: every folder
# here with a CMakeLists.txt is added, and calls clutterplan_add_plugin() (docs/plugins.md).
include(ClutterplanPlugin)

file(GLOB plugin_lists CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
list(SORT plugin_lists)
foreach(list_file IN LISTS plugin_lists)
  get_filename_component(plugin_dir "${list_file}" DIRECTORY)
  add_subdirectory("${plugin_dir}")
endforeach()

# Every bundled plugin, for builds that need only the app and its plugins (bootstrap.sh demo).
add_custom_target(clutterplan_bundled_plugins)
foreach(list_file IN LISTS plugin_lists)
  get_filename_component(plugin_dir "${list_file}" DIRECTORY)
  get_property(plugin_targets DIRECTORY "${plugin_dir}" PROPERTY BUILDSYSTEM_TARGETS)
  foreach(plugin_target IN LISTS plugin_targets)
    get_target_property(plugin_type ${plugin_target} TYPE)
    if(plugin_type STREQUAL "MODULE_LIBRARY")
      add_dependencies(clutterplan_bundled_plugins ${plugin_target})
    endif()
  endforeach()
endforeach()
