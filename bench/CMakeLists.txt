# Google Benchmark targets (Release builds only make sense here).

# --- the SDRE problems the Riccati benchmarks solve (recorded from the product's runner) --
# SLICOT is optional: without it (or without LAPACK/BLAS) only our solver is measured.
find_library(SLICOT_LIBRARY slicot)
find_package(LAPACK QUIET)

add_library(testbed_bench_problems STATIC sdre_problems.cpp)
target_link_libraries(testbed_bench_problems PUBLIC testbed_engine PRIVATE testbed_warnings)
target_compile_definitions(testbed_bench_problems PRIVATE
  TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(SLICOT_LIBRARY AND LAPACK_FOUND)
  message(STATUS "riccati_bench: comparing against SLICOT SB02MD (${SLICOT_LIBRARY})")
  target_compile_definitions(testbed_bench_problems PUBLIC TESTBED_HAVE_SLICOT=1)
  # SLICOT is Fortran: gfortran's runtime is needed when linking from C++.
  find_library(GFORTRAN_LIBRARY NAMES gfortran libgfortran.so.5)
  target_link_libraries(testbed_bench_problems PUBLIC ${SLICOT_LIBRARY} ${LAPACK_LIBRARIES})
  if(GFORTRAN_LIBRARY)
    target_link_libraries(testbed_bench_problems PUBLIC ${GFORTRAN_LIBRARY})
  endif()
else()
  message(STATUS "riccati_bench: SLICOT or LAPACK not found, SB02MD comparison disabled")
endif()

# --- riccati_bench: the CARE solver (warm and cold paths) against SLICOT SB02MD -------
add_executable(riccati_bench riccati_bench.cpp)
target_link_libraries(riccati_bench PRIVATE testbed_bench_problems testbed_math
  benchmark::benchmark testbed_warnings)

# --- care_ab: two builds of the solver in one process (tools/care_ab.sh) ----------------
# The builds themselves are shared libraries that the script compiles from two source
# trees with care_ab_adapter.cpp; they are not targets of this tree.
add_executable(care_ab care_ab.cpp)
target_link_libraries(care_ab PRIVATE testbed_bench_problems ${CMAKE_DL_LIBS} testbed_warnings)

# --- scene_bench: whole scenes on both plants ---------------------------------------------
add_executable(scene_bench scene_bench.cpp)
target_link_libraries(scene_bench PRIVATE testbed_engine benchmark::benchmark testbed_warnings)
target_compile_definitions(scene_bench PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# --- render_bench: frames per second of render/ (OSMesa), with and without encoding ------
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE testbed_render benchmark::benchmark testbed_warnings)
target_compile_definitions(render_bench PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# --- scale_bench: load and run time against the number of obstacles -----------------------
add_executable(scale_bench scale_bench.cpp)
target_link_libraries(scale_bench PRIVATE testbed_engine testbed_warnings)

# --- sweep_bench: the sweep runner's per-run overhead, thread scaling and memory ----------
add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE testbed_sweep testbed_warnings)
target_compile_definitions(sweep_bench PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# --- cbf_bench: the CBF safety filter per control step on a recorded 5-obstacle run ------
add_executable(cbf_bench cbf_bench.cpp)
target_link_libraries(cbf_bench PRIVATE testbed_engine testbed_warnings)

# --- qp_bench: the safety filter's dense QP solver on filter-shaped problems -------------
add_executable(qp_bench qp_bench.cpp)
target_link_libraries(qp_bench PRIVATE testbed_math testbed_warnings)

# --- plugin_bench: the plug-in crossing, the example plug-in against the same law in-tree --
add_executable(plugin_bench plugin_bench.cpp)
target_link_libraries(plugin_bench PRIVATE testbed_engine testbed_warnings)
if(TARGET testbed_example_pure_pursuit)  # built with the tests
  target_compile_definitions(plugin_bench PRIVATE TESTBED_EXAMPLE_PLUGIN="$<TARGET_FILE:testbed_example_pure_pursuit>")
  add_dependencies(plugin_bench testbed_example_pure_pursuit)
endif()
