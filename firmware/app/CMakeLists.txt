# The real boards behind fw::Board for the `driftless` executable: --hal linux and --hal mcp2221.
add_library(driftless_hardware_board STATIC hardware_board.cpp)
add_library(driftless::hardware_board ALIAS driftless_hardware_board)
target_include_directories(driftless_hardware_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(driftless_hardware_board
  PUBLIC driftless::hal driftless::unit_config
  PRIVATE driftless::hal_linux driftless::hal_mcp2221 driftless::hal_posix fmt::fmt)
driftless_target_options(driftless_hardware_board)
