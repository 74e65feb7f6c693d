# Laptop-side and analysis programs. They depend downward on firmware/ (the MAVLink library, the
# recording formats, the unit configuration), estimator/, hal/ and, for the bench alone, the
# simulated unit; nothing below includes tools/.
add_subdirectory(allan)
add_subdirectory(runfiles)
add_subdirectory(recv)
add_subdirectory(replay)
add_subdirectory(report)
add_subdirectory(calibrate)
# The bench scores the double estimator against the truth; a build whose firmware computes in
# float (the mcu-host twin of the microcontroller image) has no bench.
if(DRIFTLESS_ESTIMATOR_FLOAT)
  message(STATUS "driftless: driftless-bench not built: DRIFTLESS_ESTIMATOR_FLOAT (it scores the double estimator)")
else()
  add_subdirectory(bench)
endif()
