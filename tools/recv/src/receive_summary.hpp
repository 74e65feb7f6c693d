#pragma once
// The report driftless-recv prints when it ends: frames per message, everything the parser
// rejected or could not account for, and what was written.
#include <string>

#include "driftless/mavlink/parser.hpp"
#include "driftless/runfiles/stream_rows.hpp"

namespace driftless::recv {

// One "  label    count" line of the summary.
void summary_line(std::string& text, const char* label, unsigned long long value);

[[nodiscard]] std::string receive_summary(const mav::ParserStats& stats, const run::StreamRowCounts& counts);

}  // namespace driftless::recv
