# Allan-deviation analysis (library) and the driftless-allan program.
add_library(driftless_allan STATIC
  src/allan_deviation.cpp
  src/allan_plot.cpp
  src/allan_report.cpp
  src/chi_squared.cpp
  src/noise_readout.cpp
  src/noise_type.cpp
  src/sample_interval.cpp
  src/sensor_kind.cpp)
add_library(driftless::allan ALIAS driftless_allan)
target_include_directories(driftless_allan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_allan PUBLIC driftless::csv)
driftless_target_options(driftless_allan)

add_executable(driftless-allan src/main.cpp)
target_link_libraries(driftless-allan PRIVATE driftless::allan driftless::csv driftless::cli)
driftless_target_options(driftless-allan)
