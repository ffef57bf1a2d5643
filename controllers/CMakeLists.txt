# Controllers: the bicycle model, the SDC factorisation, cost shaping, the SDRE and LQR
# laws behind one interface, the CBF safety filter, and their configuration (schema and
# rules). Math and the configuration layer only.
testbed_add_library(controllers
  bicycle_model.cpp
  sdc_factorization.cpp
  cost_shaping.cpp
  robot_geometry.cpp
  controller_config.cpp
  observation.cpp
  controller.cpp
  sdre_controller.cpp
  lqr_controller.cpp
  control_stack.cpp
  safety_filter_config.cpp
  cbf_barrier.cpp
  cbf_filter.cpp)
target_link_libraries(testbed_controllers PUBLIC testbed_math testbed_config)
