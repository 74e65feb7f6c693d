driftless_add_gtest(sim_chips_tests
  SOURCES
    test_virtual_clock.cpp
    test_sim_i2c_bus.cpp
    test_mpu6050_registers.cpp
    test_mpu6050_data.cpp
    test_mpu6050_fifo.cpp
    test_mpu6050_interrupt.cpp
    test_mpu6050_dlpf.cpp
    test_pca9685.cpp
    test_sim_unit.cpp
    test_field_faults.cpp
    test_calibration_rig_unit.cpp
  LIBS driftless::sim_hal
  LABELS sim_chips)
