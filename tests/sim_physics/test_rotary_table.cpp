#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "driftless/sim_hal/earth.hpp"
#include "driftless/sim_hal/rotary_table_motion.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "driftless/sim_hal/world.hpp"
#include "test_helpers.hpp"

namespace driftless::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRate = 30.0 * kDeg;

// The axis of B that points up in each default orientation, from the procedure's text.
const std::array<Eigen::Vector3d, 6> kUpInB = {Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitZ(),
                                               Eigen::Vector3d::UnitX(),  -Eigen::Vector3d::UnitX(),
                                               Eigen::Vector3d::UnitY(),  -Eigen::Vector3d::UnitY()};

// By hand for the defaults: the swing turns 720° in all; the start and stop ramps (0.15 s each)
// cover ω·0.15/2 each, the four reversals (0.3 s each) 0.6875·ω·0.3 each, so the constant-rate
// holds take 720°/30 °/s − 0.975 s = 23.025 s and the swing 23.025 + 1.5 = 24.525 s.
constexpr double kSwing_s = 24.525;
// The rests: 600 s in "+z up" and "-z up", 200 s in the other four.
constexpr std::array<double, 6> kRest_s = {600.0, 600.0, 200.0, 200.0, 200.0, 200.0};
constexpr double kTotal_s = 5.0 + 2.0 * 600.0 + 4.0 * 200.0 + 6.0 * kSwing_s + 5.0 * 10.0;  // 2202.15 s

TEST(SimPhysicsRotaryTable, TimelineHasTheProcedureLengthsInOrder) {
  const RotaryTableProcedure procedure;
  EXPECT_NEAR(swing_duration_s(procedure), kSwing_s, 1e-12);
  EXPECT_NEAR(procedure_duration_s(procedure), kTotal_s, 1e-9);
  const auto timeline = procedure_timeline(procedure);
  ASSERT_EQ(timeline.size(), 1U + 6U * 2U + 5U);
  EXPECT_EQ(timeline[0].kind, ProcedureSegmentKind::lead_in);
  EXPECT_DOUBLE_EQ(timeline[0].start_s, 0.0);
  EXPECT_DOUBLE_EQ(timeline[0].end_s, 5.0);
  for (std::size_t i = 1; i < timeline.size(); ++i) EXPECT_DOUBLE_EQ(timeline[i].start_s, timeline[i - 1].end_s);
  for (int k = 0; k < 6; ++k) {
    const auto& rest = timeline[1 + 3 * static_cast<std::size_t>(k)];
    const auto& swing = timeline[2 + 3 * static_cast<std::size_t>(k)];
    EXPECT_EQ(rest.kind, ProcedureSegmentKind::rest);
    EXPECT_EQ(rest.orientation, k);
    EXPECT_NEAR(rest.end_s - rest.start_s, kRest_s[static_cast<std::size_t>(k)], 1e-9);
    EXPECT_NEAR(rest_duration_s(procedure, k), kRest_s[static_cast<std::size_t>(k)], 1e-12);
    EXPECT_EQ(swing.kind, ProcedureSegmentKind::swing);
    EXPECT_EQ(swing.orientation, k);
    EXPECT_NEAR(swing.end_s - swing.start_s, kSwing_s, 1e-9);
    if (k < 5) {
      const auto& reorient = timeline[3 + 3 * static_cast<std::size_t>(k)];
      EXPECT_EQ(reorient.kind, ProcedureSegmentKind::reorient);
      EXPECT_EQ(reorient.orientation, k);
      EXPECT_NEAR(reorient.end_s - reorient.start_s, 10.0, 1e-9);
    }
  }
  EXPECT_EQ(timeline.back().kind, ProcedureSegmentKind::swing);
  EXPECT_EQ(timeline.back().orientation, 5);
}

TEST(SimPhysicsRotaryTable, ConstantRateWindowsAlternateAndCoverTheLegs) {
  const RotaryTableProcedure procedure;
  const auto windows = constant_rate_windows(procedure);
  ASSERT_EQ(windows.size(), 30U);
  const double first_leg_hold = (90.0 * kDeg - kRate * 0.15 / 2.0 - 0.34375 * kRate * 0.3) / kRate;
  const double middle_leg_hold = (180.0 * kDeg - 2.0 * 0.34375 * kRate * 0.3) / kRate;
  for (std::size_t w = 0; w < windows.size(); ++w) {
    const std::size_t leg = w % 5;
    EXPECT_EQ(windows[w].orientation, static_cast<int>(w / 5));
    EXPECT_DOUBLE_EQ(windows[w].table_rate_radps, (leg % 2 == 0 ? 1.0 : -1.0) * kRate);
    const double expected = (leg == 0 || leg == 4) ? first_leg_hold : middle_leg_hold;
    EXPECT_NEAR(windows[w].end_s - windows[w].start_s, expected, 1e-12) << w;
  }
  EXPECT_NEAR(windows[0].start_s, 5.0 + kRest_s[0] + 0.15, 1e-9);  // lead-in + rest + the 0.15 s start ramp
}

TEST(SimPhysicsRotaryTable, SwingsTurnAboutUpAtTheTableRateAndReachTheTurningPoints) {
  const RotaryTableProcedure procedure;
  const RotaryTableKinematics rig(procedure);
  const auto timeline = procedure_timeline(procedure);
  for (const ConstantRateWindow& w : constant_rate_windows(procedure)) {
    const auto k = static_cast<std::size_t>(w.orientation);
    for (double f : {0.0, 0.3, 0.7, 1.0}) {
      const double t = w.start_s + f * (w.end_s - w.start_s);
      EXPECT_LT((rig.body_rate(t) - w.table_rate_radps * kUpInB[k]).norm(), 1e-15) << t;
      EXPECT_LT(rig.body_accel(t).norm(), 1e-15);
      // Turning about up never moves the up axis in B.
      EXPECT_LT((rig.attitude(t).conjugate() * Eigen::Vector3d::UnitZ() - kUpInB[k]).norm(), 1e-12);
    }
  }
  for (const ProcedureSegment& s : timeline) {
    if (s.kind != ProcedureSegmentKind::swing) continue;
    double highest = -10.0;
    double lowest = 10.0;
    double fastest_accel = 0.0;
    for (double t = s.start_s; t <= s.end_s; t += 1e-3) {
      highest = std::max(highest, rig.table_angle_rad(t));
      lowest = std::min(lowest, rig.table_angle_rad(t));
      fastest_accel = std::max(fastest_accel, rig.body_accel(t).norm());
    }
    EXPECT_NEAR(highest, 90.0 * kDeg, 1e-6);
    EXPECT_NEAR(lowest, -90.0 * kDeg, 1e-6);
    EXPECT_NEAR(rig.table_angle_rad(s.end_s - 1e-9), 0.0, 1e-9);
    // Quintic reversal of 60 °/s in 0.3 s: peak 1.875·Δω/T.
    EXPECT_NEAR(fastest_accel, 1.875 * 2.0 * kRate / 0.3, 1e-3);
  }
}

TEST(SimPhysicsRotaryTable, RestsHoldTheOrientationsAndReorientationsJoinThem) {
  const RotaryTableProcedure procedure;
  const RotaryTableKinematics rig(procedure);
  for (const ProcedureSegment& s : procedure_timeline(procedure)) {
    const auto k = static_cast<std::size_t>(s.orientation);
    if (s.kind == ProcedureSegmentKind::rest || s.kind == ProcedureSegmentKind::lead_in) {
      for (double t : {s.start_s, 0.5 * (s.start_s + s.end_s), s.end_s - 1e-6}) {
        EXPECT_EQ(rig.body_rate(t), Eigen::Vector3d::Zero());
        EXPECT_LT((rig.attitude(t).conjugate() * Eigen::Vector3d::UnitZ() - kUpInB[k]).norm(), 1e-12) << t;
      }
    }
    if (s.kind != ProcedureSegmentKind::reorient) continue;
    EXPECT_LT((rig.attitude(s.end_s).conjugate() * Eigen::Vector3d::UnitZ() - kUpInB[k + 1]).norm(), 1e-12);
    EXPECT_LT(rig.attitude(s.start_s).angularDistance(rig.attitude(s.start_s - 1e-6)), 1e-9);
    EXPECT_LT(rig.body_rate(s.start_s).norm() + rig.body_rate(s.end_s).norm(), 1e-12);
    // Rate and acceleration are the derivatives of the attitude and of the rate.
    constexpr double kH = 1e-5;
    for (double f : {0.1, 0.35, 0.5, 0.8}) {
      const double t = s.start_s + f * (s.end_s - s.start_s);
      const Eigen::Quaterniond step = rig.attitude(t - kH).conjugate() * rig.attitude(t + kH);
      const Eigen::AngleAxisd turn(step);
      const Eigen::Vector3d numeric_rate = turn.axis() * turn.angle() / (2.0 * kH);
      EXPECT_LT((numeric_rate - rig.body_rate(t)).norm(), 1e-8) << t;
      const Eigen::Vector3d numeric_accel = (rig.body_rate(t + kH) - rig.body_rate(t - kH)) / (2.0 * kH);
      EXPECT_LT((numeric_accel - rig.body_accel(t)).norm(), 1e-7) << t;
    }
  }
  // After the last swing: at rest in the last orientation.
  const double end = procedure_duration_s(procedure);
  EXPECT_EQ(rig.body_rate(end + 3.0), Eigen::Vector3d::Zero());
  EXPECT_LT((rig.attitude(end + 3.0).conjugate() * Eigen::Vector3d::UnitZ() - kUpInB[5]).norm(), 1e-12);
}

TEST(SimPhysicsRotaryTable, WorldIntegrationFollowsTheReferenceAttitude) {
  WorldConfig config = test::perfect_world();
  config.motion = RotaryTableMotion{};
  World world(config, 5);
  const Eigen::Vector3d earth_n = earth::earth_rate_n(world.config().latitude_rad);
  const double g = earth::normal_gravity_mps2(world.config().latitude_rad);
  const auto windows = constant_rate_windows(RotaryTableProcedure{});
  const double end = procedure_duration_s(RotaryTableProcedure{}) + 5.0;
  double worst = 0.0;
  std::size_t window = 0;
  int rate_checks = 0;
  int settled_checks = 0;
  for (double t = 0.1; t < end; t += 0.1) {
    world.advance_to(hal::from_seconds(t));
    const TruthSample truth = world.truth();
    const double error = truth.q_nb.angularDistance(world.motion().reference_attitude(truth.t_s));
    worst = std::max(worst, error);
    if (world.motion().at(truth.t_s).alpha_nb_b.norm() == 0.0) {
      // Midpoint integration is exact at constant rate, and its lag inside a ramp cancels
      // over the ramp (the acceleration is zero at both ends).
      ASSERT_LT(error, 1e-11) << truth.t_s;
      ++settled_checks;
    }
    while (window < windows.size() && windows[window].end_s < truth.t_s) ++window;
    if (window < windows.size() && truth.t_s > windows[window].start_s) {
      const auto k = static_cast<std::size_t>(windows[window].orientation);
      const Eigen::Vector3d table_rate_b = truth.omega_b_radps - truth.q_nb.conjugate() * earth_n;
      EXPECT_LT((table_rate_b - windows[window].table_rate_radps * kUpInB[k]).norm(), 1e-9) << truth.t_s;
      ++rate_checks;
    }
    // The table centre is B's origin: it never moves, the specific force is g up.
    ASSERT_LT((truth.q_nb * truth.specific_force_b_mps2 - Eigen::Vector3d(0.0, 0.0, g)).norm(), 1e-9) << truth.t_s;
  }
  EXPECT_GT(rate_checks, 1300);  // 0.1 s apart over 30 windows, 138 s in all
  EXPECT_GT(settled_checks, 4000);
  // Inside a ramp the 1 ms midpoint rule lags by h²/24·α: 1e-6/24 · 6.5 rad/s² = 2.7e-7 rad.
  EXPECT_LT(worst, 3e-7);
}

TEST(SimPhysicsRotaryTable, UnusableProceduresAreRefused) {
  RotaryTableProcedure p;
  p.turnaround_s = 8.0;  // longer than a 90° leg at 30 °/s can absorb
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = RotaryTableProcedure{};
  p.swing_legs = 1;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = RotaryTableProcedure{};
  p.orientations.clear();
  EXPECT_THROW(procedure_timeline(p), std::invalid_argument);
  p = RotaryTableProcedure{};
  p.orientations[3].rest_s = -1.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p.orientations[3].rest_s = std::nan("");
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = RotaryTableProcedure{};
  p.swing_rate_radps = 0.0;
  WorldConfig config = test::perfect_world();
  config.motion = RotaryTableMotion{p};
  EXPECT_THROW(World(config, 1), std::invalid_argument);
  EXPECT_NO_THROW(validate(RotaryTableProcedure{}));
}

TEST(SimPhysicsRotaryTable, CalibrationRigScenarioRunsTheProcedure) {
  const auto names = scenario_names();
  ASSERT_EQ(names.size(), 6U);
  EXPECT_EQ(names[0], "lab");
  EXPECT_EQ(names[4], "turntable");
  EXPECT_EQ(names[5], "calibration-rig");
  const auto scenario = make_scenario("calibration-rig", UnitPreset::datasheet);
  ASSERT_TRUE(scenario.has_value());
  EXPECT_NEAR(scenario->default_duration_s, kTotal_s + 10.0, 1e-9);
  EXPECT_FALSE(scenario->description.empty());
  ASSERT_TRUE(std::holds_alternative<RotaryTableMotion>(scenario->unit.world.motion));
  EXPECT_EQ(scenario->unit.world.sensors[0].accel.noise_density, sensor_error_spec(UnitPreset::datasheet).accel.noise_density);
}

}  // namespace
}  // namespace driftless::sim
