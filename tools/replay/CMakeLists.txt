# driftless-replay: the firmware's estimator run offline on a recording of the raw samples.
add_executable(driftless-replay src/main.cpp src/replay_run.cpp src/replay_inputs.cpp)
target_link_libraries(driftless-replay PRIVATE driftless::runfiles driftless::unit_config driftless::estimator driftless::cli fmt::fmt)
driftless_target_options(driftless-replay)
