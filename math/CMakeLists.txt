# Linear-algebra kernels: Eigen only, no I/O.
add_library(testbed_math care_solver.cpp)
target_include_directories(testbed_math PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_math PUBLIC Eigen3::Eigen)
