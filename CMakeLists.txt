cmake_minimum_required(VERSION 3.25)
project(sdre_apf_testbed VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user asks otherwise: the Riccati solve runs every control step.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TESTBED_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TESTBED_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(TESTBED_BUILD_PYTHON "Build the Python module (python3-dev, python3-numpy, python3-pybind11)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Bullet REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of plug-in libraries
find_package(Threads REQUIRED)

option(TESTBED_WERROR "Treat compiler warnings as errors (on in CI)" OFF)

# The warnings of the project's own code, per target: every library, executable, test,
# benchmark and fuzz target links testbed_warnings PRIVATE (through $<BUILD_INTERFACE:...>
# where the target is installed, so that the exported package never names it).
add_library(testbed_warnings INTERFACE)
target_compile_options(testbed_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wmissing-declarations
  # Designated initialisers (the schema's FieldInfo{.unit = ..., .doc = ...}) leave the
  # other members at their defaults on purpose; GCC before 14 warns about them anyway.
  -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # clang's -Wconversion also warns on every int index into a container; GCC's, which the
  # code is kept clean of, does not.
  target_compile_options(testbed_warnings INTERFACE -Wno-sign-conversion)
endif()
if(TESTBED_WERROR)
  target_compile_options(testbed_warnings INTERFACE -Werror)
endif()
# GCC 12 prints pages of -Wrestrict false positives (bug 105651) from libstdc++'s string
# code inlined at -O3, in code that copies nothing onto itself. Which targets they hit
# moves with GCC's inlining: moving the scene files into scene/ alone added config/'s. So
# the warning is off on GCC 12 only, for every target of the project, rather than
# on a list that the next change would outdate.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(testbed_warnings INTERFACE -Wno-restrict)
endif()

# Sanitizers for the whole build (tools/sanitize.sh: "address,undefined"); undefined
# behaviour is fatal, not a note in the log.
set(TESTBED_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list, e.g. address,undefined")
if(TESTBED_SANITIZE)
  add_compile_options(-fsanitize=${TESTBED_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TESTBED_SANITIZE})
endif()
# The libFuzzer target on the scene loader (clang only; tools/fuzz.sh): every library
# carries libFuzzer's coverage instrumentation.
option(TESTBED_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(TESTBED_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Every library of the project is a shared library in <build>/lib, found through $ORIGIN
# run paths: render/ can then be a module the command line opens on demand (a run without
# rendering never loads OSMesa, LLVM or assimp) that shares the one engine in the
# process, and the installed package is relocatable.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

# testbed_add_library(<layer> <sources>...): the shared library testbed_<layer>, alias and
# exported name testbed::<layer>, headers from the repository root (build) or
# <prefix>/include/testbed (installed).
function(testbed_add_library layer)
  set(target testbed_${layer})
  add_library(${target} SHARED ${ARGN})
  add_library(testbed::${layer} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${layer}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}
    INSTALL_RPATH "$ORIGIN")
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/testbed>)
  # Calls within one library stay direct (and inlinable), as in a static build.
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:testbed_warnings>)
  install(TARGETS ${target} EXPORT testbedTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# The plug-in C interface (plugin/controller_plugin.h): header only, no dependency. A
# plug-in links testbed::plugin and includes "plugin/controller_plugin.h".
add_library(testbed_plugin INTERFACE)
add_library(testbed::plugin ALIAS testbed_plugin)
set_target_properties(testbed_plugin PROPERTIES EXPORT_NAME plugin)
target_include_directories(testbed_plugin INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/testbed>)
install(TARGETS testbed_plugin EXPORT testbedTargets)

add_subdirectory(common)
add_subdirectory(config)
add_subdirectory(math)
add_subdirectory(controllers)
add_subdirectory(scene)
add_subdirectory(engine)
add_subdirectory(outputs)
add_subdirectory(render)
add_subdirectory(sweep)
add_subdirectory(app)
if(TESTBED_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# --- installation: libraries, public headers, the command line, assets, CMake package ---
# A header that needs a private dependency (Bullet, yaml-cpp) is not installed.
install(DIRECTORY common config math plugin controllers scene engine outputs render sweep app
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/testbed
  FILES_MATCHING PATTERN "*.h"
  PATTERN "bullet_shapes.h" EXCLUDE
  PATTERN "yaml_tree_builder.h" EXCLUDE)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/testbed/assets)
install(EXPORT testbedTargets NAMESPACE testbed:: FILE testbedTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/testbed)
configure_package_config_file(testbedConfig.cmake.in
  ${CMAKE_BINARY_DIR}/testbedConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/testbed)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/testbedConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/testbedConfig.cmake ${CMAKE_BINARY_DIR}/testbedConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/testbed)

if(TESTBED_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(TESTBED_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(TESTBED_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()
