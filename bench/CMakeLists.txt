# Google Benchmark targets (Release builds only make sense here).

# --- riccati_bench: the CARE solver (warm and cold paths) against SLICOT SB02MD -------
# SLICOT is optional: without it (or without LAPACK/BLAS) only our solver is measured.
find_library(SLICOT_LIBRARY slicot)
find_package(LAPACK QUIET)

add_executable(riccati_bench riccati_bench.cpp)
target_link_libraries(riccati_bench PRIVATE testbed_controllers testbed_math
  benchmark::benchmark)
if(SLICOT_LIBRARY AND LAPACK_FOUND)
  message(STATUS "riccati_bench: comparing against SLICOT SB02MD (${SLICOT_LIBRARY})")
  target_compile_definitions(riccati_bench PRIVATE TESTBED_HAVE_SLICOT=1)
  # SLICOT is Fortran: gfortran's runtime is needed when linking from C++.
  find_library(GFORTRAN_LIBRARY NAMES gfortran libgfortran.so.5)
  target_link_libraries(riccati_bench PRIVATE ${SLICOT_LIBRARY} ${LAPACK_LIBRARIES})
  if(GFORTRAN_LIBRARY)
    target_link_libraries(riccati_bench PRIVATE ${GFORTRAN_LIBRARY})
  endif()
else()
  message(STATUS "riccati_bench: SLICOT or LAPACK not found, SB02MD comparison disabled")
endif()

# --- scene_bench: added by engine work ------------------------------------------------
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scene_bench.cpp)
  add_executable(scene_bench scene_bench.cpp)
  target_link_libraries(scene_bench PRIVATE testbed_engine benchmark::benchmark)
  target_compile_definitions(scene_bench PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# --- render_bench: frames per second of render/ (OSMesa), with and without encoding ------
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE testbed_render benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
