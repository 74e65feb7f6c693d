driftless_add_gtest(sim_physics_tests
  SOURCES test_random.cpp test_error_model.cpp test_servo.cpp test_world_geometry.cpp test_world_motion.cpp
          test_world_behaviour.cpp test_rotary_table.cpp test_unit_seed.cpp
  LIBS driftless::sim_hal
  LABELS sim_physics)
