#include "bench/metrics/joints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace posebench::bench::metrics {
namespace {

using V = Eigen::Vector3d;
constexpr double kTol = 1e-12;

// Two joints, four frames.
//   f0: j0 truth (0,0,0), est (0.03,0.04,0): d = 0.05; j1 truth (1,0,0), est (1,0.2,0): d = 0.2.
//   f1: no estimate; both joints valid -> 2 joints in missing frames.
//   f2: j0 truth (0,0,0), est (0,0,0.1): d = 0.1 (not < 0.1: incorrect); j1 not valid (its
//       estimate, far off, is ignored).
//   f3: j0 estimate NaN (not placed) -> 1 joint not estimated; j1 truth (1,0,0), est (1,0.08,0):
//       d = 0.08.
// Evaluated: {0.05, 0.2, 0.1, 0.08}: ADE = 0.43 / 4 = 0.1075; mAP = 2 / 4 (0.05, 0.08 < 0.1);
// median (0.08 + 0.1) / 2 = 0.09; max 0.2; deviations from 0.1075: -0.0575, 0.0925, -0.0075,
// -0.0275, squares sum 0.012675, population std sqrt(0.012675 / 4).
// Per joint: j0 {0.05, 0.1}: ADE 0.075, precision 1/2; j1 {0.2, 0.08}: ADE 0.14, precision 1/2.
struct Case {
  std::vector<std::optional<JointPositions>> est;
  std::vector<JointPositions> truth;
  std::vector<std::vector<bool>> valid;
};

Case MakeCase() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Case c;
  c.truth = {{V(0, 0, 0), V(1, 0, 0)}, {V(0, 0, 0), V(1, 0, 0)}, {V(0, 0, 0), V(0, 1, 0)},
             {V(0, 0, 0), V(1, 0, 0)}};
  c.est = {JointPositions{V(0.03, 0.04, 0), V(1, 0.2, 0)}, std::nullopt,
           JointPositions{V(0, 0, 0.1), V(5, 5, 5)}, JointPositions{V(nan, 0, 0), V(1, 0.08, 0)}};
  c.valid = {{true, true}, {true, true}, {true, false}, {true, true}};
  return c;
}

TEST(MetricsJoints, AdeMapAndPerJointByHand) {
  const Case c = MakeCase();
  const JointErrorSummary s = JointErrors(c.est, c.truth, c.valid);
  EXPECT_EQ(s.frames_total, 4);
  EXPECT_EQ(s.frames_with_estimate, 3);
  EXPECT_EQ(s.joints_evaluated, 4);
  EXPECT_EQ(s.joints_in_missing_frames, 2);
  EXPECT_EQ(s.joints_not_estimated, 1);
  EXPECT_DOUBLE_EQ(s.threshold_m, 0.1);
  EXPECT_NEAR(s.ade_m, 0.1075, kTol);
  EXPECT_DOUBLE_EQ(s.mpjpe_m, s.ade_m);
  EXPECT_NEAR(s.std_m, std::sqrt(0.012675 / 4.0), kTol);
  EXPECT_NEAR(s.median_m, 0.09, kTol);
  EXPECT_NEAR(s.max_m, 0.2, kTol);
  EXPECT_DOUBLE_EQ(s.map, 0.5);
  ASSERT_EQ(s.per_joint_count.size(), 2u);
  EXPECT_EQ(s.per_joint_count[0], 2);
  EXPECT_EQ(s.per_joint_count[1], 2);
  EXPECT_NEAR(s.per_joint_ade_m[0], 0.075, kTol);
  EXPECT_NEAR(s.per_joint_ade_m[1], 0.14, kTol);
  EXPECT_DOUBLE_EQ(s.per_joint_precision[0], 0.5);
  EXPECT_DOUBLE_EQ(s.per_joint_precision[1], 0.5);
}

TEST(MetricsJoints, PckAndPrecisionCurve) {
  const Case c = MakeCase();
  // Distances {0.05, 0.2, 0.1, 0.08}: < 0.06 -> 1/4; < 0.1 -> 2/4; < 0.100001 -> 3/4; < 0.3 -> 1.
  EXPECT_DOUBLE_EQ(Pck(c.est, c.truth, c.valid, 0.1), 0.5);
  const auto curve = PrecisionCurve(c.est, c.truth, c.valid, {0.06, 0.1, 0.100001, 0.3});
  ASSERT_EQ(curve.size(), 4u);
  EXPECT_DOUBLE_EQ(curve[0].first, 0.06);
  EXPECT_DOUBLE_EQ(curve[0].second, 0.25);
  EXPECT_DOUBLE_EQ(curve[1].second, 0.5);
  EXPECT_DOUBLE_EQ(curve[2].second, 0.75);
  EXPECT_DOUBLE_EQ(curve[3].second, 1.0);
}

TEST(MetricsJoints, CustomThreshold) {
  const Case c = MakeCase();
  // At 0.15 m: 0.05, 0.1, 0.08 correct of 4 -> 0.75; j0 2/2, j1 1/2.
  const JointErrorSummary s = JointErrors(c.est, c.truth, c.valid, 0.15);
  EXPECT_DOUBLE_EQ(s.map, 0.75);
  EXPECT_DOUBLE_EQ(s.per_joint_precision[0], 1.0);
  EXPECT_DOUBLE_EQ(s.per_joint_precision[1], 0.5);
}

TEST(MetricsJoints, WithoutMaskEveryTruthJointCounts) {
  Case c = MakeCase();
  c.est[3] = JointPositions{V(0, 0, 0), V(1, 0.08, 0)};
  // f2's j1 now counts: est (5,5,5) vs truth (0,1,0): d = sqrt(25 + 16 + 25) = sqrt(66).
  // Evaluated {0.05, 0.2, 0.1, sqrt(66), 0, 0.08}: 6 joints; < 0.1: 0.05, 0, 0.08 -> 3 / 6.
  const JointErrorSummary s = JointErrors(c.est, c.truth);
  EXPECT_EQ(s.joints_evaluated, 6);
  EXPECT_EQ(s.joints_in_missing_frames, 2);
  EXPECT_EQ(s.joints_not_estimated, 0);
  EXPECT_NEAR(s.ade_m, (0.05 + 0.2 + 0.1 + std::sqrt(66.0) + 0.0 + 0.08) / 6.0, kTol);
  EXPECT_DOUBLE_EQ(s.map, 0.5);
  EXPECT_NEAR(s.max_m, std::sqrt(66.0), kTol);
}

TEST(MetricsJoints, EmptyAndAllMissing) {
  const JointErrorSummary empty = JointErrors({}, {}, {});
  EXPECT_EQ(empty.frames_total, 0);
  EXPECT_EQ(empty.joints_evaluated, 0);
  EXPECT_TRUE(std::isnan(empty.ade_m));
  EXPECT_TRUE(std::isnan(empty.map));
  EXPECT_TRUE(empty.per_joint_count.empty());
  EXPECT_TRUE(std::isnan(Pck({}, {}, {}, 0.1)));

  const JointErrorSummary none = JointErrors({std::nullopt}, {{V(0, 0, 0)}});
  EXPECT_EQ(none.frames_total, 1);
  EXPECT_EQ(none.frames_with_estimate, 0);
  EXPECT_EQ(none.joints_in_missing_frames, 1);
  EXPECT_TRUE(std::isnan(none.ade_m));
  ASSERT_EQ(none.per_joint_ade_m.size(), 1u);
  EXPECT_TRUE(std::isnan(none.per_joint_ade_m[0]));
  EXPECT_TRUE(std::isnan(none.per_joint_precision[0]));
}

TEST(MetricsJointsDeathTest, MismatchedShapesAbort) {
  const std::vector<JointPositions> truth = {{V(0, 0, 0), V(1, 0, 0)}};
  // Estimate with one joint too few.
  EXPECT_DEATH(JointErrors({JointPositions{V(0, 0, 0)}}, truth), "");
  // Frame counts differ.
  EXPECT_DEATH(JointErrors({std::nullopt, std::nullopt}, truth), "");
  // Mask with the wrong joint count.
  EXPECT_DEATH(JointErrors({std::nullopt}, truth, {{true}}), "");
}

}  // namespace
}  // namespace posebench::bench::metrics
