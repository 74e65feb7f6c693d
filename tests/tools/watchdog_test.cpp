// The watchdog (issue 15, item 6): the loop's own deadline ends a stuck program with status 70 so
// that its service restarts it, the next start says so in the stream, and under systemd the loop
// pets the service watchdog only while it completes iterations. systemd itself is played by a
// datagram socket at $NOTIFY_SOCKET, as sd_notify(3) describes the protocol.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "loop_deadline.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t summary_count(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  return at == std::string::npos ? 0 : std::stoull(text.substr(at + label.size()));
}

TEST(ToolsWatchdog, ALoopStuckPastItsDeadlineEndsWithStatus70AndTheNextStartSaysSo) {
  const fs::path dir = scratch_dir();
  const std::string unit = DRIFTLESS_FIRMWARE_EXE " --uncalibrated --duration 30 --quiet --state-dir " + quoted(dir);
  // Sensor 1's bus hangs for 4 s of real time at unit time 5 s; the loop may go 1 s without an iteration.
  EXPECT_EQ(run_tool(unit + " --fault bus_hang@5:4 --loop-deadline 1 --record " + quoted(dir / "stalled.tlog"), dir), 70);
  EXPECT_NE(read_text(dir / "stderr.txt").find("the loop has not completed an iteration for 1."), std::string::npos)
      << read_text(dir / "stderr.txt");
  // What its service then does: start it again. The restart is in the stream.
  ASSERT_EQ(run_tool(unit + " --record " + quoted(dir / "again.tlog"), dir), 0) << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stderr.txt").find("the previous run did not end cleanly (start 2, 1 of them"), std::string::npos)
      << read_text(dir / "stderr.txt");
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "again.tlog"), dir), 0);
  EXPECT_EQ(summary_count(read_text(dir / "stdout.txt"), "unit starts"), 2u) << read_text(dir / "stdout.txt");
  EXPECT_EQ(summary_count(read_text(dir / "stdout.txt"), "after an unclean end (restarts)"), 1u);
  // A clean end leaves a clean start behind it.
  ASSERT_EQ(run_tool(unit, dir), 0);
  EXPECT_EQ(read_text(dir / "stderr.txt").find("did not end cleanly"), std::string::npos);
  EXPECT_EQ(read_text(dir / "unit-state"), "starts 3\nunclean_starts 1\nrunning 0\nsigning_timestamp 0\n");  // unsigned: no timestamp
  // A hang shorter than the deadline is ridden out.
  EXPECT_EQ(run_tool(unit + " --fault bus_hang@5:0.3 --loop-deadline 2", dir), 0) << read_text(dir / "stderr.txt");
}

// systemd's side of sd_notify: a datagram socket, each message with the time it came.
class NotifySocket {
 public:
  explicit NotifySocket(const fs::path& path) : path_(path) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof address.sun_path, "%s", path.c_str());
    bound_ = ::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
    timeval timeout{0, 50'000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    reader_ = std::thread([this] {
      char buffer[256];
      while (!stop_) {
        const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
        if (n > 0) messages_.push_back({std::string(buffer, static_cast<std::size_t>(n)), Clock::now()});
      }
    });
  }
  ~NotifySocket() {
    stop_ = true;
    if (reader_.joinable()) reader_.join();
    ::close(fd_);
  }
  bool bound() const { return bound_; }
  struct Message {
    std::string text;
    Clock::time_point at;
  };
  // After the program ended.
  const std::vector<Message>& messages() {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop_ = true;
    if (reader_.joinable()) reader_.join();
    return messages_;
  }

 private:
  fs::path path_;
  int fd_ = -1;
  bool bound_ = false;
  std::atomic<bool> stop_{false};
  std::vector<Message> messages_;
  std::thread reader_;
};

TEST(ToolsWatchdog, UnderSystemdTheLoopPetsTheWatchdogOnlyWhileItRuns) {
  const fs::path dir = scratch_dir();
  NotifySocket systemd(dir / "notify");
  ASSERT_TRUE(systemd.bound());
  // A 200 ms watchdog; the bus hangs 1.2 s (within the loop deadline) at unit time 60 s.
  ASSERT_EQ(run_tool("env NOTIFY_SOCKET=" + quoted(dir / "notify") + " WATCHDOG_USEC=200000 " DRIFTLESS_FIRMWARE_EXE
                     " --uncalibrated --duration 240 --quiet --fault bus_hang@60:1.2",
                     dir),
            0)
      << read_text(dir / "stderr.txt");
  const auto& messages = systemd.messages();
  ASSERT_GE(messages.size(), 3u);
  EXPECT_EQ(messages.front().text, "READY=1");
  EXPECT_EQ(messages.back().text, "STOPPING=1");
  std::size_t pets = 0;
  double longest_gap_s = 0.0;
  std::optional<Clock::time_point> last_pet;
  for (const auto& m : messages) {
    if (m.text != "WATCHDOG=1") continue;
    ++pets;
    if (last_pet) longest_gap_s = std::max(longest_gap_s, std::chrono::duration<double>(m.at - *last_pet).count());
    last_pet = m.at;
  }
  EXPECT_GE(pets, 4u);
  EXPECT_GE(longest_gap_s, 1.1) << "no pet may come while the loop is stuck";
}

TEST(ToolsWatchdog, TheDeadlineMonitorActsOnlyWhenProgressStops) {
  std::atomic<int> calls{0};
  std::atomic<double> stalled_for{0.0};
  {
    driftless::app::LoopDeadlineMonitor monitor(std::chrono::milliseconds(1000), [&](double s) {
      stalled_for = s;
      ++calls;
    });
    for (int i = 0; i < 40; ++i) {  // 0.8 s of an iteration every 20 ms
      monitor.progress();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(calls.load(), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  }
  EXPECT_EQ(calls.load(), 1);  // once
  EXPECT_GE(stalled_for.load(), 1.0);
}

}  // namespace
}  // namespace driftless::tools_test
