#pragma once
// The step every program that reads the unit's configuration begins with.
#include <string>
#include <string_view>

#include "driftless/firmware/unit_config.hpp"

namespace driftless::cli {

// The configuration file at `path`, or the firmware's built-in defaults when `path` is empty,
// checked the same way. Every problem is printed as "program: file:line: key: reason"; with any,
// throws Stop{kBadCommandLine} naming the file.
fw::UnitConfig unit_config_or_stop(std::string_view program, const std::string& path);

}  // namespace driftless::cli
