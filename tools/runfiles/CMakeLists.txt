# The run folder as the laptop tools read it: readers of corrected.csv, bias.csv, raw.csv and
# truth.csv (formats and writers: firmware/recording), the check every raw sample passes before an
# estimator sees it, rows from decoded MAVLink messages, and recorded streams (tlog or raw bytes)
# read from a file.
add_library(driftless_runfiles STATIC
  src/run_readers.cpp
  src/raw_row_check.cpp
  src/mavlink_rows.cpp
  src/stream_rows.cpp
  src/recorded_stream.cpp)
add_library(driftless::runfiles ALIAS driftless_runfiles)
target_include_directories(driftless_runfiles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_runfiles PUBLIC driftless::recording driftless::estimator)
driftless_target_options(driftless_runfiles)
