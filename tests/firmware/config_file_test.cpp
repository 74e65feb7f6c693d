#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "driftless/firmware/config_file.hpp"
#include "driftless/firmware/signing_key_file.hpp"

namespace driftless::fw {
namespace {

const ConfigIssue* find_issue(const ConfigLoad& load, const std::string& field) {
  const auto it = std::find_if(load.issues.begin(), load.issues.end(), [&](const ConfigIssue& i) { return i.field == field; });
  return it == load.issues.end() ? nullptr : &*it;
}

TEST(FirmwareConfigFile, ShippedFileLoadsAndMatchesTheCodeDefaults) {
  const ConfigLoad load = load_config_file(DRIFTLESS_DEFAULT_CONFIG);
  for (const auto& issue : load.issues) ADD_FAILURE() << format_issue(issue);
  ASSERT_TRUE(load.config.has_value());
  const UnitConfig defaults;
  const auto& c = *load.config;
  EXPECT_EQ(c.estimator.sample_rate_hz, defaults.estimator.sample_rate_hz);
  EXPECT_EQ(c.estimator.schedule.dwell_s, defaults.estimator.schedule.dwell_s);
  EXPECT_EQ(c.estimator.schedule.transit_s, defaults.estimator.schedule.transit_s);
  EXPECT_EQ(c.estimator.schedule.settle_s, defaults.estimator.schedule.settle_s);
  EXPECT_NEAR(c.estimator.schedule.amplitude_rad, defaults.estimator.schedule.amplitude_rad, 1e-15);
  EXPECT_EQ(c.estimator.gyro.noise_density, defaults.estimator.gyro.noise_density);
  EXPECT_EQ(c.estimator.gyro.bias_random_walk, defaults.estimator.gyro.bias_random_walk);
  EXPECT_EQ(c.estimator.accel.noise_density, defaults.estimator.accel.noise_density);
  EXPECT_EQ(c.estimator.accel.initial_sigma, defaults.estimator.accel.initial_sigma);
  EXPECT_EQ(c.estimator.geometry.axis[0], defaults.estimator.geometry.axis[0]);
  EXPECT_EQ(c.estimator.geometry.axis[1], defaults.estimator.geometry.axis[1]);
  EXPECT_NEAR(c.estimator.geometry.landing_sigma_rad, defaults.estimator.geometry.landing_sigma_rad, 1e-15);
  EXPECT_EQ(c.estimator.step_detector.time_constant_s, defaults.estimator.step_detector.time_constant_s);
  EXPECT_EQ(c.estimator.step_detector.threshold, defaults.estimator.step_detector.threshold);
  EXPECT_EQ(c.estimator.step_detector.widen, defaults.estimator.step_detector.widen);
  EXPECT_EQ(c.estimator.step_detector.widen_factor, defaults.estimator.step_detector.widen_factor);
  EXPECT_EQ(c.estimator.step_detector.run_uncalibrated, defaults.estimator.step_detector.run_uncalibrated);
  EXPECT_EQ(c.estimator.noise_tuning.enabled, defaults.estimator.noise_tuning.enabled);
  EXPECT_EQ(c.estimator.noise_tuning.cluster_s, defaults.estimator.noise_tuning.cluster_s);
  EXPECT_EQ(c.estimator.noise_tuning.min_pairs, defaults.estimator.noise_tuning.min_pairs);
  EXPECT_EQ(c.estimator.noise_tuning.memory_pairs, defaults.estimator.noise_tuning.memory_pairs);
  EXPECT_EQ(c.estimator.gyro.temperature_deadband_c, defaults.estimator.gyro.temperature_deadband_c);
  EXPECT_EQ(c.estimator.accel.temperature_deadband_c, defaults.estimator.accel.temperature_deadband_c);
  EXPECT_EQ(c.imu.address, defaults.imu.address);
  EXPECT_EQ(c.imu.dlpf_cfg, defaults.imu.dlpf_cfg);
  EXPECT_EQ(c.servo.channel, defaults.servo.channel);
  EXPECT_EQ(c.link.baud, defaults.link.baud);
  EXPECT_EQ(c.link.component_id, defaults.link.component_id);
}

TEST(FirmwareConfigFile, EmptyFileGivesTheDefaults) {
  const ConfigLoad load = load_config_text("", "empty.toml");
  ASSERT_TRUE(load.config.has_value());
  EXPECT_EQ(load.config->estimator.schedule.dwell_s, UnitConfig{}.estimator.schedule.dwell_s);
}

TEST(FirmwareConfigFile, UnknownKeyIsAnErrorWithItsLine) {
  const ConfigLoad load = load_config_text("sample_rate_hz = 200\n[schedule]\ndwel_s = 3\n", "typo.toml");
  EXPECT_FALSE(load.config.has_value());
  const ConfigIssue* issue = find_issue(load, "schedule.dwel_s");
  ASSERT_NE(issue, nullptr);
  EXPECT_EQ(issue->line, 3);
  EXPECT_EQ(format_issue(*issue).rfind("typo.toml:3: schedule.dwel_s: unknown key", 0), 0u) << format_issue(*issue);
}

TEST(FirmwareConfigFile, WrongTypesAreNamed) {
  const ConfigLoad load = load_config_text("[geometry]\naxis1 = [0, 1]\n[imu]\ndlpf_cfg = 2.5\nread_mode = \"dma\"\n[servo]\ncut_pulse_at_rest = 1\n", "t.toml");
  EXPECT_FALSE(load.config.has_value());
  ASSERT_NE(find_issue(load, "geometry.axis1"), nullptr);
  EXPECT_EQ(find_issue(load, "geometry.axis1")->line, 2);
  ASSERT_NE(find_issue(load, "imu.dlpf_cfg"), nullptr);
  ASSERT_NE(find_issue(load, "imu.read_mode"), nullptr);
  EXPECT_EQ(find_issue(load, "imu.read_mode")->line, 5);
  ASSERT_NE(find_issue(load, "servo.cut_pulse_at_rest"), nullptr);
}

TEST(FirmwareConfigFile, SyntaxErrorGivesTheLine) {
  const ConfigLoad load = load_config_text("[schedule]\ndwell_s = \n", "bad.toml");
  EXPECT_FALSE(load.config.has_value());
  ASSERT_EQ(load.issues.size(), 1u);
  EXPECT_EQ(load.issues[0].line, 2);
  EXPECT_EQ(load.issues[0].field, "(syntax)");
}

TEST(FirmwareConfigFile, EstimatorValidationErrorsPointAtTheFileLine) {
  const ConfigLoad load = load_config_text("[schedule]\nsettle_s = 1.0\ndwell_s = 0.8\n", "s.toml");
  EXPECT_FALSE(load.config.has_value());
  const ConfigIssue* issue = find_issue(load, "schedule.dwell_s");
  ASSERT_NE(issue, nullptr);
  EXPECT_EQ(issue->line, 3);

  const ConfigLoad parallel = load_config_text("[geometry]\naxis1 = [0, 0, 1]\naxis2 = [0, 0, 1]\n", "p.toml");
  ASSERT_NE(find_issue(parallel, "geometry.axis2"), nullptr);
  EXPECT_EQ(find_issue(parallel, "geometry.axis2")->line, 3);

  const ConfigLoad amplitude = load_config_text("[schedule]\namplitude_deg = -5\n", "a.toml");
  ASSERT_NE(find_issue(amplitude, "schedule.amplitude_deg"), nullptr);
  EXPECT_EQ(find_issue(amplitude, "schedule.amplitude_deg")->line, 2);

  for (const char* text : {"[geometry]\nlanding_sigma_deg = -0.1\n", "[geometry]\nlanding_sigma_deg = 5\n"}) {
    const ConfigLoad landing = load_config_text(text, "l.toml");
    EXPECT_FALSE(landing.config.has_value()) << text;
    ASSERT_NE(find_issue(landing, "geometry.landing_sigma_deg"), nullptr) << text;
    EXPECT_EQ(find_issue(landing, "geometry.landing_sigma_deg")->line, 2);
  }
}

TEST(FirmwareConfigFile, SampleRateMustBeOneTheChipMakes) {
  EXPECT_TRUE(load_config_text("sample_rate_hz = 250\n", "r.toml").config.has_value());
  EXPECT_TRUE(load_config_text("sample_rate_hz = 1000\n", "r.toml").config.has_value());
  const ConfigLoad odd = load_config_text("sample_rate_hz = 300\n", "r.toml");
  ASSERT_NE(find_issue(odd, "sample_rate_hz"), nullptr);
  EXPECT_EQ(find_issue(odd, "sample_rate_hz")->line, 1);
}

TEST(FirmwareConfigFile, AmplitudeIsReadInDegrees) {
  const ConfigLoad load = load_config_text("[schedule]\namplitude_deg = 45\n", "a.toml");
  ASSERT_TRUE(load.config.has_value());
  EXPECT_NEAR(load.config->estimator.schedule.amplitude_rad, 0.7853981633974483, 1e-15);
}

TEST(FirmwareConfigFile, TheStepDetectorIsReadAndAnImpossibleThresholdNamed) {
  const ConfigLoad load = load_config_text("[step_detector]\nthreshold = 50\nwiden = false\n", "s.toml");
  ASSERT_TRUE(load.config.has_value());
  EXPECT_EQ(load.config->estimator.step_detector.threshold, 50.0);
  EXPECT_FALSE(load.config->estimator.step_detector.widen);
  const ConfigLoad bad = load_config_text("[step_detector]\nthreshold = 0.5\n", "s.toml");
  EXPECT_FALSE(bad.config.has_value());
  ASSERT_FALSE(bad.issues.empty());
  EXPECT_NE(format_issue(bad.issues.front()).find("threshold"), std::string::npos) << format_issue(bad.issues.front());
}

TEST(FirmwareConfigFile, TheNoiseTuningIsReadAndAClusterThatCannotFitNamed) {
  const ConfigLoad load = load_config_text("[noise_tuning]\nenabled = false\nmin_pairs = 50\n[gyro]\ntemperature_deadband_c = 0\n", "n.toml");
  ASSERT_TRUE(load.config.has_value());
  EXPECT_FALSE(load.config->estimator.noise_tuning.enabled);
  EXPECT_EQ(load.config->estimator.noise_tuning.min_pairs, 50u);
  EXPECT_EQ(load.config->estimator.gyro.temperature_deadband_c, 0.0);
  // Two clusters of 3 s do not fit in a dwell's 4 settled seconds.
  const ConfigLoad bad = load_config_text("[noise_tuning]\ncluster_s = 3\n", "n.toml");
  EXPECT_FALSE(bad.config.has_value());
  ASSERT_FALSE(bad.issues.empty());
  EXPECT_NE(format_issue(bad.issues.front()).find("noise_tuning.cluster_s"), std::string::npos) << format_issue(bad.issues.front());
  const ConfigLoad negative = load_config_text("[accel]\ntemperature_deadband_c = -1\n", "n.toml");
  EXPECT_FALSE(negative.config.has_value());
}

TEST(FirmwareConfigFile, LandingSigmaIsReadInDegreesAndZeroTurnsItOff) {
  const ConfigLoad load = load_config_text("[geometry]\nlanding_sigma_deg = 0.5\n", "l.toml");
  ASSERT_TRUE(load.config.has_value());
  EXPECT_NEAR(load.config->estimator.geometry.landing_sigma_rad, 0.5 * 0.017453292519943295, 1e-15);
  const ConfigLoad absent = load_config_text("[geometry]\naxis1 = [0, 0, 1]\n", "l.toml");
  ASSERT_TRUE(absent.config.has_value());
  EXPECT_EQ(absent.config->estimator.geometry.landing_sigma_rad, UnitConfig{}.estimator.geometry.landing_sigma_rad);
  const ConfigLoad off = load_config_text("[geometry]\nlanding_sigma_deg = 0\n", "l.toml");
  ASSERT_TRUE(off.config.has_value());
  EXPECT_EQ(off.config->estimator.geometry.landing_sigma_rad, 0.0);
}

// TOML can spell inf and nan; no field of the file means either, and a number that is finite but
// beyond any sensor would make the filter's products overflow (1e300 squared) or the stream's
// decimations leave the integers (a bias message every 1e302 samples).
TEST(FirmwareConfigFile, NonFiniteAndImpossibleNumbersAreRefusedWithTheirLine) {
  const ConfigLoad non_finite = load_config_text("[schedule]\ndwell_s = inf\n[geometry]\naxis1 = [1.0, nan, 0.0]\n", "u.toml");
  ASSERT_FALSE(non_finite.config.has_value());
  const ConfigIssue* dwell = find_issue(non_finite, "schedule.dwell_s");
  ASSERT_NE(dwell, nullptr);
  EXPECT_EQ(dwell->line, 2);
  EXPECT_NE(dwell->message.find("finite"), std::string::npos) << dwell->message;
  EXPECT_NE(find_issue(non_finite, "geometry.axis1"), nullptr);

  const ConfigLoad huge = load_config_text(
      "[gyro]\nnoise_density1 = 1e300\nbias_random_walk2 = 1e300\n[accel]\ninitial_sigma = 1e300\nnoise_density2 = 1e-300\n"
      "[link]\nbias_rate_hz = 1e-300\nstatus_rate_hz = 1e-300\n",
      "u.toml");
  ASSERT_FALSE(huge.config.has_value());
  for (const char* field : {"gyro.noise_density1", "gyro.bias_random_walk2", "accel.initial_sigma", "accel.noise_density2",
                            "link.bias_rate_hz", "link.status_rate_hz"}) {
    const ConfigIssue* issue = find_issue(huge, field);
    ASSERT_NE(issue, nullptr) << field;
    EXPECT_GT(issue->line, 0) << field;
  }
  EXPECT_NE(find_issue(huge, "gyro.noise_density1")->message.find("rad/s"), std::string::npos);
  EXPECT_NE(find_issue(huge, "accel.initial_sigma")->message.find("m/s²"), std::string::npos);

  // The bounds themselves are accepted.
  const ConfigLoad at_bounds = load_config_text(
      "[gyro]\nnoise_density1 = 34.9\ninitial_sigma = 34.9\n[accel]\nnoise_density2 = 1e-10\n[link]\nbias_rate_hz = 0.01\n"
      "status_rate_hz = 0.01\n",
      "u.toml");
  for (const auto& issue : at_bounds.issues) ADD_FAILURE() << format_issue(issue);
}

TEST(FirmwareConfigFile, MissingFileIsAClearError) {
  const ConfigLoad load = load_config_file("/nonexistent/driftless.toml");
  EXPECT_FALSE(load.config.has_value());
  ASSERT_EQ(load.issues.size(), 1u);
  EXPECT_NE(format_issue(load.issues[0]).find("cannot be read"), std::string::npos);
}

TEST(FirmwareConfigFile, TheSigningKeyFileIsReadBesideTheConfigurationAndRefusedWhenWrong) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "driftless_signing_key_test";
  std::filesystem::create_directories(dir);
  const std::string key_hex = "00112233445566778899aabbccddeeff0123456789abcdef0011223344556677";
  std::ofstream(dir / "unit.key") << "# made for the test\n" << key_hex << "\n";
  std::ofstream(dir / "short.key") << "0011\n";
  const std::string config_path = (dir / "unit.toml").string();

  const ConfigLoad load = load_config_text("[link]\nsigning_key_file = \"unit.key\"\nsigning_link_id = 4\n", config_path);
  ASSERT_TRUE(load.config.has_value()) << (load.issues.empty() ? "" : format_issue(load.issues[0]));
  ASSERT_TRUE(load.config->link.signing_key.has_value());
  EXPECT_EQ(*load.config->link.signing_key, *mav::parse_signing_key_hex(key_hex));
  EXPECT_EQ(load.config->link.signing_link_id, 4);
  EXPECT_FALSE(load.config->link.accept_unsigned_commands.has_value());

  const ConfigLoad missing = load_config_text("[link]\nbaud = 115200\nsigning_key_file = \"absent.key\"\n", config_path);
  EXPECT_FALSE(missing.config.has_value());
  const ConfigIssue* issue = find_issue(missing, "link.signing_key_file");
  ASSERT_NE(issue, nullptr);
  EXPECT_EQ(issue->line, 3);
  EXPECT_NE(issue->message.find("cannot read the signing key file"), std::string::npos) << issue->message;

  const ConfigLoad short_key = load_config_text("[link]\nsigning_key_file = \"short.key\"\n", config_path);
  ASSERT_NE(find_issue(short_key, "link.signing_key_file"), nullptr);
  EXPECT_NE(find_issue(short_key, "link.signing_key_file")->message.find("64 hexadecimal digits expected, the line has 4"),
            std::string::npos);

  const ConfigLoad accept = load_config_text("[link]\naccept_unsigned_commands = true\n", config_path);
  ASSERT_TRUE(accept.config.has_value());
  EXPECT_EQ(accept.config->link.accept_unsigned_commands, std::optional<bool>(true));
  std::filesystem::remove_all(dir);
}

TEST(FirmwareConfigFile, ASigningKeyTextHoldsExactlyOneKeyLine) {
  EXPECT_TRUE(parse_signing_key_text("\n# comment\n  00112233445566778899aabbccddeeff0123456789abcdef0011223344556677  \r\n").key);
  EXPECT_NE(parse_signing_key_text("").error.find("holds no key"), std::string::npos);
  EXPECT_NE(parse_signing_key_text("00112233445566778899aabbccddeeff0123456789abcdef0011223344556677\n"
                                   "00112233445566778899aabbccddeeff0123456789abcdef0011223344556677\n")
                .error.find("more than one"),
            std::string::npos);
  EXPECT_NE(parse_signing_key_text(std::string(64, '0')).error.find("not all zero"), std::string::npos);
}

}  // namespace
}  // namespace driftless::fw
