#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "layout.hpp"

namespace driftless::mavgen {

// Writes the dialect header for the layout; sources are listed in its banner.
void write_header(std::ostream& out, const Layout& layout, const std::vector<std::string>& sources);

}  // namespace driftless::mavgen
