# What a run leaves on a host's disk: the stream as a MAVLink telemetry log (.tlog, written by
# --record, read back by the laptop tools) and the run-folder tables (corrected.csv, bias.csv,
# raw.csv, truth.csv), their rows, exact column lists and writers. Uses iostreams and the heap: it
# is for the program on a Linux host and for the tools, never for the loop.
add_library(driftless_recording STATIC src/tlog.cpp src/run_columns.cpp src/run_writers.cpp)
add_library(driftless::recording ALIAS driftless_recording)
target_include_directories(driftless_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_recording PUBLIC driftless::mavlink driftless::csv)
driftless_target_options(driftless_recording)
