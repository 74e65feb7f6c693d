# driftless-calibrate: the least-squares fit of the calibration parameters (scale/misalignment,
# gyro g-sensitivity, servo end-point rotations) from recordings of the calibration procedure.
add_library(driftless_calibration_fit STATIC
  src/procedure.cpp
  src/recording.cpp
  src/settled_windows.cpp
  src/procedure_data.cpp
  src/bias_knots.cpp
  src/fit_common.cpp
  src/accel_fit.cpp
  src/gyro_fit.cpp
  src/calibration_fit.cpp
  src/fit_summary.cpp)
add_library(driftless::calibration_fit ALIAS driftless_calibration_fit)
target_include_directories(driftless_calibration_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_calibration_fit PUBLIC driftless::runfiles driftless::unit_config driftless::estimator)
driftless_target_options(driftless_calibration_fit)

add_executable(driftless-calibrate src/main.cpp)
target_link_libraries(driftless-calibrate PRIVATE driftless::calibration_fit driftless::cli)
target_compile_definitions(driftless-calibrate PRIVATE DRIFTLESS_CALIBRATE_VERSION="${PROJECT_VERSION}")
driftless_target_options(driftless-calibrate)

# driftless-calibration-page: a calibration file as the board image's flash page.
add_executable(driftless-calibration-page src/calibration_page_main.cpp)
target_link_libraries(driftless-calibration-page PRIVATE driftless::unit_config driftless::cli)
driftless_target_options(driftless-calibration-page)
