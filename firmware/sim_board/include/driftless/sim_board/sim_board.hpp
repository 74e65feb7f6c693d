#pragma once
// The one place that turns a simulated unit into a board for the superloop. The unit is built as
// the unit configuration describes it: the same servo axes and mountings, the same I2C addresses of
// the two MPU6050s and the PCA9685, the same servo channels. The program, the bench, the
// calibration runs, the tests and the benchmarks all compose the simulated unit here, so none of
// them relies on two sets of defaults agreeing.
//
// Ground truth leaves the simulation only through truth sinks: to tests, the bench, the --truth
// writer and the program's end-of-run summary, never to the loop.
#include <array>
#include <functional>
#include <vector>

#include "driftless/firmware/board.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "driftless/sim_hal/sim_unit.hpp"

namespace driftless::fw {
class Superloop;
}

namespace driftless::simboard {

using TruthSink = std::function<void(const sim::TruthSample&)>;

// `unit` (a scenario's unit: world, errors, faults) with the geometry, addresses and channels of
// `config`.
sim::SimUnitConfig configured_unit(sim::SimUnitConfig unit, const fw::UnitConfig& config);

class SimBoard {
 public:
  // `seed` draws the run (noise, in-run walks, servo repeatability); unit.unit_seed, when set, the
  // unit's fixed errors (see sim::SimUnitConfig). `rewire`, if given, changes the composed unit
  // before it is built: a test that wires the unit differently from its configuration (a chip at
  // an address the firmware does not expect) says so here.
  SimBoard(const sim::SimUnitConfig& unit, const fw::UnitConfig& config, std::uint64_t seed,
           const std::function<void(sim::SimUnitConfig&)>& rewire = {});
  SimBoard(const SimBoard&) = delete;
  SimBoard& operator=(const SimBoard&) = delete;

  // What the loop gets: the bus, the clock, both data-ready lines and `link` (null: no stream).
  fw::Board board(hal::ByteStream* link = nullptr);

  sim::SimUnit& unit() { return unit_; }
  const sim::SimUnit& unit() const { return unit_; }

  // Every truth sample (at sensor 1's sample instants) goes to each sink, in the order added. With
  // none, the unit keeps its bounded truth ring instead (sim::SimUnit::truth()).
  void add_truth_sink(TruthSink sink);

  // I2C traffic so far of sensor 1, sensor 2 and the PWM chip, at their configured addresses.
  std::array<sim::I2cDeviceStats, 3> chip_traffic() const;

  // Iterates `loop` until the unit's clock reaches `end`.
  void run_until(fw::Superloop& loop, hal::TimeNs end);

 private:
  sim::SimUnit unit_;
  std::vector<TruthSink> sinks_;
};

}  // namespace driftless::simboard
