# The driftless program: the superloop composed with the simulated unit (the default) or, with
# --hal linux / mcp2221, the hardware boards behind fw::Board. Without the hardware backends
# (DRIFTLESS_WITH_HARDWARE=OFF) --hal linux and --hal mcp2221 are refused with what to install.
if(DRIFTLESS_WITH_HARDWARE)
  add_library(driftless_hardware_board STATIC hardware_board.cpp)
  target_link_libraries(driftless_hardware_board
    PUBLIC driftless::hal driftless::unit_config
    PRIVATE driftless::hal_linux driftless::hal_mcp2221 driftless::hal_posix fmt::fmt)
else()
  add_library(driftless_hardware_board STATIC no_hardware_board.cpp)
  target_link_libraries(driftless_hardware_board PUBLIC driftless::hal driftless::unit_config)
endif()
add_library(driftless::hardware_board ALIAS driftless_hardware_board)
target_include_directories(driftless_hardware_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
driftless_target_options(driftless_hardware_board)

add_executable(driftless
  main.cpp command_line.cpp setup_steps.cpp unit.cpp run_steps.cpp run_summary.cpp tlog_recorder.cpp paced_stream.cpp
  fault_option.cpp)
target_link_libraries(driftless PRIVATE
  driftless::firmware_core driftless::sim_board driftless::recording driftless::hardware_board driftless::hal_posix
  driftless::cli CLI11::CLI11 fmt::fmt)
driftless_target_options(driftless)
