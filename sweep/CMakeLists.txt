# Sweeps and Monte-Carlo studies: the sweep file, its runs' scenes (a pure function of
# the file and the run index), the parallel and sharded runner, results.csv, the summary
# and its figures, and the merge of shards.
testbed_add_library(sweep
  random_value.cpp
  sweep_definition.cpp
  sweep_loader.cpp
  sweep_settings.cpp
  sweep_manifest.cpp
  results_table.cpp
  results_check.cpp
  sweep_runner.cpp
  sweep_summary.cpp
  summary_files.cpp
  sweep_plots.cpp
  sweep_merge.cpp)
target_link_libraries(testbed_sweep PUBLIC testbed_outputs testbed_engine testbed_common
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(testbed_sweep PRIVATE TESTBED_VERSION="${PROJECT_VERSION}")
