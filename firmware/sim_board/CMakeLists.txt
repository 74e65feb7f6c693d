# The simulated unit composed as a board for the superloop, its truth.csv writer and the truth in
# the estimator's coordinates (filter_bias_truth.hpp, for the bench and truth.csv): the only code
# outside sim_hal/ that the firmware program, the bench, the tests and the benchmarks share to see
# the simulation.
add_library(driftless_sim_board STATIC src/sim_board.cpp src/filter_bias_truth.cpp)
add_library(driftless::sim_board ALIAS driftless_sim_board)
target_include_directories(driftless_sim_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_sim_board PUBLIC driftless::firmware_core driftless::sim_hal)
driftless_target_options(driftless_sim_board)
# The simulation's configuration checks throw through the board it composes; on the
# microcontroller, where exceptions are off elsewhere, they are on here as in sim_hal.
if(DRIFTLESS_MCU)
  target_compile_options(driftless_sim_board PRIVATE -fexceptions)
endif()
# truth.csv is a file: a host has one, the microcontroller's simulated-unit image does not.
if(NOT DRIFTLESS_MCU)
  target_sources(driftless_sim_board PRIVATE src/truth_recorder.cpp)
  target_link_libraries(driftless_sim_board PUBLIC driftless::recording)
endif()
