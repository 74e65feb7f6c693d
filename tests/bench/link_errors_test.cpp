// driftless-bench --link-errors on a short stream: the forced damage that CRC-16 cannot see gets
// through without the key and never with it, and random bit errors lose exactly the frames they
// hit, accepting none that was not sent.
#include <gtest/gtest.h>

#include "link_errors.hpp"

namespace driftless::bench {
namespace {

TEST(BenchLinkErrors, TheSignatureStopsWhatTheCrcLetsThrough) {
  LinkErrorSettings settings;
  settings.bit_error_rates = {1e-4};
  settings.seeds = 1;
  settings.duration_s = 20.0;
  settings.jobs = 1;
  const std::vector<LinkErrorRow> rows = measure_link_errors(settings);
  ASSERT_EQ(rows.size(), 4u);  // {BER 1e-4, forced} x {unsigned, signed}
  for (const LinkErrorRow& r : rows) {
    SCOPED_TRACE(r.condition + (r.signed_stream ? " signed" : " unsigned"));
    EXPECT_GT(r.frames_sent, 7000u);
    EXPECT_GT(r.frames_damaged, 50u);
    EXPECT_EQ(r.frames_as_sent + r.frames_damaged, r.frames_sent);  // nothing lost but what was hit
  }
  EXPECT_EQ(rows[0].accepted_different, 0u);
  EXPECT_GT(rows[0].bits_flipped, 0u);
  EXPECT_EQ(rows[1].accepted_different, rows[1].frames_damaged);  // CRC-16 alone: every forced one through
  EXPECT_EQ(rows[2].accepted_different, 0u);
  EXPECT_GT(rows[2].signature_errors, 0u);  // bits flipped inside a signature
  EXPECT_EQ(rows[3].accepted_different, 0u);
  EXPECT_EQ(rows[3].signature_errors, rows[3].frames_damaged);
  const std::string md = link_errors_markdown(settings, rows, "driftless-bench --link-errors 1e-4");
  EXPECT_NE(md.find("| BER 1e-04 | signed, read with the key |"), std::string::npos) << md;
}

}  // namespace
}  // namespace driftless::bench
