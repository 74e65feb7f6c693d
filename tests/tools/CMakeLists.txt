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
    recv_live_feed_test.cpp
    help_examples_test.cpp
    signing_test.cpp
    power_cut_test.cpp
    watchdog_test.cpp
    pair_recording_test.cpp
    calibration_page_tool_test.cpp
  # recv's status line, live feed and --serve address are parts of the program, tested as such.
  LIBS driftless::runfiles driftless::pair_recording driftless::hal_posix driftless::unit_config driftless::recv_parts driftless_app_supervision
  LABELS tools)
target_include_directories(tools_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(DRIFTLESS_LIVE_VIEW)
  # --serve end to end, read with cpp-httplib's client.
  target_sources(tools_tests PRIVATE recv_serve_test.cpp)
  target_link_libraries(tools_tests PRIVATE PkgConfig::cpp_httplib)
endif()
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
  DRIFTLESS_PAIR_RECORDING_EXE="$<TARGET_FILE:driftless-pair-recording>"
  DRIFTLESS_CALIBRATION_PAGE_EXE="$<TARGET_FILE:driftless-calibration-page>"
  DRIFTLESS_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(tools_tests driftless-recv driftless-replay driftless-report driftless driftless-allan driftless-calibrate
                 driftless-bench driftless-pair-recording driftless-calibration-page)

# The live page in a real browser: Debian's Chromium driven by playwright-core, against
# driftless-recv --serve reading a running simulated unit. Not under a cross build's emulator:
# the browser runs on the build machine.
if(DRIFTLESS_LIVE_VIEW AND NOT driftless_test_launcher_words)
  add_test(NAME ToolsLiveViewInChromium
    COMMAND ${CMAKE_COMMAND}
            -DFIRMWARE=$<TARGET_FILE:driftless>
            -DRECV=$<TARGET_FILE:driftless-recv>
            -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/live_view/live_view_check.cjs
            -DPACKAGE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/live_view
            -DNODE_PREFIX=${CMAKE_BINARY_DIR}/node-playwright
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/live_view
            -P ${CMAKE_CURRENT_SOURCE_DIR}/live_view/run_live_view.cmake)
  set_tests_properties(ToolsLiveViewInChromium PROPERTIES LABELS "tools;browser" TIMEOUT 300)
endif()
