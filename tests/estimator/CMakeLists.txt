driftless_add_gtest(estimator_tests
  SOURCES geometry_test.cpp schedule_test.cpp config_test.cpp bias_filter_test.cpp estimator_test.cpp calibration_test.cpp
    temperature_coefficient_test.cpp landing_angle_test.cpp config_bounds_test.cpp step_detector_test.cpp
    noise_tuner_test.cpp ud_factor_test.cpp
  LIBS driftless::estimator
  LABELS estimator)
# Counting allocations replaces the global operator new, so it gets a binary of its own.
driftless_add_gtest(estimator_allocation_tests
  SOURCES allocation_test.cpp
  LIBS driftless::estimator
  LABELS estimator)
