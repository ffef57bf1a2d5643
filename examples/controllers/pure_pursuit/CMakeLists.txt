# The example plug-in, built on its own against an installed testbed:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<testbed prefix> && cmake --build build
# gives build/libpure_pursuit.so, which crossing.yaml names.
cmake_minimum_required(VERSION 3.25)
project(pure_pursuit_plugin CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(testbed 0.1 REQUIRED)          # testbed::plugin: the header plugin/controller_plugin.h
find_package(nlohmann_json 3 REQUIRED)      # parses the scene's params

add_library(pure_pursuit MODULE pure_pursuit_plugin.cpp)  # MODULE: loaded with dlopen, prefix lib
target_link_libraries(pure_pursuit PRIVATE testbed::plugin nlohmann_json::nlohmann_json)
set_target_properties(pure_pursuit PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}   # build/libpure_pursuit.so
  CXX_VISIBILITY_PRESET hidden                   # -fvisibility=hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pure_pursuit PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    # No fused multiply-add: the law's arithmetic stays the in-tree law's, bit for bit, on
    # targets with FMA (aarch64, -march=native) too.
    -ffp-contract=off)
  # Export testbed_controller_plugin only (exports.map says why the visibility preset alone
  # does not hide the standard library's instantiations).
  target_link_options(pure_pursuit PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
  set_property(TARGET pure_pursuit APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
endif()
