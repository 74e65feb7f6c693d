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

# systemd's notify and watchdog protocol (sd_notify): required where the board's service runs, used
# when present elsewhere. Found by header and library, not pkg-config.
find_path(SYSTEMD_INCLUDE_DIR systemd/sd-daemon.h)
find_library(SYSTEMD_LIBRARY systemd)
if(DRIFTLESS_WITH_HARDWARE AND (NOT SYSTEMD_INCLUDE_DIR OR NOT SYSTEMD_LIBRARY))
  message(FATAL_ERROR "libsystemd (the board service's watchdog) was not found: install libsystemd-dev "
                      "(cmake/debian-packages.txt), or configure with -DDRIFTLESS_WITH_HARDWARE=OFF")
endif()
if(SYSTEMD_INCLUDE_DIR AND SYSTEMD_LIBRARY)
  set(service_notify_source service_notify_systemd.cpp)
else()
  set(service_notify_source service_notify_absent.cpp)
endif()

# The program's supervision parts (loop deadline, start record), a library so tests drive them.
add_library(driftless_app_supervision STATIC loop_deadline.cpp unit_state.cpp)
target_include_directories(driftless_app_supervision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(driftless_app_supervision PUBLIC Threads::Threads)
driftless_target_options(driftless_app_supervision)

# The simulated unit's faults as a user writes them (--fault, [[fault]]), a library so tests read them.
add_library(driftless_app_faults STATIC fault_option.cpp fault_table.cpp)
target_include_directories(driftless_app_faults PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(driftless_app_faults PUBLIC driftless::sim_hal driftless::unit_config PRIVATE tomlplusplus::tomlplusplus)
driftless_target_options(driftless_app_faults)

add_executable(driftless
  main.cpp command_line.cpp setup_steps.cpp unit.cpp run_steps.cpp run_summary.cpp tlog_recorder.cpp paced_stream.cpp
  ${service_notify_source})
if(SYSTEMD_INCLUDE_DIR AND SYSTEMD_LIBRARY)
  target_include_directories(driftless PRIVATE ${SYSTEMD_INCLUDE_DIR})
  target_link_libraries(driftless PRIVATE ${SYSTEMD_LIBRARY})
endif()
target_link_libraries(driftless PRIVATE driftless_app_supervision driftless_app_faults)
target_link_libraries(driftless PRIVATE
  driftless::firmware_core driftless::sim_board driftless::recording driftless::hardware_board driftless::hal_posix
  driftless::cli CLI11::CLI11 fmt::fmt)
driftless_target_options(driftless)
