# Bare-metal Cortex-M4F (STM32F4 class: single-precision FPU, hard-float ABI) with Debian's
# gcc-arm-none-eabi, libnewlib-arm-none-eabi and libstdc++-arm-none-eabi-newlib:
#   cmake --preset mcu -DDRIFTLESS_MAVGEN=build/bin/driftless_mavgen   (cmake/mcu-build.sh does it all)
# No exceptions, no RTTI; each function and object in its own section so the linker keeps only
# what the image reaches. Exceptions come back on for the simulation alone (sim_hal, sim_board and
# the simulated-unit image's main: the simulation's configuration checks throw).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "objcopy for the image formats")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size for the flash and RAM figures")
# A bare-metal compiler cannot link a test program without a linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(driftless_m4f_cpu "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${driftless_m4f_cpu} -ffunction-sections -fdata-sections")
# -Wno-psabi: GCC's note that the ABI of some std::vector members changed in GCC 7.1 is not a
# warning about our code. -fno-threadsafe-statics: one thread, no guards around local statics.
set(CMAKE_CXX_FLAGS_INIT
    "${driftless_m4f_cpu} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -Wno-psabi")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${driftless_m4f_cpu} -Wl,--gc-sections -Wl,--print-memory-usage")

# Eigen is headers only: the build machine's copy serves.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
