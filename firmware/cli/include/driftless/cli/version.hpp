#pragma once
// The version every program prints for --version: the project version and the git commit the build
// came from ("0.1.0 (commit 1a2b3c4d5e6f)", "... with local changes" when tracked files differed
// from that commit, "unknown" outside a clone). Written at build time by cmake/version-stamp.cmake.
#include <string_view>

namespace driftless::cli {

std::string_view build_version();

}  // namespace driftless::cli
