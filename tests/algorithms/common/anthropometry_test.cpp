#include "algorithms/common/anthropometry.h"

#include <gtest/gtest.h>

namespace posebench::common {
namespace {

TEST(AnthropometryTest, SegmentLengthsFollowDrillisContini) {
  Anthropometry body;
  body.height_m = 1.70;
  const SegmentLengths l = body.Lengths();
  EXPECT_DOUBLE_EQ(l.upper_arm_m, 0.186 * 1.70);
  EXPECT_DOUBLE_EQ(l.forearm_m, 0.146 * 1.70);
  EXPECT_DOUBLE_EQ(l.thigh_m, 0.245 * 1.70);
  EXPECT_DOUBLE_EQ(l.shank_m, 0.246 * 1.70);
  EXPECT_DOUBLE_EQ(l.shoulder_width_m, 0.259 * 1.70);
  const SkeletonModel m = MakeSkeleton(l);
  EXPECT_NEAR(m.offset_in_parent_m[Index(Joint::kLElbow)].norm(), 0.186 * 1.70, 1e-12);
  EXPECT_NEAR(m.offset_in_parent_m[Index(Joint::kRKnee)].norm(), 0.245 * 1.70, 1e-12);
  EXPECT_NEAR((m.offset_in_parent_m[Index(Joint::kLShoulder)] -
               m.offset_in_parent_m[Index(Joint::kRShoulder)]).norm(),
              0.259 * 1.70, 1e-12);
  const double hip_to_shoulder = m.offset_in_parent_m[Index(Joint::kVl5)].y() +
                                 m.offset_in_parent_m[Index(Joint::kVc7)].y();
  EXPECT_NEAR(hip_to_shoulder, 0.288 * 1.70, 1e-12);
}

TEST(AnthropometryTest, GlobalScaleMultipliesAndOverridesReplace) {
  Anthropometry body;
  body.height_m = 1.80;
  body.global_scale = 0.9;
  body.overrides_m["forearm"] = 0.30;
  const SegmentLengths l = body.Lengths();
  EXPECT_DOUBLE_EQ(l.thigh_m, 0.9 * 0.245 * 1.80);
  EXPECT_DOUBLE_EQ(l.forearm_m, 0.9 * 0.30);
  EXPECT_DOUBLE_EQ(body.ScaledHeight(), 1.62);
}

TEST(AnthropometryTest, IsValidNamesTheProblem) {
  Anthropometry body;
  std::string error;
  EXPECT_TRUE(body.IsValid(&error));
  body.overrides_m["shin"] = 0.4;
  EXPECT_FALSE(body.IsValid(&error));
  EXPECT_NE(error.find("'shin'"), std::string::npos);
  EXPECT_NE(error.find("shank"), std::string::npos);  // lists the valid keys
  body.overrides_m.clear();
  body.height_m = 3.0;
  EXPECT_FALSE(body.IsValid(&error));
  EXPECT_NE(error.find("height_m"), std::string::npos);
}

}  // namespace
}  // namespace posebench::common
