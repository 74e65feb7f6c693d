// Inside the qemu guest: the libgpiod backend on gpio-sim (built out of tree at test time).
// The guest script creates a bank labelled "driftless-sim" with lines "INT1" and "INT2" and
// exports DRIFTLESS_GPIO_SIM_DIR, the sysfs folder holding sim_gpio0/pull, sim_gpio1/pull.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <thread>

#include "driftless/hal/linux/gpiod_edge_input.hpp"

namespace driftless::hal::linux_dev {
namespace {

constexpr const char* kLabel = "driftless-sim";

TimeNs monotonic_now() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec;
}

void pull(int line, bool up) {
  const char* dir = std::getenv("DRIFTLESS_GPIO_SIM_DIR");
  ASSERT_NE(dir, nullptr) << "DRIFTLESS_GPIO_SIM_DIR not set";
  std::ofstream(std::string(dir) + "/sim_gpio" + std::to_string(line) + "/pull") << (up ? "pull-up" : "pull-down");
}

TEST(KernelGpioSim, RisingEdgeArrivesWithAMonotonicKernelTimestamp) {
  pull(0, false);
  std::string error;
  auto line = GpiodEdgeInput::open(kLabel, "INT1", Edge::rising, "driftless-test", error);
  ASSERT_NE(line, nullptr) << error;
  EXPECT_FALSE(line->level());
  const TimeNs before = monotonic_now();
  pull(0, true);
  EdgeEvent event{};
  ASSERT_EQ(line->wait_edge(kNsPerSecond, event), EdgeWait::edge);
  const TimeNs after = monotonic_now();
  EXPECT_EQ(event.edge, Edge::rising);
  EXPECT_GE(event.timestamp, before);
  EXPECT_LE(event.timestamp, after);
  EXPECT_EQ(line->event_clock(), EventClock::monotonic);
  EXPECT_TRUE(line->level());
  std::printf("gpio-sim: %s, event clock %s, edge %.3f ms after the pull was written\n", line->describe().c_str(),
              std::string(to_string(line->event_clock())).c_str(), to_seconds(event.timestamp - before) * 1e3);
}

TEST(KernelGpioSim, FallingEdgeIsNotReportedOnARisingEdgeLine) {
  pull(1, true);
  std::string error;
  auto line = GpiodEdgeInput::open(kLabel, "INT2", Edge::rising, "driftless-test", error);
  ASSERT_NE(line, nullptr) << error;
  pull(1, false);
  EdgeEvent event{};
  EXPECT_EQ(line->wait_edge(100'000'000, event), EdgeWait::timeout);
  pull(1, true);
  EXPECT_EQ(line->wait_edge(kNsPerSecond, event), EdgeWait::edge);
}

TEST(KernelGpioSim, EdgesWhileNotWaitingAreQueuedInOrder) {
  pull(0, false);
  std::string error;
  auto line = GpiodEdgeInput::open(kLabel, "INT1", Edge::rising, "driftless-test", error);
  ASSERT_NE(line, nullptr) << error;
  for (int i = 0; i < 3; ++i) {
    pull(0, true);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    pull(0, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  TimeNs previous = 0;
  for (int i = 0; i < 3; ++i) {
    EdgeEvent event{};
    ASSERT_EQ(line->wait_edge(100'000'000, event), EdgeWait::edge) << "edge " << i;
    EXPECT_GT(event.timestamp, previous);
    previous = event.timestamp;
  }
  EdgeEvent extra{};
  EXPECT_EQ(line->wait_edge(50'000'000, extra), EdgeWait::timeout);
}

TEST(KernelGpioSim, BusyLineNamesItsHolder) {
  std::string error;
  auto first = GpiodEdgeInput::open(kLabel, "INT1", Edge::rising, "driftless", error);
  ASSERT_NE(first, nullptr) << error;
  EXPECT_EQ(GpiodEdgeInput::open(kLabel, "INT1", Edge::rising, "second", error), nullptr);
  EXPECT_NE(error.find("in use by \"driftless\""), std::string::npos) << error;
}

TEST(KernelGpioSim, UnknownLineListsTheNamedLines) {
  std::string error;
  EXPECT_EQ(GpiodEdgeInput::open(kLabel, "GPIO17", Edge::rising, "driftless-test", error), nullptr);
  EXPECT_NE(error.find("INT1"), std::string::npos) << error;
  EXPECT_NE(error.find("INT2"), std::string::npos) << error;
}

TEST(KernelGpioSim, UnknownChipListsTheChips) {
  std::string error;
  EXPECT_EQ(GpiodEdgeInput::open("pinctrl-bcm2835", "GPIO17", Edge::rising, "driftless-test", error), nullptr);
  EXPECT_NE(error.find(kLabel), std::string::npos) << error;
}

}  // namespace
}  // namespace driftless::hal::linux_dev
