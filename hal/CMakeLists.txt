# Hardware interfaces (no OS headers) and their backends, one target each so a build links
# only what it uses.
add_library(driftless_hal STATIC src/i2c_bus.cpp)
add_library(driftless::hal ALIAS driftless_hal)
target_include_directories(driftless_hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
driftless_target_options(driftless_hal)

# The microcontroller's peripherals (docs/mcu.md), written against a register interface: on the
# chip volatile accesses at the peripheral's address, on a host a register-level model of it
# (tests/mcu), so a host build compiles and tests them too.
add_library(driftless_hal_mcu STATIC src/mcu/cmsdk_uart.cpp
  src/mcu/stm32_timer_clock.cpp src/mcu/stm32_exti_input.cpp src/mcu/stm32_usart_dma.cpp src/mcu/stm32_i2c.cpp
  src/mcu/stm32f4_system.cpp)
add_library(driftless::hal_mcu ALIAS driftless_hal_mcu)
target_link_libraries(driftless_hal_mcu PUBLIC driftless::hal)
driftless_target_options(driftless_hal_mcu)
if(DRIFTLESS_MCU)
  return()
endif()

# POSIX: termios serial ports and pseudo-terminals, CLOCK_MONOTONIC.
add_library(driftless_hal_posix STATIC src/posix/serial_port.cpp src/posix/monotonic_clock.cpp)
add_library(driftless::hal_posix ALIAS driftless_hal_posix)
target_link_libraries(driftless_hal_posix PUBLIC driftless::hal)
driftless_target_options(driftless_hal_posix)

# The hardware backends need libgpiod and hidapi; a laptop that only simulates can leave them out.
if(NOT DRIFTLESS_WITH_HARDWARE)
  message(STATUS "driftless: hardware backends not built (DRIFTLESS_WITH_HARDWARE=OFF): --hal linux and mcp2221 are refused")
  return()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET libgpiod>=1.6)
pkg_check_modules(HIDAPI_HIDRAW REQUIRED IMPORTED_TARGET hidapi-hidraw)

# Linux boards: i2c-dev (I2C_RDWR or SMBus block), libgpiod edge events, sysfs PWM.
add_library(driftless_hal_linux STATIC
  src/linux/i2c_dev_bus.cpp src/linux/i2c_adapter_lookup.cpp
  src/linux/gpiod_v1.cpp src/linux/gpio_timestamps.cpp
  src/linux/sysfs_pwm.cpp)
add_library(driftless::hal_linux ALIAS driftless_hal_linux)
target_link_libraries(driftless_hal_linux PUBLIC driftless::hal PRIVATE PkgConfig::LIBGPIOD)
driftless_target_options(driftless_hal_linux)

# Laptops: an MCP2221A USB-HID I2C bridge through hidapi (hidraw backend).
add_library(driftless_hal_mcp2221 STATIC
  src/mcp2221/mcp2221_protocol.cpp src/mcp2221/mcp2221_bus.cpp src/mcp2221/mcp2221_hidapi.cpp)
add_library(driftless::hal_mcp2221 ALIAS driftless_hal_mcp2221)
target_link_libraries(driftless_hal_mcp2221 PUBLIC driftless::hal PRIVATE PkgConfig::HIDAPI_HIDRAW)
driftless_target_options(driftless_hal_mcp2221)
