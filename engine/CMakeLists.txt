# Engine: the simulation of a scene (scene/): plants, obstacle motions, Bullet collision
# world, the sensing model, runs and their metrics.
testbed_add_library(engine
  obstacle_motion.cpp
  kinematic_plant.cpp
  bullet_shapes.cpp
  collision_world.cpp
  dynamic_plant.cpp
  metrics.cpp
  sensing_model.cpp
  divergence.cpp
  simulation.cpp)
# Bullet is private (only the .cpp files and engine/bullet_shapes.h, which is not
# installed, include it); its headers are not ours to keep warning-free.
target_include_directories(testbed_engine SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_compile_definitions(testbed_engine PRIVATE ${BULLET_DEFINITIONS})
target_link_libraries(testbed_engine PUBLIC testbed_scene testbed_controllers testbed_config testbed_common
  PRIVATE ${BULLET_LIBRARIES})
