find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that start the project's programs start them through the cross build's emulator (see
# common/program_launcher.hpp), named by its full path: some tests run programs with PATH cleared.
set(driftless_test_launcher_words ${CMAKE_CROSSCOMPILING_EMULATOR})
if(driftless_test_launcher_words)
  list(POP_FRONT driftless_test_launcher_words launcher_program)
  find_program(DRIFTLESS_TEST_LAUNCHER_PROGRAM ${launcher_program} REQUIRED)
  list(PREPEND driftless_test_launcher_words ${DRIFTLESS_TEST_LAUNCHER_PROGRAM})
endif()
list(JOIN driftless_test_launcher_words " " DRIFTLESS_TEST_LAUNCHER)

# driftless_add_gtest(NAME SOURCES src... LIBS lib... [LABELS label...])
function(driftless_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  driftless_target_options(${name})
  target_compile_definitions(${name} PRIVATE DRIFTLESS_TEST_LAUNCHER="${DRIFTLESS_TEST_LAUNCHER}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

set(DRIFTLESS_TEST_AREAS "estimator;sim_chips;sim_physics;drivers;mavlink;allan;firmware;tools;calibrate;structure;hardware"
    CACHE STRING "Test folders to build (a developer may narrow it to the area at hand)")
foreach(area ${DRIFTLESS_TEST_AREAS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

if(DRIFTLESS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
