# The Python package `clutterplan` (docs/python.md): a pybind11 module, clutterplan._core, and the
# pure-Python layer beside it, assembled in <build>/python/clutterplan so that
#   PYTHONPATH=<build>/python python3 -c "import clutterplan"
# works after the build, and installed by `cmake --install` into CLUTTERPLAN_PYTHON_INSTALL_DIR.
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "clutterplan: the Python module is not built (needs python3-dev and "
                  "pybind11-dev; apps/bootstrap.sh installs them)")
  return()
endif()

set(CLUTTERPLAN_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
set(package_dir "${PROJECT_BINARY_DIR}/python/clutterplan")

file(GLOB module_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
# NO_EXTRAS: without pybind11's link-time optimisation, whose serial LTRANS warning was the one
# line a fresh build printed (the bindings are thin; the work is in libclutterplan).
pybind11_add_module(clutterplan_python MODULE NO_EXTRAS ${module_sources})
target_link_libraries(clutterplan_python PRIVATE clutterplan::clutterplan)
target_compile_options(clutterplan_python PRIVATE -Wall -Wextra -Wshadow)
if(CLUTTERPLAN_WERROR)
  target_compile_options(clutterplan_python PRIVATE -Werror)
endif()

# The bundled plugins, relative to the module: in the build tree and once installed.
file(RELATIVE_PATH plugins_from_build_module "${package_dir}"
     "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/clutterplan/plugins")
file(RELATIVE_PATH plugins_from_installed_module "/${CLUTTERPLAN_PYTHON_INSTALL_DIR}/clutterplan"
     "/${CMAKE_INSTALL_LIBDIR}/clutterplan/plugins")
file(RELATIVE_PATH libdir_from_installed_module "/${CLUTTERPLAN_PYTHON_INSTALL_DIR}/clutterplan"
     "/${CMAKE_INSTALL_LIBDIR}")
target_compile_definitions(clutterplan_python PRIVATE
  CLUTTERPLAN_PYTHON_PLUGINS_FROM_BUILD_MODULE="${plugins_from_build_module}"
  CLUTTERPLAN_PYTHON_PLUGINS_FROM_INSTALLED_MODULE="${plugins_from_installed_module}")
set_target_properties(clutterplan_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${package_dir}"
  INSTALL_RPATH "$ORIGIN/${libdir_from_installed_module}")
# Importing the package is only useful with the plugins it plans with.
add_dependencies(clutterplan_python clutterplan_bundled_plugins)

file(GLOB package_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/clutterplan/*.py")
foreach(source IN LISTS package_sources)
  get_filename_component(name "${source}" NAME)
  configure_file("${source}" "${package_dir}/${name}" COPYONLY)
endforeach()

install(TARGETS clutterplan_python LIBRARY DESTINATION "${CLUTTERPLAN_PYTHON_INSTALL_DIR}/clutterplan")
install(FILES ${package_sources} DESTINATION "${CLUTTERPLAN_PYTHON_INSTALL_DIR}/clutterplan")

set(CLUTTERPLAN_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" PARENT_SCOPE)
set(CLUTTERPLAN_PYTHON_PACKAGE_PARENT "${PROJECT_BINARY_DIR}/python" PARENT_SCOPE)
