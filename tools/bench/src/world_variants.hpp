#pragma once
// The error-source experiments: the datasheet world with one error term switched off, to find
// which term dominates a residual (measured, not guessed).
#include <span>
#include <string_view>

#include "driftless/sim_hal/sim_unit.hpp"

namespace driftless::bench {

struct WorldVariant {
  std::string_view key;
  std::string_view description;
};

std::span<const WorldVariant> world_variants();
// Applies one variant, or several joined by '+' (e.g. "same_sample_instants+no_airframe_vibration"),
// to the unit and its world. False for an unknown key.
bool apply_variant(std::string_view key, sim::SimUnitConfig& unit);

}  // namespace driftless::bench
