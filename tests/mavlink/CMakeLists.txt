# MAVLink wire protocol and dialect tests. All test names start with Mavlink.
# nettle is the oracle of the project's own SHA-256 (test_sha256.cpp). Found by header and
# library, not pkg-config, so a build whose pkg-config sees nothing still finds it.
find_path(NETTLE_INCLUDE_DIR nettle/sha2.h)
find_library(NETTLE_LIBRARY nettle)
if(NOT NETTLE_INCLUDE_DIR OR NOT NETTLE_LIBRARY)
  message(FATAL_ERROR "nettle (the SHA-256 the tests check the signing hash against) was not found: install nettle-dev "
                      "(cmake/debian-test-packages.txt; for a cross build the board's nettle-dev:ARCH)")
endif()
driftless_add_gtest(mavlink_tests
  SOURCES
    test_sha256.cpp
    test_crc.cpp
    test_codec.cpp
    test_known_frames.cpp
    test_parser.cpp
    test_parser_corruption.cpp
    test_tlog.cpp
    test_link_budget.cpp
    test_signing.cpp
    test_status_text.cpp
  LIBS driftless::mavlink driftless::recording ${NETTLE_LIBRARY}
  LABELS mavlink)
target_include_directories(mavlink_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${NETTLE_INCLUDE_DIR})

# Independent decoder: node-mavlink must read what our encoder writes. npm installs node-mavlink
# into the build folder on the first run and reuses it afterwards.
# The fixture and the firmware start under the cross build's emulator, if any ('|'-separated words).
list(JOIN driftless_test_launcher_words "|" node_test_launcher)
add_executable(mavlink_node_fixture node_fixture_main.cpp)
target_link_libraries(mavlink_node_fixture PRIVATE driftless::mavlink driftless::recording fmt::fmt)
driftless_target_options(mavlink_node_fixture)
set_target_properties(mavlink_node_fixture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

add_test(NAME MavlinkNodeDecode
  COMMAND ${CMAKE_COMMAND}
          -DFIXTURE=$<TARGET_FILE:mavlink_node_fixture>
          -DLAUNCHER=${node_test_launcher}
          -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/node_decode_check.cjs
          -DNODE_PREFIX=${CMAKE_BINARY_DIR}/node
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/node_decode
          -DXML_FILES=${PROJECT_SOURCE_DIR}/docs/mavlink/driftless.xml|${PROJECT_SOURCE_DIR}/docs/mavlink/common_subset.xml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_node_decode.cmake)
set_tests_properties(MavlinkNodeDecode PROPERTIES LABELS "mavlink;node" TIMEOUT 300 RESOURCE_LOCK node_prefix)

# The same independent decoder on the firmware's own stream: every HEARTBEAT and HIGHRES_IMU
# field of a recorded simulated run, and the CRC of every other frame.
add_test(NAME MavlinkNodeDecodesFirmwareStream
  COMMAND ${CMAKE_COMMAND}
          -DFIXTURE=$<TARGET_FILE:mavlink_node_fixture>
          -DLAUNCHER=${node_test_launcher}
          -DFIRMWARE=$<TARGET_FILE:driftless>
          -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/node_decode_check.cjs
          -DNODE_PREFIX=${CMAKE_BINARY_DIR}/node
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/node_decode_firmware
          -DXML_FILES=${PROJECT_SOURCE_DIR}/docs/mavlink/driftless.xml|${PROJECT_SOURCE_DIR}/docs/mavlink/common_subset.xml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_node_decode.cmake)
set_tests_properties(MavlinkNodeDecodesFirmwareStream PROPERTIES LABELS "mavlink;node;firmware" TIMEOUT 300
                     RESOURCE_LOCK node_prefix)

# The generator refuses broken definitions with a message naming the problem.
foreach(case "duplicate_id|already used by FIRST" "oversize_payload|payload is 256 bytes"
             "unknown_type|unknown field type 'uint24_t'" "missing_include|no_such_dialect.xml' not found")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 expected)
  add_test(NAME MavlinkGeneratorRejects_${name}
    COMMAND driftless_mavgen --output ${CMAKE_CURRENT_BINARY_DIR}/rejected_${name}.hpp
            ${CMAKE_CURRENT_SOURCE_DIR}/bad_xml/${name}.xml)
  set_tests_properties(MavlinkGeneratorRejects_${name} PROPERTIES
    WILL_FAIL TRUE LABELS mavlink)
  add_test(NAME MavlinkGeneratorExplains_${name}
    COMMAND driftless_mavgen --output ${CMAKE_CURRENT_BINARY_DIR}/rejected_${name}.hpp
            ${CMAKE_CURRENT_SOURCE_DIR}/bad_xml/${name}.xml)
  set_tests_properties(MavlinkGeneratorExplains_${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${expected}" LABELS mavlink)
endforeach()
