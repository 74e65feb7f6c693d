#include "driftless/cli/cli.hpp"

#include "driftless/cli/version.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace driftless::cli {

std::optional<int> parse(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadCommandLine;
  }
  return std::nullopt;
}

void add_version_flag(CLI::App& app, std::string_view program) {
  app.set_version_flag("--version", fmt::format("{} {}", program, build_version()),
                       "print the version and the git commit it was built from, then exit");
}

void report(std::string_view program, std::string_view message) {
  std::fputs(fmt::format("{}: {}\n", program, message).c_str(), stderr);
}

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

}  // namespace driftless::cli
