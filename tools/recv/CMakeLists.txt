# driftless-recv: watch and record the unit's MAVLink stream (serial port, pseudo-terminal or file).
add_executable(driftless-recv
  src/main.cpp
  src/port_receiver.cpp
  src/run_recorder.cpp
  src/status_line.cpp
  src/receive_summary.cpp)
target_link_libraries(driftless-recv PRIVATE driftless::runfiles driftless::hal_posix driftless::cli)
driftless_target_options(driftless-recv)
