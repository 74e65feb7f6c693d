// driftless_mavgen: MAVLink XML definitions -> C++ dialect header.
//
//   driftless_mavgen --output dialect.hpp [--include-override common.xml=path/to/subset.xml] dialect.xml
//
// The override lets our own build resolve <include>common.xml</include> with the file holding
// only the standard messages we use, while the XML we publish includes the real common.xml.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "definitions.hpp"
#include "header_writer.hpp"
#include "layout.hpp"

namespace {

constexpr const char* usage =
    "usage: driftless_mavgen --output FILE [--include-override NAME=PATH]... DIALECT.xml\n";

struct Arguments {
  std::string output;
  std::string dialect;
  driftless::mavgen::ReadOptions options;
};

Arguments parse_arguments(int argc, char** argv) {
  Arguments args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--output" && has_value) {
      args.output = argv[++i];
    } else if (arg == "--include-override" && has_value) {
      const std::string mapping = argv[++i];
      const auto eq = mapping.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == mapping.size()) {
        throw std::runtime_error("--include-override expects NAME=PATH, got '" + mapping + "'");
      }
      args.options.include_overrides[mapping.substr(0, eq)] = mapping.substr(eq + 1);
    } else if (!arg.empty() && arg[0] != '-' && args.dialect.empty()) {
      args.dialect = arg;
    } else {
      throw std::runtime_error("unexpected argument '" + arg + "'");
    }
  }
  if (args.output.empty() || args.dialect.empty()) throw std::runtime_error("missing --output or dialect file");
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    args = parse_arguments(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "driftless_mavgen: " << e.what() << "\n" << usage;
    return 2;
  }
  try {
    const auto definitions = driftless::mavgen::read_definitions(args.dialect, args.options);
    const auto layout = driftless::mavgen::compute_layout(definitions);
    std::vector<std::string> sources;
    for (const std::string& file : definitions.files_read) {
      sources.push_back(std::filesystem::path(file).filename().string());
    }
    std::ostringstream text;
    driftless::mavgen::write_header(text, layout, sources);

    // Write to a temporary and rename, so an interrupted run never leaves a half header behind.
    const std::string temporary = args.output + ".tmp";
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot write " + temporary);
      out << text.str();
      if (!out) throw std::runtime_error("error writing " + temporary);
    }
    std::filesystem::rename(temporary, args.output);
    std::cout << "driftless_mavgen: " << layout.messages.size() << " messages, " << layout.enums.size()
              << " enums -> " << args.output << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "driftless_mavgen: error: " << e.what() << "\n";
    return 1;
  }
}
