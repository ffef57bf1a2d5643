# The `testbed` command line. It lives outside engine/ because engine/ never includes
# render/; and it does not link render/: the render module is opened on demand
# (app/render_loader.cpp), so that only rendered runs load OSMesa, LLVM and assimp.
testbed_add_library(app exit_code.cpp install_layout.cpp progress_bar.cpp render_loader.cpp sweep_command.cpp)
target_link_libraries(testbed_app PUBLIC testbed_engine testbed_config testbed_sweep PRIVATE CLI11::CLI11 ${CMAKE_DL_LIBS})
target_compile_definitions(testbed_app PRIVATE
  TESTBED_RENDER_LIBRARY="$<TARGET_SONAME_FILE_NAME:testbed_render>")
add_executable(testbed main.cpp)
target_link_libraries(testbed PRIVATE testbed_app testbed_outputs CLI11::CLI11 testbed_warnings)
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
