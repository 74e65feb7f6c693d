#include <gtest/gtest.h>

#include "truth_history.hpp"

namespace driftless::bench {
namespace {

sim::TruthSample at(double t_s) {
  sim::TruthSample t;
  t.t_s = t_s;
  return t;
}

TEST(BenchTruthHistory, NoTruthYetMeansNothingToScoreAgainst) {
  const TruthHistory history;
  EXPECT_EQ(history.nearest(1.0), nullptr);
  EXPECT_EQ(history.latest(), nullptr);
}

TEST(BenchTruthHistory, NearestInTimeAmongTheMostRecent) {
  TruthHistory history;
  for (int k = 0; k < 40; ++k) history.add(at(0.005 * k));
  EXPECT_EQ(history.size(), TruthHistory::kCapacity);
  ASSERT_NE(history.nearest(0.1512), nullptr);
  EXPECT_DOUBLE_EQ(history.nearest(0.1512)->t_s, 0.15);
  EXPECT_DOUBLE_EQ(history.nearest(0.1538)->t_s, 0.155);
  EXPECT_DOUBLE_EQ(history.nearest(0.0)->t_s, 0.005 * 24);  // older ones are gone
  EXPECT_DOUBLE_EQ(history.latest()->t_s, 0.005 * 39);
}

}  // namespace
}  // namespace driftless::bench
