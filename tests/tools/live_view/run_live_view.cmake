# Driver of the ToolsLiveViewInChromium test (cmake -P): installs playwright-core (no browser of
# its own) into the build folder once, then drives Debian's Chromium against driftless-recv --serve.
#   -DFIRMWARE=<driftless> -DRECV=<driftless-recv> -DCHECKER=<live_view_check.cjs> -DPACKAGE_DIR=<dir of package.json>
#   -DNODE_PREFIX=<dir> -DWORK_DIR=<dir>
foreach(var FIRMWARE RECV CHECKER PACKAGE_DIR NODE_PREFIX WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_live_view.cmake: -D${var}=... is required")
  endif()
endforeach()

find_program(NODE_EXECUTABLE NAMES node nodejs)
find_program(NPM_EXECUTABLE NAMES npm)
find_program(CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
if(NOT NODE_EXECUTABLE OR NOT NPM_EXECUTABLE OR NOT CHROMIUM_EXECUTABLE)
  message(FATAL_ERROR
    "The live-view browser test needs Node.js, npm and Chromium (node: '${NODE_EXECUTABLE}', npm: "
    "'${NPM_EXECUTABLE}', chromium: '${CHROMIUM_EXECUTABLE}'); on Debian: sudo apt-get install nodejs npm chromium")
endif()

# Installed again only when the lock file changed.
set(installed_lock "")
if(EXISTS ${NODE_PREFIX}/package-lock.json AND EXISTS ${NODE_PREFIX}/node_modules/playwright-core/package.json)
  file(SHA256 ${NODE_PREFIX}/package-lock.json installed_lock)
endif()
file(SHA256 ${PACKAGE_DIR}/package-lock.json wanted_lock)
if(NOT installed_lock STREQUAL wanted_lock)
  message(STATUS "Installing playwright-core into ${NODE_PREFIX}")
  file(MAKE_DIRECTORY ${NODE_PREFIX})
  file(COPY ${PACKAGE_DIR}/package.json ${PACKAGE_DIR}/package-lock.json DESTINATION ${NODE_PREFIX})
  execute_process(
    COMMAND ${NPM_EXECUTABLE} ci --prefix ${NODE_PREFIX} --no-audit --no-fund --ignore-scripts --loglevel=error
    RESULT_VARIABLE npm_result
    OUTPUT_VARIABLE npm_output
    ERROR_VARIABLE npm_output)
  if(NOT npm_result EQUAL 0)
    message(FATAL_ERROR "npm ci playwright-core failed (${npm_result}); it needs the npm registry:\n${npm_output}")
  endif()
endif()

execute_process(
  COMMAND ${NODE_EXECUTABLE} ${CHECKER} ${NODE_PREFIX}/node_modules ${FIRMWARE} ${RECV} ${CHROMIUM_EXECUTABLE} ${WORK_DIR}
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the live view failed in Chromium (status ${result})")
endif()
