# Hardware backends. Host unit tests (label `hardware`) need no kernel; the `kernel` test boots a
# Debian kernel under qemu and runs the backend test binaries against real i2c-stub, gpio-sim and
# uhid devices (see qemu/run_kernel_test.sh).

# The MCP2221A model behind both the host tests and the uhid emulator.
add_library(driftless_mcp2221_model STATIC emulator/mcp2221_chip_model.cpp)
target_include_directories(driftless_mcp2221_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/emulator)
target_link_libraries(driftless_mcp2221_model PUBLIC driftless::hal_mcp2221 driftless::hal)
driftless_target_options(driftless_mcp2221_model)

add_executable(driftless-mcp2221-emulator emulator/uhid_mcp2221_emulator.cpp)
target_link_libraries(driftless-mcp2221-emulator PRIVATE driftless_mcp2221_model driftless::sim_hal)
driftless_target_options(driftless-mcp2221-emulator)
set_target_properties(driftless-mcp2221-emulator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

driftless_add_gtest(hardware_tests
  SOURCES
    i2c_dev_test.cpp
    adapter_lookup_test.cpp
    sysfs_pwm_test.cpp
    gpio_timestamp_test.cpp
    mcp2221_protocol_test.cpp
    mcp2221_bus_test.cpp
    hardware_board_test.cpp
    bridge_session_test.cpp
  LIBS driftless::hal_linux driftless::hal_mcp2221 driftless_mcp2221_model driftless::sim_hal driftless::drivers
       driftless_hardware_board driftless::firmware_core driftless::hal_posix
  LABELS hardware)

# Run only inside the qemu guest: they need the kernel's i2c-stub, gpio-sim and uhid devices.
add_executable(hardware_kernel_tests kernel/i2c_stub_test.cpp kernel/gpio_sim_test.cpp kernel/mcp2221_uhid_test.cpp)
target_link_libraries(hardware_kernel_tests PRIVATE driftless::hal_linux driftless::hal_mcp2221 driftless::drivers
                      driftless_hardware_board driftless::unit_config GTest::gtest GTest::gtest_main)
driftless_target_options(hardware_kernel_tests)
set_target_properties(hardware_kernel_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

find_program(DRIFTLESS_BASH bash)
if(DRIFTLESS_BASH)
  add_test(NAME HardwareKernelQemu
           COMMAND ${DRIFTLESS_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/qemu/run_kernel_test.sh
                   --work ${CMAKE_BINARY_DIR}/kernel-test
                   --tests $<TARGET_FILE:hardware_kernel_tests>
                   --emulator $<TARGET_FILE:driftless-mcp2221-emulator>
                   --firmware $<TARGET_FILE:driftless>)
  set_tests_properties(HardwareKernelQemu PROPERTIES LABELS kernel SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL ON)
endif()
