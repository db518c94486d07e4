#include "bench/metrics/head_pose.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::bench::metrics {
namespace {

using common::DegToRad;

// Seven frames, threshold 10 deg (true yaw, estimate -> error, success):
//   f0    0,    5 ->  5 yes        f4  180, -175 ->  5 yes (wrapped)
//   f1  -30,  -45 -> 15 no         f5  170, -170 -> 20 no (wrapped)
//   f2   90,   -- -> no estimate   f6   20,   22 ->  2 yes
//   f3 -100,  -95 ->  5 yes
// Overall: 7 frames, 6 estimated, 4 successes: 4/7 = 57.14 %; of estimated 4/6 = 66.67 %.
std::vector<std::optional<double>> Est() {
  return {DegToRad(5),  DegToRad(-45),   std::nullopt, DegToRad(-95),
          DegToRad(-175), DegToRad(-170), DegToRad(22)};
}
std::vector<double> Truth() {
  return {0.0, DegToRad(-30), DegToRad(90), DegToRad(-100), DegToRad(180), DegToRad(170),
          DegToRad(20)};
}

TEST(MetricsHeadPose, AbsoluteBinsByHand) {
  // |true yaw| bins [0, 60), [60, 120), [120, 180]:
  //   bin 0: f0 yes, f1 no, f6 yes -> 2/3; bin 1: f2 (none), f3 yes -> 1/2, 1 estimated;
  //   bin 2: f4 yes (180 falls in the closed last bin), f5 no -> 1/2.
  const HeadPoseSummary s = HeadPoseSuccess(Est(), Truth(), DegToRad(10),
                                            UniformBinEdgesDeg(0, 180, 60), YawBinning::kAbsolute);
  EXPECT_EQ(s.frames_total, 7);
  EXPECT_EQ(s.frames_with_estimate, 6);
  EXPECT_EQ(s.successes, 4);
  EXPECT_EQ(s.frames_outside_bins, 0);
  EXPECT_NEAR(s.success_threshold_deg, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.success_rate_percent, 400.0 / 7.0);
  EXPECT_DOUBLE_EQ(s.success_rate_of_estimated_percent, 400.0 / 6.0);
  ASSERT_EQ(s.bins.size(), 3u);
  EXPECT_DOUBLE_EQ(s.bins[0].lower_deg, 0.0);
  EXPECT_DOUBLE_EQ(s.bins[0].upper_deg, 60.0);
  EXPECT_EQ(s.bins[0].frames_total, 3);
  EXPECT_EQ(s.bins[0].successes, 2);
  EXPECT_DOUBLE_EQ(s.bins[0].success_rate_percent, 200.0 / 3.0);
  EXPECT_EQ(s.bins[1].frames_total, 2);
  EXPECT_EQ(s.bins[1].frames_with_estimate, 1);
  EXPECT_EQ(s.bins[1].successes, 1);
  EXPECT_DOUBLE_EQ(s.bins[1].success_rate_percent, 50.0);
  EXPECT_EQ(s.bins[2].frames_total, 2);
  EXPECT_EQ(s.bins[2].successes, 1);
  // Error over the 6 estimated frames: {5, 15, 5, 5, 20, 2}: mean 52 / 6, median (5 + 5) / 2.
  EXPECT_EQ(s.error.frames_used, 6);
  EXPECT_NEAR(s.error.mean_error_deg, 52.0 / 6.0, 1e-9);
  EXPECT_NEAR(s.error.median_error_deg, 5.0, 1e-9);
  EXPECT_NEAR(s.error.max_error_deg, 20.0, 1e-9);
}

TEST(MetricsHeadPose, SignedBinsByHand) {
  // Signed bins [-180, 0), [0, 180]: bin 0 = f1 no, f3 yes -> 1/2; bin 1 = f0 yes, f2 none,
  // f4 yes (180), f5 no, f6 yes -> 3/5 = 60 %.
  const HeadPoseSummary s =
      HeadPoseSuccess(Est(), Truth(), DegToRad(10), {-180, 0, 180}, YawBinning::kSigned);
  ASSERT_EQ(s.bins.size(), 2u);
  EXPECT_EQ(s.bins[0].frames_total, 2);
  EXPECT_EQ(s.bins[0].successes, 1);
  EXPECT_EQ(s.bins[1].frames_total, 5);
  EXPECT_EQ(s.bins[1].successes, 3);
  EXPECT_DOUBLE_EQ(s.bins[1].success_rate_percent, 60.0);
}

TEST(MetricsHeadPose, FramesOutsideBinsCountOnlyOverall) {
  // Bins [0, 60] only: f2, f3, f4, f5 (|yaw| >= 90) are outside; bin = f0, f1, f6 -> 2/3.
  const HeadPoseSummary s = HeadPoseSuccess(Est(), Truth(), DegToRad(10), {0, 60});
  EXPECT_EQ(s.frames_outside_bins, 4);
  EXPECT_EQ(s.bins[0].frames_total, 3);
  EXPECT_EQ(s.successes, 4);
}

TEST(MetricsHeadPose, UniformBinEdges) {
  const std::vector<double> e = UniformBinEdgesDeg(0, 180, 10);
  ASSERT_EQ(e.size(), 19u);
  EXPECT_DOUBLE_EQ(e[0], 0.0);
  EXPECT_DOUBLE_EQ(e[7], 70.0);
  EXPECT_DOUBLE_EQ(e[18], 180.0);
}

TEST(MetricsHeadPose, EmptyIsNaN) {
  const HeadPoseSummary s = HeadPoseSuccess({}, {}, DegToRad(10), {0, 90, 180});
  EXPECT_EQ(s.frames_total, 0);
  EXPECT_TRUE(std::isnan(s.success_rate_percent));
  EXPECT_TRUE(std::isnan(s.success_rate_of_estimated_percent));
  ASSERT_EQ(s.bins.size(), 2u);
  EXPECT_TRUE(std::isnan(s.bins[0].success_rate_percent));
  EXPECT_TRUE(std::isnan(s.error.mean_error_deg));
}

TEST(MetricsHeadPoseDeathTest, BadInputsAbort) {
  EXPECT_DEATH(HeadPoseSuccess({0.0}, {}, 0.1, {0, 180}), "");
  EXPECT_DEATH(HeadPoseSuccess({}, {}, 0.1, {0}), "");          // fewer than two edges
  EXPECT_DEATH(HeadPoseSuccess({}, {}, 0.1, {0, 90, 45}), "");  // not ascending
  EXPECT_DEATH(UniformBinEdgesDeg(0, 180, 7), "");              // 180 / 7 is not whole
}

}  // namespace
}  // namespace posebench::bench::metrics
