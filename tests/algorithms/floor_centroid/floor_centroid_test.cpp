#include "algorithms/floor_centroid/floor_centroid.h"

#include <gtest/gtest.h>

#include "tests/testing/synthetic_depth.h"

namespace posebench::floor_centroid {
namespace {

using testing::Box;
using testing::BoxPerson;
using testing::ObserveWithKinect;

TEST(FloorCentroidTest, DeclaresDepthInFloorPositionAndPostureOut) {
  FloorCentroidEstimator estimator{FloorCentroidEstimator::Options{}};
  EXPECT_EQ(estimator.Name(), "floor_centroid");
  EXPECT_EQ(estimator.Needs(), static_cast<common::Inputs>(common::Input::kDepth));
  EXPECT_EQ(estimator.Gives(), common::Output::kFloorPosition | common::Output::kPosture);
}

TEST(FloorCentroidTest, FloorPositionIsTheCentroidOfTheVisibleSurface) {
  FloorCentroidEstimator estimator{FloorCentroidEstimator::Options{}};
  const auto e = estimator.Process(ObserveWithKinect(BoxPerson(0.8, -0.6, 0.0)));
  ASSERT_TRUE(e.valid) << common::FailureText(e);
  ASSERT_TRUE(e.people.at(0).floor_position_world_m.has_value());
  const Eigen::Vector3d& p = *e.people.at(0).floor_position_world_m;
  EXPECT_EQ(p.y(), 0.0);
  EXPECT_NEAR(p.x(), 0.8, 0.05);
  // The camera sees the front (z = -0.48 to -0.5) and a side: the centroid lies between the
  // body's axis and its front, the bias the header describes.
  EXPECT_GT(p.z(), -0.6);
  EXPECT_LT(p.z(), -0.47);
  EXPECT_EQ(e.people.at(0).posture, common::Posture::kStanding);
}

TEST(FloorCentroidTest, PostureFromTheTopHeight) {
  FloorCentroidEstimator estimator{FloorCentroidEstimator::Options{}};
  const auto posture_of = [&](const std::vector<Box>& boxes) {
    estimator.Reset(common::Background{});
    const auto e = estimator.Process(ObserveWithKinect(boxes));
    EXPECT_TRUE(e.valid) << common::FailureText(e);
    return e.people.at(0).posture.value_or(common::Posture::kStanding);
  };
  // The shortest avatar standing (1.52 m) and the tallest (1.90 m).
  EXPECT_EQ(posture_of(BoxPerson(0.0, 0.0, 0.0, 1.52)), common::Posture::kStanding);
  EXPECT_EQ(posture_of(BoxPerson(0.0, 0.0, 0.0, 1.90)), common::Posture::kStanding);
  // Seated tops: 0.78 of the stature for every avatar (1.19 m to 1.46 m).
  EXPECT_EQ(posture_of(BoxPerson(0.0, 0.0, 0.0, 1.46)), common::Posture::kSitting);
  EXPECT_EQ(posture_of(BoxPerson(0.0, 0.0, 0.0, 1.19)), common::Posture::kSitting);
  // Lying: 0.3 m high, as long as a person.
  EXPECT_EQ(posture_of({{0.0, 0.0, 1.2, Eigen::Vector3d(0.45, 0.3, 1.75), 0.0}}),
            common::Posture::kLying);
}

TEST(FloorCentroidTest, ThresholdsAreOptions) {
  FloorCentroidEstimator::Options options;
  std::string error;
  ASSERT_TRUE(common::SetOptionField(options.Fields(), "sitting_max_height_m", "1.8", &error))
      << error;
  ASSERT_TRUE(common::SetOptionField(options.Fields(), "segmenter.min_points", "100", &error))
      << error;
  EXPECT_EQ(options.segmenter.min_points, 100);
  FloorCentroidEstimator estimator(options);
  const auto e = estimator.Process(ObserveWithKinect(BoxPerson(0.0, 0.0, 0.0, 1.75)));
  ASSERT_TRUE(e.valid) << common::FailureText(e);
  EXPECT_EQ(e.people.at(0).posture, common::Posture::kSitting);  // 1.75 m is below the raised threshold

  EXPECT_FALSE(common::SetOptionField(options.Fields(), "sitting_height", "1", &error));
  EXPECT_NE(error.find("sitting_max_height_m"), std::string::npos) << error;  // the list

  FloorCentroidEstimator::Options swapped;
  swapped.lying_max_height_m = swapped.sitting_max_height_m;
  EXPECT_FALSE(swapped.IsValid(&error));
  EXPECT_NE(error.find("lying_max_height_m"), std::string::npos) << error;
  FloorCentroidEstimator::Options bad_segmenter;
  bad_segmenter.segmenter.max_jump_m = -1.0;
  EXPECT_FALSE(bad_segmenter.IsValid(&error));
  EXPECT_EQ(error.rfind("segmenter.max_jump_m", 0), 0u) << error;
}

TEST(FloorCentroidTest, NoPersonIsAnInvalidEstimateWithAReason) {
  FloorCentroidEstimator estimator{FloorCentroidEstimator::Options{}};
  const auto e = estimator.Process(ObserveWithKinect({}));
  EXPECT_FALSE(e.valid);
  EXPECT_TRUE(e.people.empty());
  EXPECT_EQ(e.failure, common::Failure::kNoPersonFound);
  EXPECT_FALSE(e.failure_detail.empty());
}

}  // namespace
}  // namespace posebench::floor_centroid
