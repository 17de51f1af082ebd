# CTest plugins.out_of_tree: install the build into a temporary prefix, build the sample plugin
# project (tests/out_of_tree_plugin) against it with find_package(clutterplan), and check that the
# *installed* app lists that plugin with --plugin-path, and the plugins installed beside it without.
# Usage: cmake -DBUILD_DIR=... -DSAMPLE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX_COMPILER=...
#              [-DCOMPILER_LAUNCHER=...] -P out_of_tree_plugin_test.cmake
foreach(var BUILD_DIR SAMPLE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "out_of_tree_plugin_test.cmake: ${var} is not set")
  endif()
endforeach()

set(prefix "${WORK_DIR}/prefix")
set(sample_build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# Runs a command; fails the test with its output unless it exits 0. Sets <out_var> to the output.
function(run_checked step out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${ARGN}\n${out}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(expect_contains step output expected)
  string(FIND "${output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${step}: expected the output to contain\n  ${expected}\nbut it was:\n${output}")
  endif()
endfunction()

run_checked("install" out ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")

set(launcher "")
if(COMPILER_LAUNCHER)
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER}")
endif()
run_checked("configure the sample plugin" out
  ${CMAKE_COMMAND} -S "${SAMPLE_DIR}" -B "${sample_build}" -G "${GENERATOR}"
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" ${launcher})
run_checked("build the sample plugin" out ${CMAKE_COMMAND} --build "${sample_build}")

file(GLOB_RECURSE sample_plugin "${sample_build}/*/clutterplan/plugins/clutterplan_sample_reject.so")
if(NOT sample_plugin)
  message(FATAL_ERROR "the sample plugin was not built into <build>/<libdir>/clutterplan/plugins")
endif()
get_filename_component(sample_plugin_dir "${sample_plugin}" DIRECTORY)

# The installed app, with nothing from the environment pointing back into the build tree.
set(installed_app ${CMAKE_COMMAND} -E env --unset=CLUTTERPLAN_PLUGIN_PATH --unset=LD_LIBRARY_PATH
    "${prefix}/bin/clutterplan")

run_checked("installed app with --plugin-path" out
  ${installed_app} plugins --plugin-path "${sample_plugin_dir}")
expect_contains("installed app with --plugin-path" "${out}"
  "primitive sample_reject: Accepts only candidates close to the target's centre")
expect_contains("installed app with --plugin-path" "${out}" "  file: ${sample_plugin}")
expect_contains("installed app with --plugin-path" "${out}"
  "    max_offset: number, default 0.01, range [0, 0.2]: Largest accepted lateral offset [m].")
string(FIND "${out}" "warning" warning_at)
if(NOT warning_at EQUAL -1)
  message(FATAL_ERROR "installed app with --plugin-path: unexpected warnings:\n${out}")
endif()

# The installed app uses the installed library (its RPATH), not the build tree's.
find_program(LDD ldd)
if(LDD)
  run_checked("ldd of the installed app" out ${LDD} "${prefix}/bin/clutterplan")
  expect_contains("ldd of the installed app" "${out}" "libclutterplan.so.0 => ${prefix}/")
endif()

# Without options: the plugins installed beside the app (those built from plugins/, if any).
run_checked("installed app without options" out ${installed_app} plugins)
file(GLOB_RECURSE installed_plugins "${prefix}/*/clutterplan/plugins/*.so")
foreach(plugin IN LISTS installed_plugins)
  expect_contains("installed app without options" "${out}" "  file: ${plugin}")
endforeach()
string(FIND "${out}" "warning" warning_at)
if(NOT warning_at EQUAL -1)
  message(FATAL_ERROR "installed app without options: unexpected warnings:\n${out}")
endif()
list(LENGTH installed_plugins count)
message(STATUS "out-of-tree plugin loaded by the installed app; ${count} installed plugin(s) listed")
