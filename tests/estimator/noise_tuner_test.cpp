// The noise tuner alone (white noise of a known density, motion, a step, stretches) and inside the
// estimator (a part twice as noisy as its configuration: the filter's measurement variance follows).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "driftless/estimator/estimator.hpp"
#include "driftless/estimator/noise_tuner.hpp"
#include "synthetic_unit.hpp"

namespace driftless::est {
namespace {

constexpr double kDt = 0.005;                // 200 Hz
constexpr double kConfigured = 1.2e-4;       // √(N1² + N2²) the tuner starts from
constexpr int kSamplesPerDwell = 800;        // 4 s settled

struct Feed {
  std::mt19937_64 rng{7};
  std::normal_distribution<double> normal{0.0, 1.0};
  Vec3T<double> white(double density) {
    const double sigma = density / std::sqrt(kDt);
    return Vec3T<double>(normal(rng), normal(rng), normal(rng)) * sigma;
  }
};

// `dwells` stretches of white noise of `density` in the difference (and half as much in the mean),
// each with an offset of its own; `extra(k, d, m)` may add to the k-th sample of a stretch.
template <typename Extra>
void feed_dwells(NoiseTuner<double>& tuner, Feed& feed, int dwells, double density, Extra&& extra) {
  for (int d = 0; d < dwells; ++d) {
    tuner.break_stretch();
    const Vec3T<double> offset = feed.white(1.0) * 1e-1;  // a different bias combination per dwell
    for (int k = 0; k < kSamplesPerDwell; ++k) {
      Vec3T<double> difference = offset + feed.white(density);
      Vec3T<double> mean = feed.white(0.5 * density);
      extra(k, difference, mean);
      tuner.add(difference, mean);
    }
  }
}

void nothing(int, Vec3T<double>&, Vec3T<double>&) {}

TEST(EstimatorNoiseTuner, FindsTheDensityOfWhiteNoise) {
  for (const double truth : {0.5 * kConfigured, 2.0 * kConfigured}) {
    NoiseTuner<double> tuner(NoiseTuningConfig{}, kDt, kConfigured);
    Feed feed;
    EXPECT_EQ(tuner.density(), kConfigured);
    feed_dwells(tuner, feed, 100, truth, nothing);  // 7 pairs per dwell
    ASSERT_TRUE(tuner.tuned()) << tuner.pairs_used() << " pairs";
    EXPECT_NEAR(tuner.density(), truth, 0.05 * truth);
    // The offsets between dwells never count; a noisier part than configured has some of its first
    // 20 pairs refused by the motion test (still on the configured scale), 0.1 % after that.
    EXPECT_LT(tuner.pairs_refused(), 15u);
  }
}

// The float build sums in float, and an accelerometer's sums carry gravity and the bias difference
// beside the noise: it must find what the double tuner finds from the same samples.
TEST(EstimatorNoiseTuner, InFloatItFindsWhatDoubleFinds) {
  constexpr double kAccelDensity = 5.5e-3;  // √2 × 3.92e-3 m/s²/√Hz
  NoiseTuner<double> in_double(NoiseTuningConfig{}, kDt, kAccelDensity);
  NoiseTuner<float> in_float(NoiseTuningConfig{}, kDt, kAccelDensity);
  Feed feed;
  const Vec3T<double> gravity(0.0, 0.0, 9.80665);
  for (int d = 0; d < 100; ++d) {
    in_double.break_stretch();
    in_float.break_stretch();
    const Vec3T<double> offset = feed.white(1.0) * 5e-2;  // biases apart by some 0.7 m/s²
    for (int k = 0; k < kSamplesPerDwell; ++k) {
      const Vec3T<double> difference = offset + feed.white(kAccelDensity);
      const Vec3T<double> mean = gravity + feed.white(0.5 * kAccelDensity);
      in_double.add(difference, mean);
      in_float.add(difference.cast<float>(), mean.cast<float>());
    }
  }
  ASSERT_TRUE(in_double.tuned());
  EXPECT_EQ(in_float.pairs_used(), in_double.pairs_used());
  EXPECT_NEAR(in_float.density(), in_double.density(), 1e-3 * in_double.density());
}

TEST(EstimatorNoiseTuner, APairThatSawTheUnitTurnIsRefused) {
  NoiseTuner<double> tuner(NoiseTuningConfig{}, kDt, kConfigured);
  Feed feed;
  // The unit's rate ramps by 0.01 rad/s per second; a 1 % scale residual puts 1 % of it in the
  // difference, several times the noise between two clusters.
  feed_dwells(tuner, feed, 100, kConfigured, [](int k, Vec3T<double>& difference, Vec3T<double>& mean) {
    const Vec3T<double> rate = Vec3T<double>(0.01, -0.005, 0.002) * (k * kDt);
    mean += rate;
    difference += 0.01 * rate;
  });
  EXPECT_FALSE(tuner.tuned());
  EXPECT_EQ(tuner.pairs_used(), 0u);
  EXPECT_EQ(tuner.density(), kConfigured);
}

TEST(EstimatorNoiseTuner, AStepIsNotNoise) {
  NoiseTuner<double> tuner(NoiseTuningConfig{}, kDt, kConfigured);
  Feed feed;
  feed_dwells(tuner, feed, 60, kConfigured, nothing);
  ASSERT_TRUE(tuner.tuned());
  const double before = tuner.density();
  const std::uint32_t refused = tuner.pairs_refused();
  // A shock in the middle of a dwell: the difference steps by 30 × its one-sample noise.
  feed_dwells(tuner, feed, 1, kConfigured, [](int k, Vec3T<double>& difference, Vec3T<double>&) {
    if (k >= 400) difference += Vec3T<double>::Constant(30.0 * kConfigured / std::sqrt(kDt));
  });
  EXPECT_EQ(tuner.pairs_refused(), refused + 1);
  EXPECT_NEAR(tuner.density(), before, 0.01 * before);
}

TEST(EstimatorNoiseTuner, NoiseFreeOrBrokenInputCannotTakeTheNoiseAway) {
  NoiseTuner<double> tuner(NoiseTuningConfig{}, kDt, kConfigured);
  Feed feed;
  feed_dwells(tuner, feed, 60, 0.0, nothing);
  ASSERT_TRUE(tuner.tuned());
  EXPECT_GT(tuner.density(), 0.0);
  EXPECT_NEAR(tuner.density(), kConfigured / 8.0, 1e-12);  // held at the bottom of its range
  const double nan = std::numeric_limits<double>::quiet_NaN();
  tuner.add(Vec3T<double>(nan, 0.0, 0.0), Vec3T<double>::Zero());
  for (int k = 0; k < 400; ++k) tuner.add(Vec3T<double>::Constant(1e307), Vec3T<double>::Zero());  // sums overflow
  EXPECT_TRUE(std::isfinite(tuner.density()));
}

TEST(EstimatorNoiseTuner, OffItNeverTunes) {
  NoiseTuningConfig config;
  config.enabled = false;
  NoiseTuner<double> tuner(config, kDt, kConfigured);
  Feed feed;
  feed_dwells(tuner, feed, 60, 3.0 * kConfigured, nothing);
  EXPECT_FALSE(tuner.tuned());
  EXPECT_EQ(tuner.density(), kConfigured);
}

// A unit whose gyros are twice as noisy as its configuration says (a real part against the
// datasheet): the gyro filter's measurement variance follows the data; the accelerometers, as
// configured, stay where they are; off, nothing moves.
TEST(EstimatorNoiseTuner, TheFilterTakesTheDensityFound) {
  for (const bool enabled : {true, false}) {
    test::SyntheticUnit unit;
    unit.config = test::test_config();
    unit.config.gyro.noise_density = {2.0 * 8.73e-5, 2.0 * 8.73e-5};  // what the unit really has
    EstimatorConfig told = unit.config;
    told.gyro.noise_density = {8.73e-5, 8.73e-5};
    told.noise_tuning.enabled = enabled;
    told.noise_tuning.min_pairs = 100;
    ASSERT_TRUE(validate(told).empty());
    Estimator<double> estimator(told);
    const double dt = 1.0 / told.sample_rate_hz;
    const double configured_variance = 2.0 * 8.73e-5 * 8.73e-5 / dt;
    const double accel_variance = estimator.accel_filter().measurement_variance();
    for (long k = 0; k < std::lround(300.0 / dt); ++k) estimator.step(unit.sample(static_cast<double>(k) * dt, dt));
    if (enabled) {
      EXPECT_TRUE(estimator.gyro_noise_tuner().tuned());
      EXPECT_NEAR(estimator.gyro_filter().measurement_variance(), 4.0 * configured_variance, 0.15 * 4.0 * configured_variance);
      EXPECT_NEAR(estimator.accel_filter().measurement_variance(), accel_variance, 0.15 * accel_variance);
    } else {
      EXPECT_EQ(estimator.gyro_filter().measurement_variance(), configured_variance);
      EXPECT_EQ(estimator.accel_filter().measurement_variance(), accel_variance);
    }
  }
}

}  // namespace
}  // namespace driftless::est
