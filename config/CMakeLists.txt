# Configuration: the scene document (nodes with their places), the schema machinery that
# reads, writes, checks and documents configuration structs, enum name tables, and the
# render configuration shared by the engine and render/. Below every other layer.
testbed_add_library(config
  codec.cpp
  config_issue.cpp
  key_path.cpp
  node.cpp
  overrides.cpp
  range.cpp
  render_output_config.cpp
  view_region_config.cpp
  scalars.cpp
  scene_error.cpp
  schema.cpp
  schema_docs.cpp
  yaml_document.cpp
  yaml_tree_builder.cpp
  yaml_writer.cpp)
target_link_libraries(testbed_config PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
