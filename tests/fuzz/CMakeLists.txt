# libFuzzer harnesses, one per parser of outside data (the fuzz preset; cmake/fuzz.sh runs each on
# a copy of its seed corpus in corpus/<harness>/). The libraries they link are instrumented by the
# preset's -fsanitize=fuzzer-no-link,address,undefined; the harnesses add libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DRIFTLESS_BUILD_FUZZERS needs clang++ and its libFuzzer: configure with the fuzz preset")
endif()

add_custom_target(driftless_fuzzers)

# driftless_add_fuzzer(NAME [SOURCES src...] LIBS lib...): NAME.cpp is the harness.
function(driftless_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  driftless_target_options(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(driftless_fuzzers ${name})
endfunction()

driftless_add_fuzzer(fuzz_mavlink_parser LIBS driftless::mavlink)
driftless_add_fuzzer(fuzz_command_handler LIBS driftless::firmware_core)
driftless_add_fuzzer(fuzz_tlog_reader LIBS driftless::recording)
driftless_add_fuzzer(fuzz_config_toml LIBS driftless::unit_config driftless_app_faults)
driftless_add_fuzzer(fuzz_calibration_toml LIBS driftless::unit_config)
driftless_add_fuzzer(fuzz_replay_csv
  SOURCES ${PROJECT_SOURCE_DIR}/tools/replay/src/replay_inputs.cpp
  LIBS driftless::runfiles fmt::fmt)
target_include_directories(fuzz_replay_csv PRIVATE ${PROJECT_SOURCE_DIR}/tools/replay/src)
driftless_add_fuzzer(fuzz_allan_csv LIBS driftless::allan)

# Writes the seed corpus from the project's own encoder and writers (not run by CI: the corpus is
# committed). Rebuild it with: cmake --build --preset fuzz --target driftless_fuzz_seeds &&
#   build-fuzz/fuzz/driftless_fuzz_seeds . tests/fuzz/corpus
add_executable(driftless_fuzz_seeds write_seed_corpus.cpp)
target_link_libraries(driftless_fuzz_seeds PRIVATE driftless::recording driftless::unit_config)
driftless_target_options(driftless_fuzz_seeds)
set_target_properties(driftless_fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
