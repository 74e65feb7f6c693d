// Nothing in the loop allocates after start-up. The global allocation functions are replaced
// with counting ones for this binary, and a simulated unit runs the real loop. The count covers
// the simulation too, so zero means neither the loop nor the simulated hardware allocates.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>

#include "common/counting_allocator.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "sim_run.hpp"

namespace driftless::test {
namespace {

// Discards the link's bytes, as a reader that keeps up would, and hands the unit the command
// frames queued before the count began, one frame per read (no allocation on either side).
class CommandLink final : public hal::ByteStream {
 public:
  hal::StreamResult write(std::span<const std::uint8_t> bytes) override { return {hal::StreamResult::Status::ok, bytes.size()}; }
  hal::StreamResult read(std::span<std::uint8_t> buffer) override {
    if (next_ >= count_ || released_ <= next_) return {hal::StreamResult::Status::would_block, 0};
    const Frame& f = frames_[next_++];
    const std::size_t n = std::min(buffer.size(), f.length);
    std::copy_n(f.bytes.begin(), n, buffer.begin());
    return {hal::StreamResult::Status::ok, n};
  }
  void queue(const mav::msg::CommandLong& command) {
    Frame& f = frames_.at(count_++);
    f.length = gcs_.encode(command, f.bytes);
  }
  void sign_with(const mav::SigningKey& key, std::uint64_t timestamp) { gcs_.enable_signing(key, 0, timestamp); }
  void queue_unsigned(const mav::msg::CommandLong& command) {
    mav::Encoder plain(255, 190);
    Frame& f = frames_.at(count_++);
    f.length = plain.encode(command, f.bytes);
  }
  // Lets the unit read the next queued frame.
  void release_one() { ++released_; }
  std::size_t delivered() const { return next_; }
  std::size_t queued() const { return count_; }

 private:
  struct Frame {
    std::array<std::uint8_t, mav::max_frame_length_v2> bytes{};
    std::size_t length = 0;
  };
  mav::Encoder gcs_{255, 190};
  std::array<Frame, 16> frames_{};
  std::size_t count_ = 0;
  std::size_t next_ = 0;
  std::size_t released_ = 0;
};

mav::msg::CommandLong command(mav::DriftlessCommand c, float p1 = 0, float p2 = 0) {
  mav::msg::CommandLong m;
  m.target_system = 1;
  m.target_component = fw::UnitConfig{}.link.component_id;
  m.command = static_cast<std::uint16_t>(c);
  m.param1 = p1;
  m.param2 = p2;
  return m;
}

// Lets the unit read the queued commands one at a time, two seconds of loop apart.
void hand_over_one_by_one(CommandLink& link, SimRun& run) {
  for (std::size_t k = 0; k < link.queued(); ++k) {
    link.release_one();
    run.run_for(2.0);
  }
}

TEST(FirmwareLoopAllocation, IterationsAfterStartAllocateNothing) {
  auto unit = SimRun::scenario("lab", sim::UnitPreset::datasheet);
  unit.truth_capacity = 16;
  CommandLink link;
  SimRun run(unit, fw::UnitConfig{}, 9, &link);
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(12.0);  // past the first servo moves and every stream's first frame
  const long before = allocation_count();
  run.run_for(60.0);
  const long after = allocation_count();
  EXPECT_EQ(after - before, 0) << "allocations in 60 s of loop iterations";
  EXPECT_GT(run.loop->counters().pairs, 14000u);
  EXPECT_GT(run.loop->publisher().frames_encoded(), 28000u);
}

// Every command the laptop can send, accepted, denied and refused, answered while the loop runs.
TEST(FirmwareLoopAllocation, CommandsFromTheLaptopAllocateNothing) {
  auto unit = SimRun::scenario("lab", sim::UnitPreset::datasheet);
  unit.truth_capacity = 16;
  CommandLink link;
  using C = mav::DriftlessCommand;
  link.queue(command(C::stop_rotation));
  link.queue(command(C::start_rotation));
  link.queue(command(C::reset_filter));
  link.queue(command(C::set_highres_imu_decimation, 2));
  link.queue(command(C::set_highres_imu_decimation, 1));
  link.queue(command(C::set_raw_bias_decimation, 1, 10));
  link.queue(command(C::set_raw_bias_decimation, 1.5f, 10));  // denied: not a whole number
  link.queue(command(static_cast<C>(47899)));                 // unsupported
  SimRun run(unit, fw::UnitConfig{}, 9, &link);
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(12.0);
  const long before = allocation_count();
  hand_over_one_by_one(link, run);
  const long after = allocation_count();
  EXPECT_EQ(after - before, 0) << "allocations while " << link.queued() << " commands were handled";
  EXPECT_EQ(link.delivered(), link.queued());
  const auto& c = run.loop->commands().counters();
  EXPECT_EQ(c.applied + c.refused, link.queued());
  EXPECT_EQ(c.refused, 2u);
}

// Signing every frame sent and checking every command received allocates nothing either.
TEST(FirmwareLoopAllocation, SignedStreamAndSignedCommandsAllocateNothing) {
  auto unit = SimRun::scenario("lab", sim::UnitPreset::datasheet);
  unit.truth_capacity = 16;
  mav::SigningKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<std::uint8_t>(3 * i + 1);
  fw::UnitConfig config;
  config.link.signing_key = key;
  CommandLink link;
  link.sign_with(key, mav::signing_timestamp_from_unix_usec(1'767'225'700'000'000));
  using C = mav::DriftlessCommand;
  link.queue(command(C::stop_rotation));
  link.queue(command(C::start_rotation));
  link.queue_unsigned(command(C::reset_filter));  // refused: unsigned
  link.queue(command(C::set_highres_imu_decimation, 2));
  SimRun run(unit, config, 9, &link);
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(12.0);
  const long before = allocation_count();
  hand_over_one_by_one(link, run);
  run.run_for(20.0);
  const long after = allocation_count();
  EXPECT_EQ(after - before, 0) << "allocations in 28 s of a signed stream with signed commands";
  EXPECT_TRUE(run.loop->publisher().signing());
  EXPECT_EQ(run.loop->commands().counters().applied, 3u);
  EXPECT_EQ(run.loop->commands().counters().unauthenticated, 1u);
}

}  // namespace
}  // namespace driftless::test
