# The laptop tools driftless-recv, driftless-replay, driftless-report and their run-file library.
# All test names start with Tools.
driftless_add_gtest(tools_tests
  SOURCES
    runfiles_test.cpp
    recv_test.cpp
    replay_test.cpp
    report_test.cpp
    command_line_test.cpp
    firmware_link_test.cpp
    fault_option_test.cpp
    recv_status_line_test.cpp
    # recv's status line is a part of the program, tested as such.
    ${PROJECT_SOURCE_DIR}/tools/recv/src/status_line.cpp
  LIBS driftless::runfiles driftless::hal_posix driftless::unit_config
  LABELS tools)
target_include_directories(tools_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tools/recv/src)
# GCC 12 reports a false -Wrestrict inside libstdc++ on "literal" + std::string chains, which the
# command lines of these tests are built from (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(tools_tests PRIVATE -Wno-restrict)
endif()
target_compile_definitions(tools_tests PRIVATE
  DRIFTLESS_RECV_EXE="$<TARGET_FILE:driftless-recv>"
  DRIFTLESS_REPLAY_EXE="$<TARGET_FILE:driftless-replay>"
  DRIFTLESS_REPORT_EXE="$<TARGET_FILE:driftless-report>"
  DRIFTLESS_FIRMWARE_EXE="$<TARGET_FILE:driftless>"  # replay must reproduce the firmware bit for bit
  DRIFTLESS_ALLAN_EXE="$<TARGET_FILE:driftless-allan>"
  DRIFTLESS_CALIBRATE_EXE="$<TARGET_FILE:driftless-calibrate>"
  DRIFTLESS_BENCH_EXE="$<TARGET_FILE:driftless-bench>"
  DRIFTLESS_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(tools_tests driftless-recv driftless-replay driftless-report driftless driftless-allan driftless-calibrate
                 driftless-bench)
