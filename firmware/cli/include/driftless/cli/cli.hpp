#pragma once
// What every driftless program does with its command line and its exit, in one place: parse with
// CLI11, answer --help, refuse a bad command line with exit status 2, and end a run early with a
// message and a documented status. A program's main() is then a short list of named steps.
#include <CLI/CLI.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace driftless::cli {

// The exit statuses the programs document.
inline constexpr int kSuccess = 0;
inline constexpr int kBadInput = 1;        // an input (file, device, stream) is unusable
inline constexpr int kBadCommandLine = 2;  // an option, or a file named by one, is refused
inline constexpr int kBadOutput = 3;       // an output could not be written

// Thrown by a step that cannot go on; run() prints it and returns its status. An empty message
// means the step has already said what is wrong.
struct Stop {
  int status = kBadInput;
  std::string message;
};

// Parses the command line. Empty: go on. Otherwise the status main() returns: 0 after --help or
// --version, kBadCommandLine after a parse error (CLI11's message is printed first).
std::optional<int> parse(CLI::App& app, int argc, const char* const* argv);

// Gives `app` the --version flag: "program 0.1.0 (commit 1a2b3c4d5e6f)" (version.hpp).
void add_version_flag(CLI::App& app, std::string_view program);

// A program's whole main(): `describe(app, settings)` declares its options, the command line is
// parsed, and `steps(settings)` runs (see run()).
template <typename Settings, typename Describe, typename Steps>
int run_main(std::string_view program, std::string description, int argc, const char* const* argv, Describe&& describe,
             Steps&& steps);

// "program: message" on standard error.
void report(std::string_view program, std::string_view message);

// Runs main()'s steps and returns their status; a Stop is printed as "program: message".
template <typename Steps>
int run(std::string_view program, Steps&& steps) {
  try {
    return steps();
  } catch (const Stop& stop) {
    if (!stop.message.empty()) report(program, stop.message);
    return stop.status;
  }
}

template <typename Settings, typename Describe, typename Steps>
int run_main(std::string_view program, std::string description, int argc, const char* const* argv, Describe&& describe,
             Steps&& steps) {
  Settings settings;
  CLI::App app{std::move(description)};
  // Every option's help shows its default value (an empty one shows nothing).
  app.option_defaults()->always_capture_default();
  describe(app, settings);
  for (CLI::Option* option : app.get_options()) {
    if (option->get_default_str() == "[]") option->default_str("");  // an empty list is no default worth showing
  }
  add_version_flag(app, program);
  if (const auto status = parse(app, argc, argv)) return *status;
  return run(program, [&] { return steps(settings); });
}

// "a, b, c", for help texts and errors that list the valid choices.
std::string join(std::span<const std::string_view> names);

}  // namespace driftless::cli
