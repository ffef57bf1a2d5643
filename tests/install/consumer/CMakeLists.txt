# A project outside the testbed's tree that uses the installed package: it finds it with
# find_package(testbed), links the engine and the outputs layer, and runs a scene.
cmake_minimum_required(VERSION 3.25)
project(testbed_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(testbed 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE testbed::engine testbed::outputs)
