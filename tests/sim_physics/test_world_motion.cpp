#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "driftless/sim_hal/earth.hpp"
#include "driftless/sim_hal/world.hpp"
#include "test_helpers.hpp"

namespace driftless::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

WorldConfig quiet_flight() {
  WorldConfig config = test::perfect_world();
  FlightMotion flight;
  flight.vibration.accel_rms_mps2 = 0.0;
  flight.vibration.rate_rms_radps = 0.0;
  config.motion = flight;
  return config;
}

// The truth names the airframe vibration's part of the body rate and specific force, so the bench
// can score window means against the input without it: subtracting it gives the vibration-free
// flight, up to the tens of micro-radians the vibration tilts the attitude in which gravity and the
// Earth rate are seen (under 5e-3 m/s² and 5e-8 rad/s, against 0.3 m/s² and 9e-3 rad/s rms).
TEST(SimPhysicsFlight, TheTruthSaysWhichPartIsAirframeVibration) {
  WorldConfig shaking = quiet_flight();
  std::get<FlightMotion>(shaking.motion).vibration = BodyVibrationConfig{};
  World with(shaking, 3);
  World without(quiet_flight(), 3);
  double largest_vibration = 0.0;
  for (int k = 1; k <= 20000; ++k) {
    with.advance_to(test::ms(k));
    without.advance_to(test::ms(k));
    const TruthSample a = with.truth();
    const TruthSample b = without.truth();
    largest_vibration = std::max(largest_vibration, a.vibration_rate_b_radps.norm());
    ASSERT_LT((a.omega_b_radps - a.vibration_rate_b_radps - b.omega_b_radps).norm(), 5e-8) << "t=" << a.t_s;
    ASSERT_LT((a.specific_force_b_mps2 - a.vibration_force_b_mps2 - b.specific_force_b_mps2).norm(), 5e-3) << "t=" << a.t_s;
    ASSERT_EQ(b.vibration_rate_b_radps, Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < 2; ++i) {  // at each sensor, lever arm included
      ASSERT_LT((a.omega_s_radps[i] - a.vibration_rate_s_radps[i] - b.omega_s_radps[i]).norm(), 5e-8) << "t=" << a.t_s;
      ASSERT_LT((a.specific_force_s_mps2[i] - a.vibration_force_s_mps2[i] - b.specific_force_s_mps2[i]).norm(), 5e-3)
          << "t=" << a.t_s;
    }
  }
  EXPECT_GT(largest_vibration, 0.5 * kDeg);  // 0.5 °/s rms: the peaks are well above it
  ASSERT_TRUE(with.config().effects.lever_arm);  // so the per-sensor parts include the lever arm's
}

TEST(SimPhysicsFlight, IntegratingTheGyroRateReproducesTheAttitude) {
  World world(quiet_flight(), 3);
  const Eigen::Vector3d earth_n = earth::earth_rate_n(world.config().latitude_rad);
  Eigen::Quaterniond q = world.truth().q_nb;
  Eigen::Vector3d omega_prev = world.truth().omega_b_radps;
  constexpr int kSteps = 160000;  // 160 s: turns, climbs, descents and their transitions
  double worst_vs_reference = 0.0;
  for (int k = 1; k <= kSteps; ++k) {
    world.advance_to(test::ms(k));
    const TruthSample truth = world.truth();
    // Our own integration of the inertial rate: body rate minus the Earth's rotation
    // carried by the local frame, trapezoidal rate over each millisecond.
    const Eigen::Vector3d omega_ib = 0.5 * (omega_prev + truth.omega_b_radps);
    const Eigen::Vector3d relative = omega_ib - q.conjugate() * earth_n;
    const double angle = relative.norm() * 1e-3;
    if (angle > 0.0) q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, relative.normalized()));
    q.normalize();
    omega_prev = truth.omega_b_radps;
    if (k % 1000 == 0) {
      worst_vs_reference = std::max(worst_vs_reference, truth.q_nb.angularDistance(world.motion().reference_attitude(truth.t_s)));
      ASSERT_LT(q.angularDistance(truth.q_nb), 1e-5) << "t = " << truth.t_s;
    }
  }
  EXPECT_LT(worst_vs_reference, 1e-6);
}

TEST(SimPhysicsFlight, SpecificForceMatchesTheTrajectory) {
  World world(quiet_flight(), 3);
  const double g = earth::normal_gravity_mps2(world.config().latitude_rad);
  const Eigen::Vector3d earth_n = earth::earth_rate_n(world.config().latitude_rad);
  const auto& flight = std::get<FlightMotion>(world.config().motion);
  constexpr double kH = 0.002;
  double largest_bank = 0.0;
  for (double t = 1.0; t < 150.0; t += 0.5) {
    world.advance_to(hal::from_seconds(t - kH));
    const Eigen::Vector3d v_before = world.truth().velocity_n_mps;
    world.advance_to(hal::from_seconds(t));
    const TruthSample truth = world.truth();
    world.advance_to(hal::from_seconds(t + kH));
    const Eigen::Vector3d v_after = world.truth().velocity_n_mps;
    const Eigen::Vector3d accel_n = (v_after - v_before) / (2.0 * kH);
    const Eigen::Vector3d f_n = accel_n + 2.0 * earth_n.cross(truth.velocity_n_mps) + Eigen::Vector3d(0.0, 0.0, g);
    ASSERT_LT((truth.q_nb * truth.specific_force_b_mps2 - f_n).norm(), 1e-4) << "t = " << t;
    // The world's velocity is the profile's: constant airspeed along the nose.
    ASSERT_NEAR(truth.velocity_n_mps.norm(), flight.speed_mps, 1e-6);
    ASSERT_LT((truth.velocity_n_mps - world.motion().reference_velocity_n(t)).norm(), 1e-6);
    const Eigen::Vector3d nose_n = truth.q_nb * Eigen::Vector3d::UnitX();
    ASSERT_NEAR(nose_n.dot(truth.velocity_n_mps.normalized()), 1.0, 1e-9);
    // Coordinated: no lateral specific force beyond the Coriolis term (~1 mm/s²).
    ASSERT_LT(std::abs(truth.specific_force_b_mps2.y()), 1e-2) << "t = " << t;
    const Eigen::Vector3d up_b = truth.q_nb.conjugate() * Eigen::Vector3d::UnitZ();
    largest_bank = std::max(largest_bank, std::abs(std::atan2(up_b.y(), up_b.z())));
  }
  // The 6 °/s turn at 40 m/s needs a bank of atan(V·ψ̇/g) ≈ 23°.
  EXPECT_NEAR(largest_bank, std::atan(flight.speed_mps * 6.0 * kDeg / g), 1.0 * kDeg);
}

TEST(SimPhysicsFlight, HeadingChangesByTheTurnsOfEachLeg) {
  World world(quiet_flight(), 3);
  // Legs: straight 20 s, +3 °/s for 30 s ... the first turn adds 90° once its transitions are done.
  world.advance_to(hal::from_seconds(19.0));
  const Eigen::Vector3d before = world.truth().velocity_n_mps;
  world.advance_to(hal::from_seconds(55.0));
  const Eigen::Vector3d after = world.truth().velocity_n_mps;
  const double turned = std::atan2(before.x() * after.y() - before.y() * after.x(), before.x() * after.x() + before.y() * after.y());
  EXPECT_NEAR(turned, 90.0 * kDeg, 1e-6);
}

TEST(SimPhysicsFlight, VibrationIsBroadbandWithTheConfiguredRms) {
  WorldConfig config = test::perfect_world();
  FlightMotion flight;
  flight.legs = {{100.0, 0.0, 0.0}};
  config.motion = flight;
  World world(config, 3);
  const double g = earth::normal_gravity_mps2(config.latitude_rad);
  double accel_sq = 0.0;
  double rate_sq = 0.0;
  constexpr int kCount = 40000;
  for (int k = 1; k <= kCount; ++k) {
    world.advance_to(k * hal::TimeNs{250'000});
    const TruthSample truth = world.truth();
    accel_sq += (truth.specific_force_b_mps2 - Eigen::Vector3d(0.0, 0.0, g)).squaredNorm();
    rate_sq += (truth.omega_b_radps - truth.q_nb.conjugate() * earth::earth_rate_n(config.latitude_rad)).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(accel_sq / kCount), flight.vibration.accel_rms_mps2, 0.1 * flight.vibration.accel_rms_mps2);
  EXPECT_NEAR(std::sqrt(rate_sq / kCount), flight.vibration.rate_rms_radps, 0.1 * flight.vibration.rate_rms_radps);
}

TEST(SimPhysicsFlight, UnusableProfilesAreRefused) {
  WorldConfig config = test::perfect_world();
  FlightMotion flight;
  flight.legs = {{1.0, 0.0, 0.0}};  // shorter than the 3 s transition
  config.motion = flight;
  EXPECT_THROW(World(config, 1), std::invalid_argument);
  config.motion = TurntableMotion{0.0, 0.0, 0.0, Eigen::Vector3d::Zero(), 1.0};
  EXPECT_THROW(World(config, 1), std::invalid_argument);
}

}  // namespace
}  // namespace driftless::sim
