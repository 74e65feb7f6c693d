# driftless-calibrate: the procedure's segmentation, the fit and its uncertainties, on recordings
# simulated in the test (and, when the firmware and its calibration-rig scenario are built, on the
# simulated unit end to end). All test names start with Calibrate.
driftless_add_gtest(calibrate_tests
  SOURCES
    procedure_simulator.cpp
    calibration_fit_test.cpp
    procedure_rejection_test.cpp
  LIBS driftless::calibration_fit driftless::sim_hal
  LABELS calibrate)
target_sources(calibrate_tests PRIVATE program_test.cpp)
target_compile_definitions(calibrate_tests PRIVATE DRIFTLESS_CALIBRATE_EXE="$<TARGET_FILE:driftless-calibrate>")
add_dependencies(calibrate_tests driftless-calibrate)
# GCC 12 reports a false -Wrestrict inside libstdc++ on "literal" + std::string chains, which the
# command lines of these tests are built from (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(calibrate_tests PRIVATE -Wno-restrict)
endif()
# End to end: the firmware records its simulated calibration rig, the fit is scored against the
# simulator's truth.
target_sources(calibrate_tests PRIVATE calibration_rig_test.cpp)
target_link_libraries(calibrate_tests PRIVATE driftless::sim_board)
target_compile_definitions(calibrate_tests PRIVATE DRIFTLESS_FIRMWARE_EXE="$<TARGET_FILE:driftless>")
add_dependencies(calibrate_tests driftless)
