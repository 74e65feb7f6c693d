# driftless-replay: the firmware's estimator run offline on a recording of the raw samples.
add_executable(driftless-replay src/main.cpp src/replay_run.cpp src/replay_inputs.cpp)
target_link_libraries(driftless-replay PRIVATE driftless::runfiles driftless::unit_config driftless::firmware_core driftless::estimator driftless::cli fmt::fmt)
driftless_target_options(driftless-replay)

# driftless-pair-recording: a two-sensor replay made from a recording of one real IMU lying still.
add_library(driftless_pair_recording STATIC src/pair_recording.cpp)
add_library(driftless::pair_recording ALIAS driftless_pair_recording)
target_include_directories(driftless_pair_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(driftless_pair_recording PUBLIC driftless::recording driftless::estimator PRIVATE driftless::csv)
driftless_target_options(driftless_pair_recording)
add_executable(driftless-pair-recording src/pair_recording_main.cpp)
target_link_libraries(driftless-pair-recording PRIVATE driftless::pair_recording driftless::runfiles driftless::unit_config driftless::cli fmt::fmt)
driftless_target_options(driftless-pair-recording)
