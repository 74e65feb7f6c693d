# CSV tables on a host: a writer whose numbers read back bit-exact (the program's --truth, the
# laptop tools' run folders) and a streaming reader that names file, line and column at fault.
add_library(driftless_csv STATIC src/csv_error.cpp src/csv_reader.cpp src/csv_writer.cpp src/periodic_sync.cpp)
add_library(driftless::csv ALIAS driftless_csv)
target_include_directories(driftless_csv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(driftless_csv PUBLIC Threads::Threads)
driftless_target_options(driftless_csv)
