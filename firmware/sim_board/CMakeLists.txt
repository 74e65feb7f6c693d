# The simulated unit composed as a board for the superloop, its truth.csv writer and the truth in
# the estimator's coordinates (filter_bias_truth.hpp, for the bench and truth.csv): the only code
# outside sim_hal/ that the firmware program, the bench, the tests and the benchmarks share to see
# the simulation.
add_library(driftless_sim_board STATIC src/sim_board.cpp src/truth_recorder.cpp src/filter_bias_truth.cpp)
add_library(driftless::sim_board ALIAS driftless_sim_board)
target_include_directories(driftless_sim_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_sim_board PUBLIC driftless::firmware_core driftless::sim_hal driftless::recording)
driftless_target_options(driftless_sim_board)
