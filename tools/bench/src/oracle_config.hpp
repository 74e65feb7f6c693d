#pragma once
// The oracle's estimator model: the firmware's configuration with the simulator's true noise
// parameters (so it has nothing to tune) and no landing estimates. The simulated in-run bias is a random walk K plus a Gauss–Markov process (σ, τ);
// a random-walk filter matched to it at time scales shorter than τ (where the filter's time
// constant lies) uses the rate density of both: K² + 2σ²/τ.
#include <cmath>

#include "driftless/estimator/estimator_config.hpp"
#include "driftless/sim_hal/world_config.hpp"

namespace driftless::bench {

inline double matched_random_walk(const sim::TriadErrorSpec& spec) {
  return std::sqrt(spec.random_walk_density * spec.random_walk_density +
                   2.0 * spec.gauss_markov_sigma * spec.gauss_markov_sigma / spec.gauss_markov_tau_s);
}

inline est::EstimatorConfig oracle_config(est::EstimatorConfig config, const sim::WorldConfig& world) {
  for (std::size_t i = 0; i < 2; ++i) {
    config.gyro.noise_density[i] = world.sensors[i].gyro.noise_density;
    config.gyro.bias_random_walk[i] = matched_random_walk(world.sensors[i].gyro);
    config.accel.noise_density[i] = world.sensors[i].accel.noise_density;
    config.accel.bias_random_walk[i] = matched_random_walk(world.sensors[i].accel);
  }
  config.gyro.bias_correlation_time_s = 0.0;
  config.accel.bias_correlation_time_s = 0.0;
  config.noise_tuning.enabled = false;
  // It de-rotates with the angle each servo really came to rest at: nothing left to estimate.
  config.geometry.landing_sigma_rad = 0.0;
  return config;
}

}  // namespace driftless::bench
