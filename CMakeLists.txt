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

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Bullet REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

option(TESTBED_WERROR "Treat compiler warnings as errors (on in CI)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wmissing-declarations
  # Designated initialisers (the schema's FieldInfo{.unit = ..., .doc = ...}) leave the
  # other members at their defaults on purpose; GCC before 14 warns about them anyway.
  -Wno-missing-field-initializers)
if(TESTBED_WERROR)
  add_compile_options(-Werror
    # GCC 12 false positive (bug 105651): -Wrestrict on std::string concatenation inlined
    # at -O3, in code that copies nothing onto itself.
    -Wno-error=restrict)
endif()

add_subdirectory(common)
add_subdirectory(config)
add_subdirectory(math)
add_subdirectory(controllers)
add_subdirectory(engine)
add_subdirectory(outputs)
add_subdirectory(render)
add_subdirectory(app)

if(TESTBED_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(TESTBED_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()
