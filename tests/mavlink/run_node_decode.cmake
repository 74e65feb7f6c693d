# Driver of the MavlinkNodeDecode test (cmake -P): installs node-mavlink into the build folder once,
# writes a stream with our encoder, and lets node-mavlink decode and check it.
#   -DFIXTURE=<mavlink_node_fixture> -DCHECKER=<node_decode_check.cjs> -DNODE_PREFIX=<dir> -DWORK_DIR=<dir>
#   -DXML_FILES=<a.xml|b.xml>   ('|'-separated: a ';' would split the test's command line)
#   [-DFIRMWARE=<driftless>] [-DLAUNCHER=<qemu-aarch64|-L|/>]  (the cross build's emulator, '|'-separated)
foreach(var FIXTURE CHECKER NODE_PREFIX WORK_DIR XML_FILES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_node_decode.cmake: -D${var}=... is required")
  endif()
endforeach()

string(REPLACE "|" ";" XML_FILES "${XML_FILES}")
string(REPLACE "|" ";" LAUNCHER "${LAUNCHER}")

find_program(NODE_EXECUTABLE NAMES node nodejs)
find_program(NPM_EXECUTABLE NAMES npm)
if(NOT NODE_EXECUTABLE OR NOT NPM_EXECUTABLE)
  message(FATAL_ERROR
    "MavlinkNodeDecode needs Node.js and npm to run the independent node-mavlink decoder, and "
    "they were not found on PATH (node: '${NODE_EXECUTABLE}', npm: '${NPM_EXECUTABLE}'). "
    "Install them, e.g. on Debian: sudo apt-get install nodejs npm")
endif()

if(NOT EXISTS ${NODE_PREFIX}/node_modules/node-mavlink/package.json)
  message(STATUS "Installing node-mavlink into ${NODE_PREFIX}")
  file(MAKE_DIRECTORY ${NODE_PREFIX})
  execute_process(
    COMMAND ${NPM_EXECUTABLE} install --prefix ${NODE_PREFIX} --no-audit --no-fund node-mavlink@^2.3.0
    RESULT_VARIABLE npm_result
    OUTPUT_VARIABLE npm_output
    ERROR_VARIABLE npm_output)
  if(NOT npm_result EQUAL 0)
    message(FATAL_ERROR "npm install node-mavlink failed (${npm_result}); it needs the npm registry:\n${npm_output}")
  endif()
endif()

file(MAKE_DIRECTORY ${WORK_DIR})
set(fixture_args ${WORK_DIR})
if(DEFINED FIRMWARE)
  # The firmware's own stream: a short simulated run recorded as a tlog, every frame signed, so that
  # node-mavlink checks our signatures too.
  set(signing_key_hex 6b2f0e91c4d83a57e10f9b26d4c8a3f17e05b9d2c6a1f48e3b70d5c29a8e1f64)
  file(WRITE ${WORK_DIR}/signing.key "${signing_key_hex}\n")
  execute_process(COMMAND ${LAUNCHER} ${FIRMWARE} --scenario lab --uncalibrated --duration 20 --seed 4 --quiet --record ${WORK_DIR}/firmware.tlog
                          --signing-key ${WORK_DIR}/signing.key
                  RESULT_VARIABLE firmware_result OUTPUT_QUIET)
  if(NOT firmware_result EQUAL 0)
    message(FATAL_ERROR "driftless --record failed (${firmware_result})")
  endif()
  list(APPEND fixture_args --from-tlog ${WORK_DIR}/firmware.tlog --signing-key-hex ${signing_key_hex})
endif()
execute_process(COMMAND ${LAUNCHER} ${FIXTURE} ${fixture_args} RESULT_VARIABLE fixture_result)
if(NOT fixture_result EQUAL 0)
  message(FATAL_ERROR "mavlink_node_fixture failed (${fixture_result})")
endif()

execute_process(
  COMMAND ${NODE_EXECUTABLE} ${CHECKER} ${NODE_PREFIX} ${WORK_DIR}/stream.bin ${WORK_DIR}/expected.json ${XML_FILES}
  RESULT_VARIABLE check_result)
if(NOT check_result EQUAL 0)
  message(FATAL_ERROR "node-mavlink did not decode our stream as sent (exit ${check_result})")
endif()
