# driftless-report: figures (gnuplot) and a summary table from a run folder.
add_executable(driftless-report
  src/main.cpp
  src/run_data.cpp
  src/series.cpp
  src/gyro_series.cpp
  src/coast.cpp
  src/gnuplot_script.cpp
  src/figure_gyro_lowpass.cpp
  src/figure_allan.cpp
  src/figure_bias.cpp
  src/figure_coast.cpp
  src/summary.cpp)
target_link_libraries(driftless-report PRIVATE
  driftless::runfiles driftless::allan driftless::unit_config driftless::estimator driftless::cli fmt::fmt)
driftless_target_options(driftless-report)
