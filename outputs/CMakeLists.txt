# What runs leave on disk: metrics.json, trajectory.csv, plots (gnuplot), comparison.json,
# the expectations of `check`, all written through one output stage.
testbed_add_library(outputs
  metrics_json.cpp
  number_text.cpp
  law_value_text.cpp
  trajectory_csv.cpp
  plot_data.cpp
  run_directory_reader.cpp
  gnuplot_figures.cpp
  run_plots.cpp
  plant_comparison.cpp
  expectations.cpp
  output_mark.cpp
  output_directory.cpp
  output_stage.cpp)
target_link_libraries(testbed_outputs PUBLIC testbed_engine testbed_common nlohmann_json::nlohmann_json)
