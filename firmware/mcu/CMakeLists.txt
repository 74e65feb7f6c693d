# The Cortex-M4F images (docs/mcu.md), built by the microcontroller preset only:
#   driftless-m4f.elf      the board image for an STM32F405/407: the chip's I2C, EXTI, timer and
#                          USART with DMA (hal/src/mcu/stm32_*), the built-in configuration.
#   driftless-m4f-sim.elf  the firmware with the simulated unit linked in, for QEMU's mps2-an386:
#                          streams MAVLink over its UART and ends by itself after its unit time.
# Start-up code, the allocation counter and the linker scripts are shared by the images.
set(DRIFTLESS_MCU_SIM_SCENARIO lab CACHE STRING "simulated-unit image: the scenario it runs")
set(DRIFTLESS_MCU_SIM_PRESET datasheet CACHE STRING "simulated-unit image: the sensor grade")
set(DRIFTLESS_MCU_SIM_SEED 1 CACHE STRING "simulated-unit image: the seed (as driftless --seed)")
set(DRIFTLESS_MCU_SIM_SECONDS 60 CACHE STRING "simulated-unit image: seconds of unit time before it ends")
set(DRIFTLESS_BOARD_HSE_HZ 8000000 CACHE STRING "board image: the crystal's frequency in Hz (whole MHz, 4 to 26)")

# Objects, not an archive: nothing references the vector table, the linker script keeps it.
add_library(driftless_mcu_runtime OBJECT startup_m4f.cpp allocation_count.cpp)
target_include_directories(driftless_mcu_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_options(driftless_mcu_runtime INTERFACE
  -Wl,--wrap=_malloc_r -Wl,--wrap=_calloc_r -Wl,--wrap=_realloc_r -L${CMAKE_CURRENT_SOURCE_DIR} -nostartfiles)
driftless_target_options(driftless_mcu_runtime)

# The image formats beside the ELF and its size, after every link.
function(driftless_mcu_image target linker_script)
  target_link_options(${target} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/${linker_script})
  set_target_properties(${target} PROPERTIES SUFFIX .elf
    LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${linker_script};${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4f_sections.ld")
  target_link_options(${target} PRIVATE -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map)
  add_custom_command(TARGET ${target} POST_BUILD
    # Gaps (the board's configuration sector) as erased flash reads: 0xFF.
    COMMAND ${CMAKE_OBJCOPY} -O binary --gap-fill 0xFF $<TARGET_FILE:${target}> $<TARGET_FILE_DIR:${target}>/${target}.bin
    COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${target}> $<TARGET_FILE_DIR:${target}>/${target}.hex
    COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${target}>
    VERBATIM)
endfunction()

add_executable(driftless-m4f-sim sim_image_main.cpp semihosting.cpp instruction_meter.cpp)
target_link_libraries(driftless-m4f-sim PRIVATE driftless_mcu_runtime driftless::sim_board driftless::hal_mcu)
target_compile_definitions(driftless-m4f-sim PRIVATE
  DRIFTLESS_MCU_SIM_SCENARIO="${DRIFTLESS_MCU_SIM_SCENARIO}" DRIFTLESS_MCU_SIM_PRESET="${DRIFTLESS_MCU_SIM_PRESET}"
  DRIFTLESS_MCU_SIM_SEED=${DRIFTLESS_MCU_SIM_SEED} DRIFTLESS_MCU_SIM_SECONDS=${DRIFTLESS_MCU_SIM_SECONDS})
# Semihosting stdio (newlib's librdimon) for the summary; the UART carries the stream.
target_link_options(driftless-m4f-sim PRIVATE --specs=rdimon.specs)
driftless_target_options(driftless-m4f-sim)
target_compile_options(driftless-m4f-sim PRIVATE -fexceptions)
driftless_mcu_image(driftless-m4f-sim mps2_an386.ld)

add_executable(driftless-m4f board_image_main.cpp stm32f405_vectors.cpp heap_limit.cpp)
target_link_libraries(driftless-m4f PRIVATE driftless_mcu_runtime driftless::firmware_core driftless::hal_mcu)
target_compile_definitions(driftless-m4f PRIVATE DRIFTLESS_BOARD_HSE_HZ=${DRIFTLESS_BOARD_HSE_HZ}u)
# No debugger on a board: newlib's system calls as stubs (nosys), the heap bounded (heap_limit.cpp).
target_link_options(driftless-m4f PRIVATE --specs=nosys.specs)
driftless_target_options(driftless-m4f)
driftless_mcu_image(driftless-m4f stm32f4_board.ld)
