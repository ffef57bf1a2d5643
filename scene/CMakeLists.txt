# Scene: the description of one experiment (configuration types, schema, rules, loader,
# canonical form, limits), apart from the simulation that runs it (engine/).
testbed_add_library(scene
  obstacle_config.cpp
  robot_config.cpp
  plot_output_config.cpp
  sensing_config.cpp
  scene_schema.cpp
  scene_validation.cpp
  scene_loader.cpp
  canonical_scene.cpp
  valid_scene.cpp
  law_loader.cpp
  view_region.cpp)
target_link_libraries(testbed_scene PUBLIC testbed_controllers testbed_config testbed_common)
