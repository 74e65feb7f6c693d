// The link budget in words, as the program prints it when it refuses a configuration.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "driftless/firmware/link_report.hpp"
#include "driftless/mavlink/dialect.hpp"

namespace driftless::fw {
namespace {

TEST(FirmwareLinkReport, DescriptionSaysWhatWouldFit) {
  const std::array<mav::Stream, 1> streams{{{&mav::msg::DriftlessRawSample::info, 200.0}}};
  const std::string text = describe_link_budget(streams, 115200);
  EXPECT_NE(text.find("DRIFTLESS_RAW_SAMPLE"), std::string::npos) << text;
  EXPECT_NE(text.find("does not fit"), std::string::npos) << text;
  EXPECT_NE(text.find("up to 110.3 Hz"), std::string::npos) << text;
  EXPECT_NE(text.find("208889 baud"), std::string::npos) << text;  // 18800 B/s * 10 / 0.9
  EXPECT_NE(describe_link_budget(streams, 460800).find(": fits\n"), std::string::npos);
}

}  // namespace
}  // namespace driftless::fw
