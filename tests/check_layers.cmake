# The layers, enforced: each source folder may include only the project headers of the
# layers below it (and its own), and render/ no plant or motion header (it reads snapshots).
#   common, config, math  <-  controllers  <-  engine  <-  outputs, render  <-  app
# (the engine uses common/output_names.h: a scene's name names its output directory)
#                                                        outputs  <-  sweep  <-  app
# (common, config and math are independent bottom layers; outputs and render are siblings;
# sweep runs scenes and writes tables and figures, above outputs.)
# app reaches render only through render/render_module.h, the boundary it dlopen()s, so
# commands that draw nothing never load OpenGL. Tests may include
# what the layer they test may, plus tests/; bench/ and tools/ anything. Run with
# cmake -DROOT=<repository> -P check_layers.cmake; it lists every forbidden #include.
cmake_minimum_required(VERSION 3.25)
set(allowed_common common)
set(allowed_config config)
set(allowed_math math)
set(allowed_controllers controllers math config)
set(allowed_engine engine controllers math config common)
set(allowed_outputs outputs engine controllers math config common)
set(allowed_render render engine controllers math config common)
set(allowed_sweep sweep outputs engine controllers math config common)
set(allowed_app app sweep outputs render engine controllers math config common)
set(only_render_app "render/render_module.h")
set(forbidden_render "engine/(dynamic_plant|kinematic_plant|plant|obstacle_motion|collision_world|bullet_shapes)\\.h")

set(problems "")
foreach(layer common config math controllers engine outputs render sweep app)
  foreach(tree "${layer}" "tests/${layer}")
    file(GLOB_RECURSE sources "${ROOT}/${tree}/*.h" "${ROOT}/${tree}/*.cpp")
    set(allowed ${allowed_${layer}})
    if(tree MATCHES "^tests/")
      list(APPEND allowed tests)
    endif()
    foreach(source ${sources})
      file(STRINGS "${source}" includes REGEX "^#include \"[^\"]+\"")
      file(RELATIVE_PATH rel "${ROOT}" "${source}")
      foreach(line ${includes})
        string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
        string(REGEX MATCH "^[^/]+" top "${header}")
        if(NOT top IN_LIST allowed)
          string(APPEND problems "  ${rel}: #include \"${header}\" (${layer} may include: ${allowed})\n")
        elseif(DEFINED forbidden_${layer} AND header MATCHES "${forbidden_${layer}}")
          string(APPEND problems "  ${rel}: #include \"${header}\" (${layer} reads snapshots, not plants or motions)\n")
        elseif(top STREQUAL "render" AND DEFINED only_render_${layer} AND NOT tree MATCHES "^tests/"
               AND NOT header STREQUAL "${only_render_${layer}}")
          string(APPEND problems "  ${rel}: #include \"${header}\" (${layer} loads render at run time: only ${only_render_${layer}})\n")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(problems)
  message(FATAL_ERROR "includes that cross the layers:\n${problems}")
endif()
message(STATUS "every #include respects the layers")
