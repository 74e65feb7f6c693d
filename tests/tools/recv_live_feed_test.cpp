// What the live page of driftless-recv --serve is fed: rates averaged into bins, bias estimates
// with their σ, each client from its own cursor, a unit restart as a new epoch, bounded
// histories, and the state the page shows (flags, calibration, converged, link counters).
#include <gtest/gtest.h>

#include <regex>

#include "live_feed.hpp"
#include "serve_address.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

// The first number after "key": in `json` (the feed writes no spaces).
double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\":(-?[0-9.eE+-]+)"))) return std::nan("");
  return std::stod(m[1].str());
}

// The array after "key": as text, brackets included (for flat arrays).
std::string json_array(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":[");
  if (at == std::string::npos) return "";
  const auto open = json.find('[', at);
  int depth = 0;
  for (std::size_t k = open; k < json.size(); ++k) {
    if (json[k] == '[') ++depth;
    if (json[k] == ']' && --depth == 0) return json.substr(open, k - open + 1);
  }
  return "";
}

run::CorrectedRow corrected_at(double t_s, double gyro_x_radps, std::uint16_t flags = 0) {
  run::CorrectedRow row;
  row.t_s = t_s;
  row.gyro_radps = {gyro_x_radps, 0.0, 0.0};
  row.accel_mps2 = {0.0, 0.0, 9.8};
  row.flags = flags;
  return row;
}

run::BiasRow bias_at(double t_s, double gyro_sigma_radps, double accel_sigma_mps2) {
  run::BiasRow row;
  row.t_s = t_s;
  row.gyro_bias_radps = {{{1e-3, 0.0, 0.0}, {0.0, -2e-3, 0.0}}};
  row.accel_bias_mps2 = {{{0.01, 0.0, 0.0}, {0.0, 0.0, -0.02}}};
  for (auto& s : row.gyro_sigma_radps) s = {gyro_sigma_radps, gyro_sigma_radps, gyro_sigma_radps};
  for (auto& s : row.accel_sigma_mps2) s = {accel_sigma_mps2, accel_sigma_mps2, accel_sigma_mps2};
  return row;
}

TEST(ToolsRecvLiveFeed, RatesAreBinMeansInDegreesPerSecondAndEachClientGetsOnlyNews) {
  recv::LiveFeed feed("/dev/pts/3");
  // 200 Hz for 0.1 s: bins of 40 ms hold 8 rows each; the value ramps so a mean is checkable.
  for (int k = 0; k < 20; ++k) feed.corrected(corrected_at(1.0 + 0.005 * k, 0.001 * k));
  recv::LiveCursor cursor;
  const std::string first = feed.update_json(cursor);
  // Two closed bins (rows 0-7, 8-15); the third is still open.
  EXPECT_EQ(json_array(first, "t_s"), "[1.0175,1.0575]") << first;
  const std::string gyro = json_array(first, "gyro_dps");
  const double mean_rad = 0.001 * 3.5;  // rows 0..7
  EXPECT_NEAR(std::stod(gyro.substr(2)), mean_rad * 180.0 / 3.141592653589793, 1e-6) << gyro;

  // Nothing new: the same client gets empty columns, a second client the whole history.
  const std::string again = feed.update_json(cursor);
  EXPECT_EQ(json_array(again, "t_s"), "[]") << again;
  recv::LiveCursor late;
  EXPECT_EQ(json_array(feed.update_json(late), "t_s"), "[1.0175,1.0575]");

  // The end of the stream closes the open bin and says why it ended.
  feed.end("end of tlog (42 records)");
  const std::string last = feed.update_json(cursor);
  EXPECT_EQ(json_array(last, "t_s"), "[1.0875]") << last;
  EXPECT_NE(last.find("\"ended\":\"end of tlog (42 records)\""), std::string::npos) << last;
  EXPECT_NE(last.find("\"source\":\"/dev/pts/3\""), std::string::npos) << last;
}

TEST(ToolsRecvLiveFeed, ConvergedOnlyWhenEveryBiasSigmaIsBelowItsThreshold) {
  recv::LiveFeed feed("run.tlog");
  recv::LiveCursor cursor;
  EXPECT_NE(feed.update_json(cursor).find("\"converged\":false"), std::string::npos);
  constexpr double kRadpsPerDph = 3.141592653589793 / 180.0 / 3600.0;
  constexpr double kMps2PerMg = 9.80665e-3;
  feed.bias(bias_at(10.0, 50.0 * kRadpsPerDph, 0.1 * kMps2PerMg));  // the gyros not yet
  std::string json = feed.update_json(cursor);
  EXPECT_NE(json.find("\"converged\":false"), std::string::npos) << json;
  EXPECT_NEAR(json_number(json, "largest_gyro_sigma_dph"), 50.0, 1e-4);
  feed.bias(bias_at(20.0, 3.0 * kRadpsPerDph, 2.0 * kMps2PerMg));  // the accelerometers not yet
  EXPECT_NE(feed.update_json(cursor).find("\"converged\":false"), std::string::npos);
  feed.bias(bias_at(30.0, 3.0 * kRadpsPerDph, 0.1 * kMps2PerMg));
  json = feed.update_json(cursor);
  EXPECT_NE(json.find("\"converged\":true"), std::string::npos) << json;
  // The estimates in the page's units, sensor 1 then sensor 2: 1e-3 rad/s is 206.26 °/h.
  EXPECT_NE(json.find("\"gyro_bias_dph\":[[206.2648],[0],[0],[0],[-412.5296],[0]]"), std::string::npos) << json;
}

TEST(ToolsRecvLiveFeed, BiasesAreThinnedToTheirSpacingAndHistoriesAreBounded) {
  recv::LiveFeedLimits limits;
  limits.bias_points = 5;
  limits.rate_points = 3;
  recv::LiveFeed feed("x", limits);
  for (int k = 0; k < 100; ++k) feed.bias(bias_at(0.125 * k, 1e-5, 1e-4));  // 8 Hz: one in four kept
  for (int k = 0; k < 200; ++k) feed.corrected(corrected_at(0.005 * k, 0.0));
  recv::LiveCursor cursor;
  const std::string json = feed.update_json(cursor);
  const std::string bias_t = json_array(json.substr(json.find("\"biases\"")), "t_s");
  EXPECT_EQ(bias_t, "[10,10.5,11,11.5,12]") << json;  // the newest five, 0.5 s apart
  const std::string rate_t = json_array(json, "t_s");
  EXPECT_EQ(std::count(rate_t.begin(), rate_t.end(), ','), 2) << json;  // three rate points
}

TEST(ToolsRecvLiveFeed, AUnitRestartStartsANewEpoch) {
  recv::LiveFeed feed("x");
  for (int k = 0; k < 40; ++k) feed.corrected(corrected_at(100.0 + 0.005 * k, 0.0));
  recv::LiveCursor cursor;
  const std::string before = feed.update_json(cursor);
  EXPECT_EQ(json_number(before, "epoch"), 0.0);
  for (int k = 0; k < 40; ++k) feed.corrected(corrected_at(0.005 * k, 0.0));  // the unit's clock went back
  const std::string after = feed.update_json(cursor);
  EXPECT_EQ(json_number(after, "epoch"), 1.0) << after;
  const std::string t = json_array(after, "t_s");
  EXPECT_EQ(t.find("100"), std::string::npos) << t;  // nothing of the old run
  EXPECT_NE(t, "[]") << t;
}

// After a restart seen first in a bias row, the next corrected row is no second restart.
TEST(ToolsRecvLiveFeed, ARestartSeenFirstInTheBiasRowsIsOneRestart) {
  recv::LiveFeed feed("x");
  feed.bias(bias_at(100.0, 1e-5, 1e-4));
  for (int k = 0; k < 20; ++k) feed.corrected(corrected_at(100.0 + 0.005 * k, 0.0));
  feed.bias(bias_at(0.5, 1e-5, 1e-4));  // the unit's clock went back
  for (int k = 0; k < 20; ++k) feed.corrected(corrected_at(0.5 + 0.005 * k, 0.0));
  recv::LiveCursor cursor;
  const std::string json = feed.update_json(cursor);
  EXPECT_EQ(json_number(json, "epoch"), 1.0) << json;
  EXPECT_EQ(json_array(json.substr(json.find("\"biases\"")), "t_s"), "[0.5]") << json;
}

TEST(ToolsRecvLiveFeed, StateNamesFlagsCalibrationAndLinkCountersAndEscapesText) {
  recv::LiveFeed feed("odd \"name\"\\\n.tlog");
  feed.corrected(corrected_at(1.0, 0.0, est::output_flags::degraded | est::output_flags::sensor1_used));
  SyntheticStream s = make_stream(400, 2);
  class NoRows final : public run::RowSink {
   public:
    void corrected(const run::CorrectedRow&) override {}
    void bias(const run::BiasRow&) override {}
    void raw(const run::RawRow&) override {}
  } sink;
  run::StreamRows rows(sink);
  mav::Parser parser;
  for (const auto& frame : s.frames) parser.feed(frame.bytes, [&](const mav::Frame& f) { rows.on_frame(f); });
  feed.link(parser.stats(), rows);
  recv::LiveCursor cursor;
  const std::string json = feed.update_json(cursor);
  EXPECT_NE(json.find("\"source\":\"odd \\\"name\\\"\\\\\\u000a.tlog\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"flags\":\"DEGRADED\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"degraded_rows\":1"), std::string::npos) << json;
  EXPECT_EQ(json_number(json, "frames"), static_cast<double>(parser.stats().frames_ok)) << json;
  EXPECT_NE(json.find(s.status.back().calibration_id == 0 ? "\"calibration\":\"uncalibrated\"" : "\"calibration\":\""),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"i2c_errors\":[0,0]"), std::string::npos) << json;
}

TEST(ToolsRecvServeAddress, LoopbackUnlessAnAddressIsNamedAndReadableRefusals) {
  std::string error;
  auto a = recv::parse_serve_address("8080", error);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->host, "127.0.0.1");
  EXPECT_EQ(a->port, 8080);
  a = recv::parse_serve_address("0.0.0.0:80", error);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->host, "0.0.0.0");
  a = recv::parse_serve_address("[::1]:0", error);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->host, "::1");
  EXPECT_EQ(a->port, 0);
  for (const char* bad : {"", "http", "65536", "-1", ":8080", "host:", "8080x", "a b:1"}) {
    error.clear();
    EXPECT_FALSE(recv::parse_serve_address(bad, error)) << bad;
    EXPECT_NE(error.find(bad), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace driftless::tools_test
