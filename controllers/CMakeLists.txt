# Controllers: pure functions of the measured state; depend on math only.
add_library(testbed_controllers
  bicycle_model.cpp
  sdc_factorization.cpp
  cost_shaping.cpp
  lqr_controller.cpp
  controller.cpp)
target_include_directories(testbed_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_controllers PUBLIC testbed_math)
