#pragma once
// Runs the real superloop on a simulated unit for firmware tests, the unit composed by the one
// simulated-board builder (simboard::SimBoard) from the same configuration the loop gets.
#include <functional>
#include <memory>
#include <vector>

#include "driftless/firmware/superloop.hpp"
#include "driftless/sim_board/sim_board.hpp"
#include "driftless/sim_hal/scenarios.hpp"

namespace driftless::test {

struct SimRun : fw::SampleObserver {
  fw::UnitConfig config;
  simboard::SimBoard board;
  sim::SimUnit& unit;
  std::unique_ptr<fw::Superloop> loop;
  std::vector<fw::StreamSample> samples;
  std::vector<est::EstimatorOutput> outputs;
  bool keep_samples = false;

  // `rewire`: wire the unit differently from `unit_settings` (see simboard::SimBoard).
  SimRun(const sim::SimUnitConfig& unit_config, const fw::UnitConfig& unit_settings, std::uint64_t seed,
         hal::ByteStream* link = nullptr, const std::function<void(sim::SimUnitConfig&)>& rewire = {})
      : config(unit_settings), board(unit_config, unit_settings, seed, rewire), unit(board.unit()) {
    loop = std::make_unique<fw::Superloop>(board.board(link), config);
    loop->set_observer(this);
  }

  static sim::SimUnitConfig scenario(const char* name, sim::UnitPreset preset) { return sim::make_scenario(name, preset)->unit; }

  bool start() {
    std::string error;
    const bool ok = loop->start(error);
    if (!ok) last_error = error;
    return ok;
  }
  void run_for(double seconds) { board.run_until(*loop, unit.clock().now() + hal::from_seconds(seconds)); }
  void on_sample(const fw::StreamSample& s, const fw::UnitEstimatorOutput& out) override {
    if (!keep_samples) return;
    samples.push_back(s);
    outputs.push_back(out);
  }
  std::string last_error;
};

}  // namespace driftless::test
