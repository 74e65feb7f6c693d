// driftless-bench --faults: the table says per kind how many runs were detected, flagged, clean
// again and within 3σ, from the runs it is given.
#include <gtest/gtest.h>

#include "fault_campaign.hpp"

namespace driftless::bench {
namespace {

TEST(BenchFaultCampaign, TheTableCountsWhatEachRunShowed) {
  FaultCampaignSettings settings;
  settings.kinds = {"none", "stuck_data"};
  settings.seeds = 2;
  std::vector<FaultRun> runs(4);
  runs[0].kind = runs[1].kind = "none";
  runs[0].worst_bias_sigmas = 1.0;
  runs[1].worst_bias_sigmas = 2.0;
  runs[2].kind = runs[3].kind = "stuck_data";
  runs[2].detected_after_s = 0.01;
  runs[2].output_flagged = true;
  runs[2].clean_after_s = 0.5;
  runs[2].longest_gap_s = 0.02;
  runs[2].worst_bias_sigmas = 2.5;
  runs[3].detected_after_s = 0.03;
  runs[3].worst_bias_sigmas = 4.0;
  const std::string md = fault_campaign_markdown(settings, runs, "driftless-bench --faults none,stuck_data");
  EXPECT_NE(md.find("| none | 2 | – | 0 | – / – | 0 | – / – | 0.00 | 2 | 2.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| stuck_data | 2 | 2 / 0 / 0 | 2 | 0.03 / 0.03 | 1 | 0.50 / 0.50 | 0.02 | 1 | 4.0 |"), std::string::npos) << md;
  EXPECT_EQ(fault_campaign_kinds().front(), "none");
}

}  // namespace
}  // namespace driftless::bench
