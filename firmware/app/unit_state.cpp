#include "unit_state.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace driftless::app {
namespace {

// "key value" lines; nullopt when a line is not one or a value is not a whole number.
std::optional<std::map<std::string, std::uint64_t>> parse(const std::string& text) {
  std::map<std::string, std::uint64_t> values;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto space = line.find(' ');
    if (space == std::string::npos) return std::nullopt;
    std::uint64_t value = 0;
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
      record.starts = static_cast<std::uint32_t>(values->at("starts"));
      record.unclean_starts = static_cast<std::uint32_t>(values->at("unclean_starts"));
      record.previous_run_unclean = values->at("running") != 0;
      if (values->count("signing_timestamp")) record.signing_timestamp = values->at("signing_timestamp");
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

void UnitStateFile::mark_clean_end(std::uint64_t signing_timestamp) {
  record_.signing_timestamp = std::max(record_.signing_timestamp, signing_timestamp);
  write(false);
}

void UnitStateFile::save_signing_time(std::uint64_t signing_timestamp) {
  if (signing_timestamp <= record_.signing_timestamp) return;
  record_.signing_timestamp = signing_timestamp;
  write(true);
}

SigningTimeSaver::SigningTimeSaver(UnitStateFile& file, const std::atomic<std::uint64_t>& latest,
                                   std::chrono::milliseconds interval)
    : file_(file), latest_(latest) {
  thread_ = std::thread([this, interval] {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, interval, [this] { return stop_; })) file_.save_signing_time(latest_.load());
  });
}

SigningTimeSaver::~SigningTimeSaver() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool UnitStateFile::write(bool running) const {
  // Written whole to a new file and renamed over the old one, so a power cut leaves one or the other.
  const std::string temporary = path_ + ".new";
  const std::string text = "starts " + std::to_string(record_.starts) + "\nunclean_starts " +
                           std::to_string(record_.unclean_starts) + "\nrunning " + (running ? "1" : "0") +
                           "\nsigning_timestamp " + std::to_string(record_.signing_timestamp) + "\n";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  return written && std::rename(temporary.c_str(), path_.c_str()) == 0;
}

}  // namespace driftless::app
