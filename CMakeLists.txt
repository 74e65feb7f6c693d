cmake_minimum_required(VERSION 3.25)
project(driftless VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "DriftLess rotating dual-IMU bias estimation: firmware, simulated unit and host tools")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DriftlessCompileOptions)

# A bare-metal toolchain (cmake/toolchains/arm-none-eabi-m4f.cmake) builds the Cortex-M4F images:
# the estimator, drivers, firmware core and simulated unit with the microcontroller backends, and
# nothing that needs an OS (docs/mcu.md).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(DRIFTLESS_MCU ON)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  add_subdirectory(estimator)
  add_subdirectory(hal)
  add_subdirectory(sim_hal)
  add_subdirectory(drivers)
  add_subdirectory(firmware)
  return()
endif()
set(DRIFTLESS_MCU OFF)
option(DRIFTLESS_ESTIMATOR_FLOAT
       "The firmware's estimator in float, as on the microcontroller: a host build whose stream the QEMU test compares the M4F image's with (cmake/mcu-build.sh)"
       OFF)

option(DRIFTLESS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DRIFTLESS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DRIFTLESS_BUILD_FUZZERS
       "Build the libFuzzer harnesses of tests/fuzz (clang only: the fuzz preset, run by cmake/fuzz.sh)" OFF)
option(DRIFTLESS_WITH_HARDWARE
       "Build the hardware backends (i2c-dev, libgpiod, sysfs PWM, MCP2221A over hidapi); OFF builds the simulated unit and the tools without libgpiod and hidapi"
       ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)

# Dependencies point one way, each folder using only those above it:
#   estimator (Eigen only), hal (nothing of ours)
#   drivers -> hal;  sim_hal -> hal
#   firmware -> estimator, drivers, hal (firmware/sim_board alone also -> sim_hal)
#   tools -> firmware, estimator, hal (tools/bench alone also -> sim_hal)
add_subdirectory(estimator)
add_subdirectory(hal)
add_subdirectory(sim_hal)
add_subdirectory(drivers)
add_subdirectory(firmware)
add_subdirectory(tools)

if(DRIFTLESS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DRIFTLESS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

include(Packaging)
