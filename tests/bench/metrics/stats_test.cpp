#include "bench/metrics/stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace posebench::bench::metrics {
namespace {

TEST(MetricsStats, OddCount) {
  // {3, 1, 2}: mean 2; population variance ((1)^2 + (-1)^2 + 0^2) / 3 = 2/3; median 2; max 3.
  const ErrorStats s = Summarize({3.0, 1.0, 2.0});
  EXPECT_EQ(s.count, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 3.0);
}

TEST(MetricsStats, EvenCountMedianIsMeanOfMiddleTwo) {
  // sorted {1, 2, 3, 4}: median (2 + 3) / 2 = 2.5.
  EXPECT_DOUBLE_EQ(Summarize({4.0, 1.0, 3.0, 2.0}).median, 2.5);
}

TEST(MetricsStats, SingleValueHasZeroStd) {
  const ErrorStats s = Summarize({7.0});
  EXPECT_DOUBLE_EQ(s.std, 0.0);
  EXPECT_DOUBLE_EQ(s.median, 7.0);
}

TEST(MetricsStats, EmptyIsNaNWithCountZero) {
  const ErrorStats s = Summarize({});
  EXPECT_EQ(s.count, 0);
  EXPECT_TRUE(std::isnan(s.mean));
  EXPECT_TRUE(std::isnan(s.std));
  EXPECT_TRUE(std::isnan(s.median));
  EXPECT_TRUE(std::isnan(s.max));
}

TEST(MetricsStats, Percent) {
  EXPECT_DOUBLE_EQ(Percent(1, 4), 25.0);
  EXPECT_DOUBLE_EQ(Percent(0, 4), 0.0);
  EXPECT_TRUE(std::isnan(Percent(0, 0)));
}

}  // namespace
}  // namespace posebench::bench::metrics
