// Paper 002's head-pose figures: the issue's 15 deg success threshold and the success rate per
// 10 deg bin of |true yaw| in the scorer's summary.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "algorithms/common/rotation.h"
#include "bench/metrics/head_pose.h"
#include "bench/scoring.h"

namespace posebench::bench {
namespace {

using common::DegToRad;

std::vector<sim::PersonTruth> HeadTruth(double head_yaw_deg) {
  sim::PersonTruth p;
  p.joints_world_m.fill(Eigen::Vector3d::Zero());
  p.end_sites_world_m.fill(Eigen::Vector3d::Zero());
  p.person_id = 1;
  sim::PersonView v;
  v.joints_camera_m.fill(Eigen::Vector3d::Zero());
  v.joints_px.fill(Eigen::Vector2d::Zero());
  v.head_yaw_rad = DegToRad(head_yaw_deg);
  v.mask_pixels = 500;
  p.views.push_back(v);
  return {p};
}

common::Estimate HeadYaw(double deg) {
  common::Estimate e;
  e.valid = true;
  e.AddPerson().head_yaw_rad = DegToRad(deg);
  return e;
}

double Value(const std::vector<Figure>& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f.value;
  }
  ADD_FAILURE() << "no figure " << name;
  return std::nan("");
}

TEST(FacePoseLsmFiguresTest, TheSuccessThresholdIsTheIssues15Degrees) {
  EXPECT_EQ(metrics::kDefaultHeadPoseSuccessThresholdDeg, 15.0);
  EXPECT_EQ(ScoringOptions{}.head_success_threshold_deg, 15.0);
}

TEST(FacePoseLsmFiguresTest, SuccessIsCountedPerTenDegreeBinOfTheTrueYawsMagnitude) {
  SequenceScorer s(common::OutputSet(common::Output::kHeadYaw));
  std::string error;
  // Bin 0-10: errors 3 and 14 (both within 15), bin 20-30 (true -25): 20 off and a miss, bin
  // 110-120: one 12 off (a success at 15 deg, not at the old 10).
  const std::pair<double, std::optional<double>> frames[] = {
      {2.0, 5.0}, {-4.0, 10.0}, {-25.0, -5.0}, {25.0, std::nullopt}, {115.0, 127.0}};
  int i = 0;
  for (const auto& [truth, estimate] : frames) {
    const std::optional<common::Estimate> e = estimate ? std::optional(HeadYaw(*estimate)) : std::nullopt;
    ASSERT_TRUE(s.Add(i++, e, HeadTruth(truth), 1, &error)) << error;
  }
  const std::vector<Figure> f = s.Summary();
  EXPECT_DOUBLE_EQ(Value(f, "head_yaw.success_percent"), 60.0);
  EXPECT_DOUBLE_EQ(Value(f, "head_yaw.success_000_010_percent"), 100.0);
  EXPECT_DOUBLE_EQ(Value(f, "head_yaw.success_020_030_percent"), 0.0);
  EXPECT_DOUBLE_EQ(Value(f, "head_yaw.success_110_120_percent"), 100.0);
  EXPECT_TRUE(std::isnan(Value(f, "head_yaw.success_050_060_percent")));  // no frame there
  int bins = 0;
  for (const Figure& fig : f) {
    if (fig.name.rfind("head_yaw.success_", 0) == 0 && fig.name != "head_yaw.success_percent") {
      ++bins;
      EXPECT_EQ(fig.unit, "%");
      EXPECT_FALSE(fig.lower_is_better);
    }
  }
  EXPECT_EQ(bins, 18);
  EXPECT_EQ(HeadYawBinFigure(170, 180), "head_yaw.success_170_180_percent");
}

}  // namespace
}  // namespace posebench::bench
