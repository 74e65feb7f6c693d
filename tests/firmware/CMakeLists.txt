driftless_add_gtest(firmware_config_tests
  SOURCES config_file_test.cpp calibration_file_test.cpp calibration_page_test.cpp
  LIBS driftless::unit_config
  LABELS firmware)
target_compile_definitions(firmware_config_tests PRIVATE
  DRIFTLESS_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/firmware/config/driftless.toml")

driftless_add_gtest(firmware_loop_tests
  SOURCES superloop_test.cpp sample_clock_test.cpp sample_pairer_test.cpp commands_test.cpp float_rounding_test.cpp link_report_test.cpp
    servo_fault_test.cpp filter_bias_truth_test.cpp field_fault_test.cpp data_ready_edges_test.cpp
  LIBS driftless::firmware_core driftless::sim_board driftless::unit_config
  LABELS firmware)

driftless_add_gtest(firmware_end_to_end_tests
  SOURCES end_to_end_test.cpp
  LIBS driftless::recording driftless::unit_config
  LABELS firmware)
target_compile_definitions(firmware_end_to_end_tests PRIVATE DRIFTLESS_EXE="$<TARGET_FILE:driftless>")
add_dependencies(firmware_end_to_end_tests driftless)

# Counting allocations replaces the global operator new: a binary of its own.
driftless_add_gtest(firmware_loop_allocation_tests
  SOURCES loop_allocation_test.cpp
  LIBS driftless::firmware_core driftless::sim_board
  LABELS firmware)

driftless_add_gtest(firmware_fault_tests
  SOURCES fault_table_test.cpp
  LIBS driftless_app_faults driftless::unit_config
  LABELS firmware)
