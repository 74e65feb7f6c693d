# Google Benchmark programs: they print figures and are never CTest tests.
# Each area drops one <area>_bench.cpp here; each becomes build/bin/<area>_bench.
file(GLOB DRIFTLESS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${DRIFTLESS_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark benchmark::benchmark_main
                        driftless::estimator driftless::hal driftless::firmware_core driftless::drivers
                        driftless::sim_board)
  driftless_target_options(${name})
endforeach()
