# The layers, enforced: each source folder may include only the project headers of its own
# layer and of the layers below it, and render/ no plant or motion header (it reads
# snapshots). The one list of who stands on whom (each layer names the layers it stands
# on directly; what they stand on follows):
set(layers
  "common:"
  "config:"
  "math:"
  "plugin:"                          # the plug-in C interface: no project header
  "controllers: math config common plugin"  # common: loading a plug-in (shared_library.h)
  "scene: controllers common"        # a scene's name names its output directory (common/output_names.h)
  "engine: scene"
  "outputs: engine"
  "render: engine"                   # a sibling of outputs
  "sweep: outputs"                   # runs scenes, writes tables and figures
  "app: sweep render"
  "python: app")                     # the Python module: the commands' run directory, sweeps
# app reaches render only through render/render_module.h, the boundary it dlopen()s, so
# commands that draw nothing never load OpenGL. Tests may include what the layer they
# test may, plus tests/; bench/ and tools/ anything. Run with
# cmake -DROOT=<repository> -P check_layers.cmake; it lists every forbidden #include.
cmake_minimum_required(VERSION 3.25)
set(order "")
foreach(entry ${layers})
  string(REGEX MATCH "^[a-z]+" layer "${entry}")
  string(REGEX REPLACE "^[a-z]+:[ ]*" "" below "${entry}")
  separate_arguments(below)
  set(allowed_${layer} ${layer})
  foreach(b ${below})  # every layer below is listed before it, so its closure is known
    if(NOT DEFINED allowed_${b})
      message(FATAL_ERROR "check_layers: '${layer}' stands on '${b}', which is not listed before it")
    endif()
    list(APPEND allowed_${layer} ${allowed_${b}})
  endforeach()
  list(REMOVE_DUPLICATES allowed_${layer})
  list(APPEND order ${layer})
endforeach()
set(only_render_app "render/render_module.h")
set(forbidden_render "engine/(dynamic_plant|kinematic_plant|plant|obstacle_motion|collision_world|bullet_shapes)\\.h")

set(problems "")
foreach(layer ${order})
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
