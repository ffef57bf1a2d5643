# The `testbed` command line: one file per command (<command>_command.cpp), what they
# share (scene options, run outputs, the run summary, rendering a run), and main.cpp,
# which only wires them. It lives outside engine/ because engine/ never includes render/;
# and it does not link render/: the render module is opened on demand
# (app/render_loader.cpp), so that only rendered runs load OSMesa, LLVM and assimp.
testbed_add_library(app
  assets_option.cpp
  check_command.cpp
  compare_command.cpp
  exit_code.cpp
  export_command.cpp
  install_layout.cpp
  overlay_command.cpp
  progress_bar.cpp
  progress_option.cpp
  render_loader.cpp
  render_run.cpp
  run_command.cpp
  run_directory.cpp
  run_outputs.cpp
  run_summary.cpp
  scene_options.cpp
  schema_command.cpp
  sweep_command.cpp
  timed_run.cpp)
target_link_libraries(testbed_app PUBLIC testbed_engine testbed_config testbed_sweep PRIVATE CLI11::CLI11 ${CMAKE_DL_LIBS})
target_compile_definitions(testbed_app PRIVATE
  TESTBED_RENDER_LIBRARY="$<TARGET_SONAME_FILE_NAME:testbed_render>")
add_executable(testbed main.cpp)
target_link_libraries(testbed PRIVATE testbed_app testbed_outputs CLI11::CLI11 testbed_warnings)
# --version says the project's version (project() in the top CMakeLists.txt).
target_compile_definitions(testbed PRIVATE TESTBED_VERSION="${PROJECT_VERSION}")
# The module is not linked, but a `testbed` without it cannot render: build it too.
add_dependencies(testbed testbed_render)
set_target_properties(testbed PROPERTIES
  # The README's commands call ./build/testbed; its libraries are in build/lib.
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  BUILD_RPATH "$ORIGIN/lib"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS testbed RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# assets/ beside the build tree's executable, as share/testbed/assets is beside the
# installed one (app/install_layout.h).
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${CMAKE_BINARY_DIR}/assets SYMBOLIC)
