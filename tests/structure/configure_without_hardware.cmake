# A laptop without libgpiod and hidapi can build the simulation and the tools: with pkg-config
# seeing none of their .pc files, -DDRIFTLESS_WITH_HARDWARE=OFF configures, defines no hardware
# backend and no hardware test, while ON stops and names what is missing (no folder is skipped
# silently). pkg-config also finds cpp-httplib, so the live view is off here, and left on it
# must stop and name cpp-httplib too. Run as: cmake -DSOURCE_DIR=... -DWORK_DIR=... -P configure_without_hardware.cmake
set(ENV{PKG_CONFIG_LIBDIR} "${WORK_DIR}/no-pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/no-pkgconfig")

function(configure name hardware result_var output_var)
  set(live_view OFF)
  if(ARGC GREATER 4)
    set(live_view ${ARGV4})
  endif()
  execute_process(
    COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/${name}" -DDRIFTLESS_WITH_HARDWARE=${hardware}
            -DDRIFTLESS_BUILD_BENCHMARKS=OFF -DDRIFTLESS_LIVE_VIEW=${live_view}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${result_var} ${result} PARENT_SCOPE)
  set(${output_var} "${out}${err}" PARENT_SCOPE)
endfunction()

configure(off OFF off_result off_output)
if(NOT off_result EQUAL 0)
  message(FATAL_ERROR "DRIFTLESS_WITH_HARDWARE=OFF did not configure without libgpiod and hidapi:\n${off_output}")
endif()
file(READ "${WORK_DIR}/off/Makefile" makefile)
foreach(target driftless_hal_linux driftless_hal_mcp2221 hardware_tests)
  string(FIND "${makefile}" "${target}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "DRIFTLESS_WITH_HARDWARE=OFF still defines ${target}")
  endif()
endforeach()
foreach(target driftless driftless-recv driftless-bench)
  string(FIND "${makefile}" "\n${target}:" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "DRIFTLESS_WITH_HARDWARE=OFF lost the target ${target}")
  endif()
endforeach()

# A configuration that must stop, and name what it is missing.
function(expect_refusal name hardware live_view what needle)
  configure(${name} ${hardware} result output ${live_view})
  if(result EQUAL 0)
    message(FATAL_ERROR "${what} configured without ${needle}: skipped silently")
  endif()
  string(FIND "${output}" "${needle}" named)
  if(named EQUAL -1)
    message(FATAL_ERROR "${what} failed without naming ${needle}:\n${output}")
  endif()
endfunction()

expect_refusal(on ON OFF "DRIFTLESS_WITH_HARDWARE=ON" "libgpiod")
expect_refusal(live OFF ON "DRIFTLESS_LIVE_VIEW=ON" "libcpp-httplib-dev")
message(STATUS "OFF configures without libgpiod and hidapi; ON refuses and names libgpiod; the live view names cpp-httplib")
