# Engine: plants, obstacle motions, Bullet collision world, scenes, runs, metrics, plots.
add_library(testbed_engine
  scene.cpp
  scene_loader.cpp
  obstacle_motion.cpp
  kinematic_plant.cpp
  bullet_shapes.cpp
  collision_world.cpp
  dynamic_plant.cpp
  metrics.cpp
  simulation.cpp
  trajectory_writer.cpp
  expectations.cpp
  atomic_file.cpp
  run_outputs.cpp
  plant_comparison.cpp
  run_plots.cpp)
target_include_directories(testbed_engine PUBLIC ${PROJECT_SOURCE_DIR} ${BULLET_INCLUDE_DIRS})
target_compile_definitions(testbed_engine PUBLIC ${BULLET_DEFINITIONS})
target_link_libraries(testbed_engine PUBLIC testbed_controllers yaml-cpp nlohmann_json::nlohmann_json
  ${BULLET_LIBRARIES})
