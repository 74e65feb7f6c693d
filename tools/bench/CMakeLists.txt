# driftless-bench: accuracy of the estimator against the simulator's truth, the oracle limit and
# the baselines. The one tools/ program allowed to see the simulation (it scores against truth).
# Its runs are a library of their own so tests can drive them.
find_package(Threads REQUIRED)
add_library(driftless_bench_runs STATIC
  src/bench_run.cpp src/calibration_runs.cpp src/error_bins.cpp src/bench_summary.cpp src/bench_report.cpp
  src/world_variants.cpp src/truth_history.cpp src/oracle_fitted.cpp src/link_errors.cpp src/fault_campaign.cpp)
target_include_directories(driftless_bench_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(driftless_bench_runs PUBLIC driftless::firmware_core driftless::sim_board driftless::allan
                      driftless::calibration_fit driftless::runfiles PRIVATE fmt::fmt)
driftless_target_options(driftless_bench_runs)

add_executable(driftless-bench src/main.cpp)
target_link_libraries(driftless-bench PRIVATE driftless_bench_runs driftless::cli fmt::fmt Threads::Threads)
driftless_target_options(driftless-bench)
