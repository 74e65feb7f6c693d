# driftless-bench: accuracy of the estimator against the simulator's truth, the oracle limit and
# the baselines. The one tools/ program allowed to see the simulation (it scores against truth).
find_package(Threads REQUIRED)
add_executable(driftless-bench
  src/main.cpp src/bench_run.cpp src/calibration_runs.cpp src/error_bins.cpp src/bench_summary.cpp src/bench_report.cpp src/world_variants.cpp)
target_link_libraries(driftless-bench PRIVATE driftless::firmware_core driftless::sim_hal driftless::allan driftless::calibration_fit
                      CLI11::CLI11 fmt::fmt Threads::Threads)
driftless_target_options(driftless-bench)
