#pragma once
// What the loop itself counts: timing, servos and sensor restarts (the drivers, the pairer, the
// transmit queue and the command handler keep their own). Counters only grow.
#include <array>
#include <cstdint>

namespace driftless::fw {

struct LoopCounters {
  std::uint64_t iterations = 0;
  std::uint64_t pairs = 0;                // dual samples through the estimator
  std::uint32_t overruns = 0;             // an iteration ended after the next sample was due
  // No INT edge within three sample periods: sensor 1's line in the wait, sensor 2's while it is read.
  std::uint32_t data_ready_timeouts = 0;
  std::uint32_t data_ready_errors = 0;
  std::uint32_t data_ready_spurious = 0;  // an INT edge off the sample grid (either line): no sample raised it
  std::uint32_t jitter_max_us = 0;        // largest |edge − expected| over the last full second
  std::uint32_t servo_errors = 0;         // servo commands the PWM output did not take
  std::uint32_t pwm_restarts = 0;         // the PCA9685 had lost its configuration and was set up again
  std::uint32_t sensor_restarts = 0;      // a driver left the running state
  std::uint32_t repeated_samples_withheld = 0;  // bit-identical to the chip's previous: frozen data
  std::uint32_t pairing_losses = 0;       // SamplePairer::pairing_lost() became true
  std::uint32_t clock_steps = 0;          // the board's clock jumped or went back (SampleClock)
  // Samples whose instant no data-ready edge gave (a line not wired, dead or missing edges): timed
  // from the read alone, up to a period late (DataReadyEdges).
  std::array<std::uint64_t, 2> samples_timed_by_read{};
};

}  // namespace driftless::fw
