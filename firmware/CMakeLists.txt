# Everything the unit runs, and what the program needs beside it on a Linux host:
#   mavlink/    the MAVLink 2 wire protocol and dialect (heap-free; the tools read with it too)
#   csv/        CSV tables on a host (--truth; the tools' run folders)
#   recording/  the tlog and run-folder formats and writers (--record, --truth)
#   cli/        the command-line conventions of every program
#   include/, src/  the unit configuration and the firmware core (superloop, streams, commands)
#   sim_board/  the simulated unit composed as a board (program, bench, tests, benchmarks, the
#               microcontroller's simulated-unit image)
#   app/        the driftless program
#   mcu/        the Cortex-M4F images (the microcontroller build only: docs/mcu.md)
add_subdirectory(mavlink)

# The superloop and everything it composes, written only against hal/ interfaces: the same
# library on a host and on the microcontroller, whose estimator computes in float.
add_library(driftless_firmware_core STATIC
  src/calibration_page.cpp src/command_handler.cpp src/data_ready_edges.cpp src/device_settings.cpp src/sample_pairer.cpp src/stream_publisher.cpp
  src/superloop.cpp src/tx_queue.cpp)
add_library(driftless::firmware_core ALIAS driftless_firmware_core)
target_include_directories(driftless_firmware_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_firmware_core PUBLIC driftless::drivers driftless::estimator driftless::mavlink driftless::hal)
if(DRIFTLESS_MCU OR DRIFTLESS_ESTIMATOR_FLOAT)
  target_compile_definitions(driftless_firmware_core PUBLIC DRIFTLESS_ESTIMATOR_FLOAT)
endif()
driftless_target_options(driftless_firmware_core)

if(DRIFTLESS_MCU)
  add_subdirectory(sim_board)
  add_subdirectory(mcu)
  return()
endif()

add_subdirectory(csv)
add_subdirectory(recording)

# The unit's configuration file, shared with the laptop tools (replay reads the same file), and
# the link budget in words for refusing a configuration.
add_library(driftless_unit_config STATIC src/config_file.cpp src/calibration_file.cpp src/signing_key_file.cpp src/link_report.cpp)
add_library(driftless::unit_config ALIAS driftless_unit_config)
target_include_directories(driftless_unit_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_unit_config PUBLIC driftless::firmware_core PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
driftless_target_options(driftless_unit_config)

add_subdirectory(cli)
add_subdirectory(sim_board)
add_subdirectory(app)
