# Rendering: the only part of the project that includes GL. OSMesa alone (pkg-config osmesa):
# linking libGL or libOpenGL as well silently gives blank buffers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

testbed_add_library(render
  gl_context.cpp
  mesh.cpp
  mesh_library.cpp
  image.cpp
  world_snapshot.cpp
  renderer.cpp
  video_encoder.cpp
  run_recorder.cpp
  text_overlay.cpp
  render_module.cpp)
target_link_libraries(testbed_render PUBLIC testbed_engine testbed_common PRIVATE PkgConfig::OSMESA assimp::assimp PNG::PNG Freetype::Freetype)
