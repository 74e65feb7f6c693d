// Matching FIFO records to the data-ready edges that announced them: a chip whose true instants
// are known, read at another rate, with stray, missing and late edges.
#include <gtest/gtest.h>

#include <optional>

#include "driftless/firmware/data_ready_edges.hpp"

namespace driftless::test {
namespace {

constexpr hal::TimeNs kPeriod = 5'000'000;
// A chip 0.1 % slow, its grid 1.7 ms after the reader's: the edges are not at the reads.
constexpr hal::TimeNs kChipPeriod = 5'005'000;
constexpr hal::TimeNs kPhase = 1'700'000;

// Reading FIFO_COUNT takes ~80 us at 400 kHz; the chip latches the count somewhere in it.
constexpr hal::TimeNs kCountRead = 80'000;

hal::TimeNs edge_of(int sample) { return kPhase + static_cast<hal::TimeNs>(sample) * kChipPeriod; }

std::optional<hal::TimeNs> instant(const fw::DataReadyEdges& edges, hal::TimeNs read_at, std::size_t age) {
  return edges.sample_instant(read_at, read_at + kCountRead, age);
}

TEST(FirmwareDataReadyEdges, EveryRecordOfARead) {
  fw::DataReadyEdges edges(kPeriod);
  for (int k = 0; k < 10; ++k) edges.add(edge_of(k));
  // A read counted just before edge 10: it holds records 7, 8 and 9 (newest last).
  const hal::TimeNs counted_at = edge_of(10) - 200'000;
  for (std::size_t age = 0; age < 3; ++age) {
    const std::optional<hal::TimeNs> found = instant(edges, counted_at, age);
    ASSERT_TRUE(found.has_value()) << "age " << age;
    EXPECT_EQ(*found, edge_of(9 - static_cast<int>(age)));
  }
  EXPECT_EQ(edges.off_grid(), 0u);
}

// Edges queued after the count (the line drained after the read) belong to records the read did
// not return.
TEST(FirmwareDataReadyEdges, EdgesAfterTheCountAreNotThisReadsRecords) {
  fw::DataReadyEdges edges(kPeriod);
  for (int k = 0; k < 12; ++k) edges.add(edge_of(k));
  const hal::TimeNs counted_at = edge_of(9) + 2'000'000;
  EXPECT_EQ(instant(edges, counted_at, 0), edge_of(9));
  EXPECT_EQ(instant(edges, counted_at, 1), edge_of(8));
}

// An edge that never came leaves its records timed from the read alone: guessing the neighbour's
// edge would put the sample a whole period off.
TEST(FirmwareDataReadyEdges, AMissingEdgeIsNoInstant) {
  fw::DataReadyEdges edges(kPeriod);
  for (int k = 0; k < 10; ++k) {
    if (k != 9) edges.add(edge_of(k));
  }
  // Record 9 is the newest of this read; its edge is missing, and the latest edge is too old.
  const hal::TimeNs counted_at = edge_of(9) + 100'000;
  EXPECT_FALSE(instant(edges, counted_at, 0).has_value());
  // A gap inside the history: record 5's place would hold edge 4.
  fw::DataReadyEdges gappy(kPeriod);
  for (int k = 0; k < 10; ++k) {
    if (k != 7) gappy.add(edge_of(k));
  }
  const hal::TimeNs read = edge_of(9) + 100'000;
  EXPECT_EQ(instant(gappy, read, 0), edge_of(9));
  EXPECT_EQ(instant(gappy, read, 1), edge_of(8));
  EXPECT_FALSE(instant(gappy, read, 2).has_value()) << "the edge two places back is 6, two periods before 8";
  EXPECT_FALSE(instant(gappy, read, 40).has_value()) << "older than the history";
}

// A sample taken while the chip latched its count may or may not be in it: neither it nor the
// records before it can be matched for certain.
TEST(FirmwareDataReadyEdges, AnEdgeDuringTheCountLeavesTheReadUndecided) {
  fw::DataReadyEdges edges(kPeriod);
  for (int k = 0; k < 10; ++k) edges.add(edge_of(k));
  EXPECT_FALSE(edges.sample_instant(edge_of(9) - 30'000, edge_of(9) + 50'000, 0).has_value());
  EXPECT_FALSE(edges.sample_instant(edge_of(9) - 30'000, edge_of(9) + 50'000, 1).has_value());
  EXPECT_EQ(edges.sample_instant(edge_of(9) + 10'000, edge_of(9) + 90'000, 0), edge_of(9));
  // A count latched before the edge: the edge is the next read's.
  EXPECT_EQ(edges.sample_instant(edge_of(9) - 300'000, edge_of(9) - 220'000, 0), edge_of(8));
}

TEST(FirmwareDataReadyEdges, AStrayEdgeIsRefusedAndCounted) {
  fw::DataReadyEdges edges(kPeriod);
  for (int k = 0; k < 6; ++k) {
    edges.add(edge_of(k));
    if (k == 3) edges.add(edge_of(3) + 2'100'000);  // crosstalk between two samples
  }
  EXPECT_EQ(edges.off_grid(), 1u);
  const hal::TimeNs read = edge_of(5) + 50'000;
  EXPECT_EQ(instant(edges, read, 0), edge_of(5));
  EXPECT_EQ(instant(edges, read, 2), edge_of(3));
}

// A history that began on a stray edge (the first after a gap) would refuse every true edge after
// it: two refused edges on one grid of their own take over.
TEST(FirmwareDataReadyEdges, AHistoryBegunOnAStrayEdgeStartsAgain) {
  fw::DataReadyEdges edges(kPeriod);
  edges.add(edge_of(0) - 2'300'000);  // the stray comes first
  EXPECT_FALSE(instant(edges, edge_of(0) - 2'000'000, 0).has_value()) << "an edge alone times nothing";
  for (int k = 0; k < 8; ++k) edges.add(edge_of(k));
  EXPECT_EQ(edges.off_grid(), 2u);  // edges 0 and 1 refused, then they are the history
  const hal::TimeNs read = edge_of(7) + 50'000;
  for (std::size_t age = 0; age < 8; ++age) EXPECT_EQ(instant(edges, read, age), edge_of(7 - static_cast<int>(age)));
  EXPECT_FALSE(instant(edges, read, 8).has_value());
}

// After a long silence (a stalled loop, a chip restarted) or a clock set back, the old grid is no
// guide: the history starts again from the new edge.
TEST(FirmwareDataReadyEdges, ALongGapOrTimeGoingBackStartsAgain) {
  fw::DataReadyEdges edges(kPeriod);
  for (int k = 0; k < 5; ++k) edges.add(edge_of(k));
  edges.add(edge_of(4) + 30 * kPeriod + 1'234'567);  // off the old grid, yet not refused
  EXPECT_EQ(edges.off_grid(), 0u);
  const hal::TimeNs late = edge_of(4) + 30 * kPeriod + 1'234'567;
  EXPECT_FALSE(instant(edges, late + 10'000, 0).has_value()) << "one edge alone: nothing confirms it";
  for (int k = 1; k < 3; ++k) edges.add(late + k * kChipPeriod);
  EXPECT_FALSE(instant(edges, late + 2 * kChipPeriod + 10'000, 0).has_value()) << "three edges: not yet";
  edges.add(late + 3 * kChipPeriod);
  EXPECT_EQ(instant(edges, late + 3 * kChipPeriod + 10'000, 0), late + 3 * kChipPeriod);
  EXPECT_EQ(instant(edges, late + 3 * kChipPeriod + 10'000, 3), late);
  EXPECT_FALSE(instant(edges, late + 3 * kChipPeriod + 10'000, 4).has_value());

  const hal::TimeNs back = late - 3 * kPeriod;
  for (int k = 0; k < 4; ++k) edges.add(back + k * kChipPeriod);
  EXPECT_EQ(instant(edges, back + 3 * kChipPeriod + 10'000, 0), back + 3 * kChipPeriod);
  EXPECT_EQ(instant(edges, back + 3 * kChipPeriod + 10'000, 3), back);
  EXPECT_FALSE(instant(edges, back + 3 * kChipPeriod + 10'000, 4).has_value());

  edges.clear();
  EXPECT_FALSE(instant(edges, late, 0).has_value());
}

// Strays in a row, however many, do not move the grid: the true edges go on being matched.
TEST(FirmwareDataReadyEdges, StraysInARowDoNotMoveTheGrid) {
  fw::DataReadyEdges edges(kPeriod);
  for (int k = 0; k < 4; ++k) edges.add(edge_of(k));
  edges.add(edge_of(3) + 1'100'000);
  edges.add(edge_of(3) + 2'900'000);
  edges.add(edge_of(3) + 4'100'000);
  EXPECT_EQ(edges.off_grid(), 3u);
  EXPECT_EQ(instant(edges, edge_of(4) - 500'000, 0), edge_of(3));
  edges.add(edge_of(4));
  edges.add(edge_of(4) + 300'000);
  edges.add(edge_of(5));
  EXPECT_EQ(edges.off_grid(), 4u);
  EXPECT_EQ(instant(edges, edge_of(5) + 20'000, 0), edge_of(5));
  EXPECT_EQ(instant(edges, edge_of(5) + 20'000, 2), edge_of(3));
}

}  // namespace
}  // namespace driftless::test
