# The unit's configuration file, shared with the laptop tools (replay reads the same file).
add_library(driftless_unit_config STATIC src/config_file.cpp src/calibration_file.cpp)
add_library(driftless::unit_config ALIAS driftless_unit_config)
target_include_directories(driftless_unit_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_unit_config PUBLIC driftless::estimator PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
driftless_target_options(driftless_unit_config)

# The superloop and everything it composes, written only against hal/ interfaces.
add_library(driftless_firmware_core STATIC
  src/command_handler.cpp src/device_settings.cpp src/sample_pairer.cpp src/stream_publisher.cpp
  src/superloop.cpp src/tx_queue.cpp)
add_library(driftless::firmware_core ALIAS driftless_firmware_core)
target_include_directories(driftless_firmware_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_firmware_core
  PUBLIC driftless::unit_config driftless::drivers driftless::estimator driftless::mavlink driftless::hal
  PRIVATE fmt::fmt)
driftless_target_options(driftless_firmware_core)

# The program. Its app/ folder composes the boards: the simulated unit (the only code outside
# sim_hal/ allowed to see the simulation), and the hardware backends when they are built.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
add_executable(driftless app/main.cpp app/sim_board.cpp app/tlog_recorder.cpp app/paced_stream.cpp app/run_summary.cpp)
target_link_libraries(driftless PRIVATE driftless::firmware_core driftless::sim_hal driftless::hal_posix driftless::csv
                      CLI11::CLI11 fmt::fmt)
if(TARGET driftless_hardware_board)
  target_compile_definitions(driftless PRIVATE DRIFTLESS_HAVE_HARDWARE=1)
  target_link_libraries(driftless PRIVATE driftless_hardware_board)
endif()
driftless_target_options(driftless)
