#include "bench/metrics/floor_posture.h"

#include <gtest/gtest.h>

#include <cmath>

namespace posebench::bench::metrics {
namespace {

using V = Eigen::Vector3d;

TEST(MetricsFloor, L2OnTheFloorPlaneIgnoresHeight) {
  // f0: est (0.3, 1.0, 0.4) vs truth (0, 0.9, 0): xz error sqrt(0.09 + 0.16) = 0.5 (Y ignored).
  // f1: no estimate (left out). f2: est (1, 0, 1) vs truth (1, 7, 1): 0 (Y ignored).
  // {0.5, 0}: mean 0.25, population SD 0.25, median 0.25, max 0.5.
  const FloorPositionSummary s = FloorPositionError(
      {V(0.3, 1.0, 0.4), std::nullopt, V(1, 0, 1)}, {V(0, 0.9, 0), V(5, 5, 5), V(1, 7, 1)});
  EXPECT_EQ(s.frames_total, 3);
  EXPECT_EQ(s.frames_used, 2);
  EXPECT_NEAR(s.mean_error_m, 0.25, 1e-12);
  EXPECT_NEAR(s.std_error_m, 0.25, 1e-12);
  EXPECT_NEAR(s.median_error_m, 0.25, 1e-12);
  EXPECT_NEAR(s.max_error_m, 0.5, 1e-12);
}

TEST(MetricsFloor, EmptyIsNaN) {
  const FloorPositionSummary s = FloorPositionError({}, {});
  EXPECT_EQ(s.frames_total, 0);
  EXPECT_EQ(s.frames_used, 0);
  EXPECT_TRUE(std::isnan(s.mean_error_m));
  EXPECT_TRUE(std::isnan(s.median_error_m));
}

TEST(MetricsPosture, ConfusionAndAccuracyByHand) {
  using P = Posture;
  // truth {St, St, Ly, Ly, Si, St}, est {St, Ly, Ly, --, St, St}: 5 frames used;
  // correct St-St, Ly-Ly, St-St = 3 -> 60 %; wrong St->Ly, Si->St.
  const PostureSummary s =
      PostureAccuracy({P::kStanding, P::kLying, P::kLying, std::nullopt, P::kStanding, P::kStanding},
                      {P::kStanding, P::kStanding, P::kLying, P::kLying, P::kSitting, P::kStanding});
  EXPECT_EQ(s.frames_total, 6);
  EXPECT_EQ(s.frames_used, 5);
  EXPECT_EQ(s.frames_correct, 3);
  EXPECT_DOUBLE_EQ(s.accuracy_percent, 60.0);
  const int st = static_cast<int>(P::kStanding), si = static_cast<int>(P::kSitting),
            ly = static_cast<int>(P::kLying);
  EXPECT_EQ(s.confusion[st][st], 2);
  EXPECT_EQ(s.confusion[st][ly], 1);
  EXPECT_EQ(s.confusion[ly][ly], 1);
  EXPECT_EQ(s.confusion[si][st], 1);
  EXPECT_EQ(s.confusion[si][si], 0);
  EXPECT_EQ(s.confusion[ly][st], 0);
}

TEST(MetricsPosture, NoEstimatesIsNaN) {
  const PostureSummary s = PostureAccuracy({std::nullopt}, {Posture::kLying});
  EXPECT_EQ(s.frames_total, 1);
  EXPECT_EQ(s.frames_used, 0);
  EXPECT_TRUE(std::isnan(s.accuracy_percent));
}

TEST(MetricsFloorDeathTest, MismatchedLengthsAbort) {
  EXPECT_DEATH(FloorPositionError({std::nullopt}, {}), "");
  EXPECT_DEATH(PostureAccuracy({}, {Posture::kLying}), "");
}

}  // namespace
}  // namespace posebench::bench::metrics
