# The microcontroller's peripheral backends against register-level models of the peripherals
# (every host build), and, when a microcontroller build's images are named, the simulated-unit
# image under QEMU against this build's frames (cmake/mcu-build.sh configures that build).
driftless_add_gtest(mcu_backend_tests
  SOURCES cmsdk_uart_model.cpp cmsdk_uart_test.cpp stm32_models.cpp stm32_backend_test.cpp
  LIBS driftless::hal_mcu
  LABELS mcu)

set(DRIFTLESS_MCU_IMAGE_DIR "" CACHE PATH
    "A microcontroller build's bin/ (build-mcu/bin): its simulated-unit image runs under QEMU against this build's frames")
if(DRIFTLESS_MCU_IMAGE_DIR)
  if(NOT DRIFTLESS_ESTIMATOR_FLOAT)
    message(FATAL_ERROR "DRIFTLESS_MCU_IMAGE_DIR needs DRIFTLESS_ESTIMATOR_FLOAT=ON: the image's estimator computes in float, "
                        "and the frames are compared byte for byte (the mcu-host preset sets both)")
  endif()
  find_program(DRIFTLESS_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
  add_executable(mcu_qemu_image_tests qemu_image_test.cpp)
  target_link_libraries(mcu_qemu_image_tests PRIVATE driftless::recording driftless::mavlink GTest::gtest GTest::gtest_main)
  driftless_target_options(mcu_qemu_image_tests)
  target_compile_definitions(mcu_qemu_image_tests PRIVATE
    DRIFTLESS_MCU_SIM_IMAGE="${DRIFTLESS_MCU_IMAGE_DIR}/driftless-m4f-sim.elf"
    DRIFTLESS_QEMU_SYSTEM_ARM="${DRIFTLESS_QEMU_SYSTEM_ARM}"
    DRIFTLESS_EXE="$<TARGET_FILE:driftless>"
    DRIFTLESS_RECV_EXE="$<TARGET_FILE:driftless-recv>"
    DRIFTLESS_MCU_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/qemu-run")
  set_target_properties(mcu_qemu_image_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_dependencies(mcu_qemu_image_tests driftless driftless-recv)
  # One process for the suite: QEMU runs the image once, and every test reads that run.
  add_test(NAME mcu.qemu_image COMMAND mcu_qemu_image_tests)
  set_tests_properties(mcu.qemu_image PROPERTIES LABELS "mcu;qemu" TIMEOUT 1500)
  # The board image on QEMU's STM32F405 machine: boots, brings the chip up and says on its link why
  # it cannot start (the script says what it checks).
  add_test(NAME mcu.board_image_boots
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/board_image_boot_test.sh ${DRIFTLESS_QEMU_SYSTEM_ARM}
      ${DRIFTLESS_MCU_IMAGE_DIR}/driftless-m4f.elf ${CMAKE_CURRENT_BINARY_DIR}/board-boot $<TARGET_FILE:driftless-recv>)
  set_tests_properties(mcu.board_image_boots PROPERTIES LABELS "mcu;qemu" TIMEOUT 60)
endif()
