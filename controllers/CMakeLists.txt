# Controllers: the bicycle model, the SDC factorisation, cost shaping, the laws behind one
# interface (SDRE, LQR, pure pursuit, plug-ins through plugin/controller_plugin.h), the CBF
# safety filter, and their configuration (schema and rules). Math, the configuration layer,
# common (loading a plug-in) and the plug-in interface only.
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
  riccati_diagnostics.cpp
  pure_pursuit_controller.cpp
  plugin_controller.cpp
  control_stack.cpp
  safety_filter_config.cpp
  cbf_barrier.cpp
  cbf_filter.cpp)
target_link_libraries(testbed_controllers PUBLIC testbed_math testbed_config PRIVATE testbed_common nlohmann_json::nlohmann_json)
