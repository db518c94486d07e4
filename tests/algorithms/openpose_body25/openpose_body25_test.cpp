#include "algorithms/openpose_body25/openpose_body25.h"

#include <cmath>

#include <gtest/gtest.h>

namespace posebench::openpose_body25 {
namespace {

using common::Body25;
using common::Joint;

common::KeypointDetection Person(double x0) {
  common::KeypointDetection p;
  for (int k = 0; k < common::kNumBody25; ++k) {
    p.keypoints_px[k] = Eigen::Vector2d(x0 + k, 100.0 + 10.0 * k);
    p.confidence[k] = 0.8;
  }
  return p;
}

common::Observation With(std::vector<common::KeypointDetection> people) {
  common::Observation o;
  o.cameras.emplace_back();  // camera 0 has no detector
  common::CameraObservation& c = o.cameras.emplace_back();
  c.detections.openpose_body25 = std::move(people);
  return o;
}

TEST(OpenPoseBody25Test, KeypointsBecomeImageJointsOfTheDetectorsCamera) {
  OpenPoseBody25Estimator estimator{Options{}};
  EXPECT_EQ(estimator.Gives(), static_cast<common::Outputs>(common::Output::kImageJoints));
  common::KeypointDetection a = Person(10.0);
  a.confidence[common::Index(Body25::kLWrist)] = 0.05;  // below min_confidence: not given
  const common::Estimate e = estimator.Process(With({a, Person(300.0)}));
  ASSERT_TRUE(e.valid);
  ASSERT_EQ(e.people.size(), 2u);
  const common::PersonEstimate& p = e.people[0];
  EXPECT_EQ(p.camera_index, 1);
  EXPECT_EQ(p.track_id, 0);  // OpenPose has no identities
  const auto& j = *p.joints_px;
  EXPECT_EQ(j[common::Index(Joint::kRElbow)], a.keypoints_px[common::Index(Body25::kRElbow)]);
  EXPECT_EQ(j[common::Index(Joint::kHumanoidRoot)], a.keypoints_px[common::Index(Body25::kMidHip)]);
  EXPECT_EQ(j[common::Index(Joint::kVc7)], a.keypoints_px[common::Index(Body25::kNeck)]);
  EXPECT_TRUE(std::isnan(j[common::Index(Joint::kLWrist)].x()));
  EXPECT_TRUE(std::isnan(j[common::Index(Joint::kSkullbase)].x()));  // no BODY_25 keypoint
  // The head is the ears' midpoint.
  EXPECT_EQ(*p.head_px, 0.5 * (a.keypoints_px[common::Index(Body25::kLEar)] + a.keypoints_px[common::Index(Body25::kREar)]));
}

TEST(OpenPoseBody25Test, FewKeypointsAreNoPersonAndNobodyIsValid) {
  OpenPoseBody25Estimator estimator{Options{}};
  common::KeypointDetection sparse = Person(0.0);
  sparse.confidence.fill(0.0);
  sparse.confidence[common::Index(Body25::kNeck)] = sparse.confidence[common::Index(Body25::kNose)] = 0.9;
  const common::Estimate e = estimator.Process(With({sparse}));
  EXPECT_TRUE(e.valid);
  EXPECT_TRUE(e.people.empty());
  common::Observation none;
  none.cameras.emplace_back();
  EXPECT_EQ(estimator.Process(none).failure, common::Failure::kMissingInput);
  Options bad;
  bad.min_keypoints = 0;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("min_keypoints"), std::string::npos);
}

}  // namespace
}  // namespace posebench::openpose_body25
