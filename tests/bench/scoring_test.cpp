#include "bench/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::bench {
namespace {

using common::DegToRad;
using common::Output;

// One person, one camera; present unless mask_pixels is 0.
std::vector<sim::PersonTruth> Truth(double torso_yaw_deg, double x, double z, bool present = true,
                                    common::Posture posture = common::Posture::kStanding) {
  sim::PersonTruth p;
  // Eigen's fixed-size vectors are not zeroed by default; the truth copied around must be set.
  p.joints_world_m.fill(Eigen::Vector3d::Zero());
  p.end_sites_world_m.fill(Eigen::Vector3d::Zero());
  p.person_id = 1;
  p.floor_xz_m = Eigen::Vector2d(x, z);
  p.posture = posture;
  sim::PersonView v;
  v.joints_camera_m.fill(Eigen::Vector3d::Zero());
  v.joints_px.fill(Eigen::Vector2d::Zero());
  v.torso_yaw_rad = DegToRad(torso_yaw_deg);
  v.mask_pixels = present ? 500 : 0;
  p.views.push_back(v);
  return {p};
}

common::Estimate Yaw(double deg) {
  common::Estimate e;
  e.valid = true;
  e.torso_yaw_rad = DegToRad(deg);
  return e;
}

double FigureValue(const std::vector<Figure>& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f.value;
  }
  ADD_FAILURE() << "no figure " << name;
  return std::nan("");
}

TEST(ScoringTest, TorsoYawDetectionAndWrapAround) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  s.Add(0, Yaw(179.0), Truth(-179.0, 0, 0));  // 2 deg across the wrap
  s.Add(1, Yaw(10.0), Truth(0.0, 0, 0));      // 10 deg
  s.Add(2, std::nullopt, Truth(0.0, 0, 0));   // missed: counts against DP, not in the mean
  common::Estimate failed;
  failed.reason = "no person found";
  s.Add(3, failed, Truth(0.0, 0, 0));
  s.Add(4, Yaw(0.0), Truth(0.0, 0, 0, /*present=*/false));  // false detection, not scored
  const auto f = s.Summary();
  EXPECT_DOUBLE_EQ(FigureValue(f, "detection.dp_percent"), 50.0);  // 2 of 4 present frames
  EXPECT_DOUBLE_EQ(FigureValue(f, "detection.false_detections"), 1.0);
  EXPECT_NEAR(FigureValue(f, "torso_yaw.mean_error_deg"), 6.0, 1e-9);
  EXPECT_NEAR(FigureValue(f, "torso_yaw.std_error_deg"), 4.0, 1e-9);  // population SD of {2, 10}
  EXPECT_NEAR(FigureValue(f, "torso_yaw.max_error_deg"), 10.0, 1e-9);
  const auto failures = s.Failures();
  EXPECT_EQ(failures.at("no estimate"), 1);
  EXPECT_EQ(failures.at("no person found"), 1);
  const auto counts = s.CountsJson();
  EXPECT_EQ(counts["frames"], 5);
  EXPECT_EQ(counts["frames_person_present"], 4);
  EXPECT_EQ(counts["false_detections"], 1);
  const auto frames = s.FramesJson();
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_NEAR(frames[0]["torso_yaw_error_deg"].get<double>(), 2.0, 1e-6);
  EXPECT_EQ(frames[3]["reason"], "no person found");
  EXPECT_FALSE(frames[2].contains("torso_yaw_deg"));
}

TEST(ScoringTest, FloorPositionAndPosture) {
  SequenceScorer s(Output::kFloorPosition | Output::kPosture);
  common::Estimate e;
  e.valid = true;
  e.floor_position_world_m = Eigen::Vector3d(0.3, 5.0, 0.4);  // y is ignored
  e.posture = common::Posture::kStanding;
  s.Add(0, e, Truth(0, 0, 0));
  e.floor_position_world_m = Eigen::Vector3d(1.0, 0.0, 1.0);
  e.posture = common::Posture::kStanding;
  s.Add(1, e, Truth(0, 1.0, 1.0, true, common::Posture::kSitting));
  const auto f = s.Summary();
  EXPECT_NEAR(FigureValue(f, "floor_position.mean_error_m"), 0.25, 1e-12);  // (0.5 + 0) / 2
  EXPECT_NEAR(FigureValue(f, "floor_position.max_error_m"), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(FigureValue(f, "posture.accuracy_percent"), 50.0);
}

TEST(ScoringTest, UndeclaredFieldsAreIgnoredAndNoFramesGiveNaN) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  common::Estimate e = Yaw(5.0);
  e.floor_position_world_m = Eigen::Vector3d::Zero();  // not declared: not scored
  s.Add(0, e, Truth(0, 3, 3, /*present=*/false));
  const auto f = s.Summary();
  for (const Figure& fig : f) EXPECT_EQ(fig.name.rfind("floor_position", 0), std::string::npos);
  EXPECT_TRUE(std::isnan(FigureValue(f, "detection.dp_percent")));
  EXPECT_TRUE(std::isnan(FigureValue(f, "torso_yaw.mean_error_deg")));
  // NaN is written as null, never as a number.
  EXPECT_TRUE(FiguresToJson(f)["torso_yaw.mean_error_deg"]["value"].is_null());
  EXPECT_EQ(FiguresToJson(f)["torso_yaw.mean_error_deg"]["better"], "lower");
  EXPECT_EQ(FiguresToJson(f)["detection.dp_percent"]["better"], "higher");
}

}  // namespace
}  // namespace posebench::bench

namespace posebench::bench {
namespace {

TEST(ScoringTest, LyingFramesAreNotScoredForYawAndReasonsGroupByPhrase) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  s.Add(0, Yaw(0.0), Truth(0.0, 0, 0));
  s.Add(1, Yaw(0.0), Truth(90.0, 0, 0, true, common::Posture::kLying));  // yaw undefined: skipped
  common::Estimate failed;
  failed.reason = "no person found (3 objects; largest: 120 points)";
  s.Add(2, failed, Truth(0.0, 0, 0));
  failed.reason = "no person found (5 objects; largest: 90 points)";
  s.Add(3, failed, Truth(0.0, 0, 0));
  const auto f = s.Summary();
  EXPECT_DOUBLE_EQ(FigureValue(f, "torso_yaw.mean_error_deg"), 0.0);
  EXPECT_NEAR(FigureValue(f, "torso_yaw.dp_percent"), 100.0 / 3.0, 1e-9);  // 1 of 3 upright frames
  EXPECT_DOUBLE_EQ(FigureValue(f, "detection.dp_percent"), 50.0);        // lying still counts here
  const auto failures = s.Failures();
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures.at("no person found"), 2);
  // The frame keeps its details.
  EXPECT_EQ(s.FramesJson()[3]["reason"], "no person found (5 objects; largest: 90 points)");
}

}  // namespace
}  // namespace posebench::bench
