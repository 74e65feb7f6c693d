#pragma once
// driftless-bench --faults: every fault the simulator injects, at a random moment of a lab run on
// each seed, with what the stream shows (docs/reliability.md, "The fault campaign"). Per run: the
// time from the fault to the first sign of it in the stream (an output flag or a health counter
// of DRIFTLESS_STATUS), whether the output was flagged, the time until the output is clean again
// for 10 s, the longest gap between output samples, and how far the bias estimates are from the
// truth each filter should hold, in σ, at the end (10 min after the fault).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace driftless::bench {

struct FaultCampaignSettings {
  std::vector<std::string> kinds;  // simulator fault names, and "none" for runs without a fault
  int seeds = 5;
  std::uint64_t first_seed = 1;
  int jobs = 2;
};

struct FaultRun {
  std::string kind;
  std::uint64_t seed = 0;
  int target = 0;  // 0, 1 or sim::kBothTargets (bus-wide kinds: 0)
  double fault_at_s = 0.0;
  std::optional<double> detected_after_s;  // first flag or counter after the fault
  bool output_flagged = false;             // an output flag (not only a counter) showed it
  bool counted = false;                    // a DRIFTLESS_STATUS counter rose
  std::optional<double> clean_after_s;     // output clean for 10 s from this long after the fault
  double longest_gap_s = 0.0;              // between output samples, from the fault on
  double worst_bias_sigmas = 0.0;          // max |estimate − truth| / σ over every bias state, at the end
  std::string error;
};

std::vector<FaultRun> run_fault_campaign(const FaultCampaignSettings& settings);
std::string fault_campaign_markdown(const FaultCampaignSettings& settings, const std::vector<FaultRun>& runs,
                                    const std::string& command);
// The kinds the campaign knows (bus_hang is not one: it blocks real time, the program's loop
// deadline handles it, ToolsWatchdog tests it).
std::vector<std::string> fault_campaign_kinds();

}  // namespace driftless::bench
