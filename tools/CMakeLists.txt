# Laptop-side and analysis programs. They depend downward on firmware/ (the MAVLink library, the
# recording formats, the unit configuration), estimator/, hal/ and, for the bench alone, the
# simulated unit; nothing below includes tools/.
add_subdirectory(allan)
add_subdirectory(runfiles)
add_subdirectory(recv)
add_subdirectory(replay)
add_subdirectory(report)
add_subdirectory(calibrate)
add_subdirectory(bench)
