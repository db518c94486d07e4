#include "bench/metrics/angles.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::bench::metrics {
namespace {

using common::DegToRad;
using common::Dof;
using common::Index;
constexpr double kTolDeg = 1e-9;

TEST(MetricsAngles, PerDofMeanSdAndTableAverageByHand) {
  // Three frames, truth all zero except l_hip_abduction = -179 deg in f0.
  //   f0: l_shoulder_flexion est +10 deg (error 10); l_hip_abduction est 179 vs -179 (error 2,
  //       wrapped).
  //   f1: no estimate.
  //   f2: l_shoulder_flexion est -20 deg (error 20); everything else exact.
  // l_shoulder_flexion {10, 20}: mean 15, SD 5, median 15, max 20.
  // l_hip_abduction {2, 0}: mean 1, SD 1. The other 14 DOF: 0, 0.
  // Table 1 "Average" row: mean (15 + 1) / 16 = 1.0, SD (5 + 1) / 16 = 0.375.
  ArticulatedAngles t0{}, t1{}, t2{};
  t0[Index(Dof::kLHipAbduction)] = DegToRad(-179);
  ArticulatedAngles e0 = t0, e2 = t2;
  e0[Index(Dof::kLShoulderFlexion)] = DegToRad(10);
  e0[Index(Dof::kLHipAbduction)] = DegToRad(179);
  e2[Index(Dof::kLShoulderFlexion)] = DegToRad(-20);
  const DofErrorSummary s = DofErrors({e0, std::nullopt, e2}, {t0, t1, t2});
  EXPECT_EQ(s.frames_total, 3);
  EXPECT_EQ(s.frames_used, 2);
  const AngleErrorSummary& sf = s.per_dof[Index(Dof::kLShoulderFlexion)];
  EXPECT_EQ(sf.frames_total, 3);
  EXPECT_EQ(sf.frames_used, 2);
  EXPECT_NEAR(sf.mean_error_deg, 15.0, kTolDeg);
  EXPECT_NEAR(sf.std_error_deg, 5.0, kTolDeg);
  EXPECT_NEAR(sf.median_error_deg, 15.0, kTolDeg);
  EXPECT_NEAR(sf.max_error_deg, 20.0, kTolDeg);
  const AngleErrorSummary& ha = s.per_dof[Index(Dof::kLHipAbduction)];
  EXPECT_NEAR(ha.mean_error_deg, 1.0, kTolDeg);
  EXPECT_NEAR(ha.std_error_deg, 1.0, kTolDeg);
  EXPECT_NEAR(ha.max_error_deg, 2.0, kTolDeg);
  const AngleErrorSummary& rk = s.per_dof[Index(Dof::kRKneeFlexion)];
  EXPECT_DOUBLE_EQ(rk.mean_error_deg, 0.0);
  EXPECT_DOUBLE_EQ(rk.std_error_deg, 0.0);
  EXPECT_NEAR(s.average_mean_error_deg, 1.0, kTolDeg);
  EXPECT_NEAR(s.average_std_error_deg, 0.375, kTolDeg);
}

TEST(MetricsAngles, EmptyAndAllMissingAreNaN) {
  const DofErrorSummary empty = DofErrors({}, {});
  EXPECT_EQ(empty.frames_total, 0);
  EXPECT_EQ(empty.frames_used, 0);
  EXPECT_TRUE(std::isnan(empty.per_dof[0].mean_error_deg));
  EXPECT_TRUE(std::isnan(empty.average_mean_error_deg));
  const DofErrorSummary none = DofErrors({std::nullopt}, {ArticulatedAngles{}});
  EXPECT_EQ(none.frames_total, 1);
  EXPECT_EQ(none.frames_used, 0);
  EXPECT_TRUE(std::isnan(none.average_std_error_deg));
}

TEST(MetricsAnglesDeathTest, MismatchedLengthsAbort) {
  EXPECT_DEATH(DofErrors({std::nullopt}, {}), "");
}

}  // namespace
}  // namespace posebench::bench::metrics
