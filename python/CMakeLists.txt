# The Python module `testbed` (docs/python.md): the native part _testbed (pybind11) on the
# same engine, sweep and output libraries as the command line, and the package around it
# (python/testbed/*.py). Built for Debian's python3 (/usr/bin/python3), whose pybind11 and
# numpy come from Debian's packages (python3-pybind11, python3-numpy): the interpreter
# found first on PATH may be another one that has neither.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.11 COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(WARNING "The Python module is not built: it needs python3-dev, python3-numpy and python3-pybind11 "
                  "(tools/setup.sh installs them), or -DTESTBED_BUILD_PYTHON=OFF")
  return()
endif()

# Where `cmake --install` puts the package: Debian's layout for the prefix
# (<prefix>/lib/python3/dist-packages), so that with the prefix /usr it is Debian's own.
set(TESTBED_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python package is installed, relative to the prefix")
set(package_dir ${CMAKE_BINARY_DIR}/python/testbed)

# NO_EXTRAS: no link-time optimisation (the libraries it calls are shared anyway) and no
# stripping, so the build prints no lto-wrapper notes and the module keeps its symbols.
pybind11_add_module(testbed_python MODULE NO_EXTRAS
  env.cpp
  module.cpp
  observation_dict.cpp
  python_errors.cpp
  python_law.cpp
  python_scene.cpp
  result_arrays.cpp)
target_include_directories(testbed_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_python PRIVATE testbed_app testbed_sweep testbed_outputs testbed_engine
  Python3::NumPy nlohmann_json::nlohmann_json testbed_warnings)
target_compile_definitions(testbed_python PRIVATE TESTBED_VERSION="${PROJECT_VERSION}")
file(RELATIVE_PATH to_libdir ${CMAKE_INSTALL_PREFIX}/${TESTBED_PYTHON_INSTALL_DIR}/testbed
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(testbed_python PROPERTIES
  OUTPUT_NAME _testbed
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  BUILD_RPATH "$ORIGIN/../../lib"
  INSTALL_RPATH "$ORIGIN/${to_libdir}")

# The pure-Python part beside the native module, in the build tree as installed; and
# where the meshes are from the package's folder (_layout.py), for rendered runs.
set(package_files __init__.py _sweep.py)
foreach(f ${package_files})
  configure_file(testbed/${f} ${package_dir}/${f} COPYONLY)
endforeach()
file(WRITE ${package_dir}/_layout.py "ASSETS = '../../assets'  # the build tree's link to assets/\n")
file(RELATIVE_PATH to_assets ${CMAKE_INSTALL_PREFIX}/${TESTBED_PYTHON_INSTALL_DIR}/testbed
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/testbed/assets)
file(WRITE ${CMAKE_BINARY_DIR}/python/installed_layout.py "ASSETS = '${to_assets}'  # share/testbed/assets\n")

install(TARGETS testbed_python LIBRARY DESTINATION ${TESTBED_PYTHON_INSTALL_DIR}/testbed)
list(TRANSFORM package_files PREPEND testbed/)
install(FILES ${package_files} DESTINATION ${TESTBED_PYTHON_INSTALL_DIR}/testbed)
install(FILES ${CMAKE_BINARY_DIR}/python/installed_layout.py DESTINATION ${TESTBED_PYTHON_INSTALL_DIR}/testbed
        RENAME _layout.py)
set(TESTBED_PYTHON_BUILT ON PARENT_SCOPE)
set(TESTBED_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
