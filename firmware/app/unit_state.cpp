#include "unit_state.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace driftless::app {
namespace {

// "key value" lines; nullopt when a line is not one or a value is not a whole number.
std::optional<std::map<std::string, std::uint32_t>> parse(const std::string& text) {
  std::map<std::string, std::uint32_t> values;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto space = line.find(' ');
    if (space == std::string::npos) return std::nullopt;
    std::uint32_t value = 0;
    const char* first = line.data() + space + 1;
    const char* last = line.data() + line.size();
    const auto [end, ec] = std::from_chars(first, last, value);
    if (ec != std::errc{} || end != last) return std::nullopt;
    values[line.substr(0, space)] = value;
  }
  return values;
}

}  // namespace

std::optional<UnitStateFile> UnitStateFile::start(const std::string& dir, std::string& warning, std::string& error) {
  const std::string path = dir + "/unit-state";
  StartRecord record;
  std::ifstream in(path);
  if (in) {
    std::stringstream text;
    text << in.rdbuf();
    const auto values = parse(text.str());
    if (values && values->count("starts") && values->count("unclean_starts") && values->count("running")) {
      record.starts = values->at("starts");
      record.unclean_starts = values->at("unclean_starts");
      record.previous_run_unclean = values->at("running") != 0;
    } else {
      warning = path + " is damaged (a power cut while it was written?): the start count begins again";
    }
  }
  ++record.starts;
  if (record.previous_run_unclean) ++record.unclean_starts;
  UnitStateFile file(path, record);
  if (!file.write(true)) {
    error = "cannot write " + path + " (--state-dir must be a folder the unit may write)";
    return std::nullopt;
  }
  return file;
}

void UnitStateFile::mark_clean_end() { write(false); }

bool UnitStateFile::write(bool running) const {
  // Written whole to a new file and renamed over the old one, so a power cut leaves one or the other.
  const std::string temporary = path_ + ".new";
  const std::string text = "starts " + std::to_string(record_.starts) + "\nunclean_starts " +
                           std::to_string(record_.unclean_starts) + "\nrunning " + (running ? "1" : "0") + "\n";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  return written && std::rename(temporary.c_str(), path_.c_str()) == 0;
}

}  // namespace driftless::app
