#include "algorithms/kinect_skeleton/kinect_skeleton.h"

#include <cmath>

#include <gtest/gtest.h>

#include "algorithms/common/rotation.h"

namespace posebench::kinect_skeleton {
namespace {

using common::NiteJoint;

// A camera 1.2 m up at world z = 3, looking along world -Z (OpenCV frame: x right, y down, z
// forward): facing -Z, the camera's right is world +X, its down world -Y.
Eigen::Isometry3d CameraPose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 1, 0, 0,
                 0, -1, 0,
                 0, 0, -1;
  T.translation() = Eigen::Vector3d(0.0, 1.2, 3.0);
  return T;
}

// A NiTE user standing at world (x, 0, z), turned yaw_rad to their own left from facing the
// camera (world +Z), every joint tracked: written in the camera frame, as NiTE reports it.
common::SkeletonDetection User(int id, double x, double z, double yaw_rad) {
  const Eigen::Isometry3d T_camera_world = CameraPose().inverse();
  // Body frame: x the person's left, y up, z forward; facing +Z the left is world +X.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  auto at = [&](double left, double up, double forward) {
    return T_camera_world * (Eigen::Vector3d(x, 0.0, z) + R * Eigen::Vector3d(left, up, forward));
  };
  common::SkeletonDetection u;
  u.user_id = id;
  u.joints_camera_m[Index(NiteJoint::kHead)] = at(0, 1.62, 0);
  u.joints_camera_m[Index(NiteJoint::kNeck)] = at(0, 1.42, 0);
  u.joints_camera_m[Index(NiteJoint::kTorso)] = at(0, 1.15, 0);
  u.joints_camera_m[Index(NiteJoint::kLeftShoulder)] = at(0.18, 1.40, 0);
  u.joints_camera_m[Index(NiteJoint::kRightShoulder)] = at(-0.18, 1.40, 0);
  u.joints_camera_m[Index(NiteJoint::kLeftElbow)] = at(0.2, 1.12, 0);
  u.joints_camera_m[Index(NiteJoint::kRightElbow)] = at(-0.2, 1.12, 0);
  u.joints_camera_m[Index(NiteJoint::kLeftHand)] = at(0.21, 0.86, 0);
  u.joints_camera_m[Index(NiteJoint::kRightHand)] = at(-0.21, 0.86, 0);
  u.joints_camera_m[Index(NiteJoint::kLeftHip)] = at(0.1, 0.92, 0);
  u.joints_camera_m[Index(NiteJoint::kRightHip)] = at(-0.1, 0.92, 0);
  u.joints_camera_m[Index(NiteJoint::kLeftKnee)] = at(0.1, 0.5, 0);
  u.joints_camera_m[Index(NiteJoint::kRightKnee)] = at(-0.1, 0.5, 0);
  u.joints_camera_m[Index(NiteJoint::kLeftFoot)] = at(0.1, 0.08, 0);
  u.joints_camera_m[Index(NiteJoint::kRightFoot)] = at(-0.1, 0.08, 0);
  u.confidence.fill(1.0);
  return u;
}

common::Observation WithUsers(std::vector<common::SkeletonDetection> users) {
  common::Observation o;
  common::CameraObservation& c = o.cameras.emplace_back();
  c.name = "kinect";
  c.T_world_camera = CameraPose();
  c.detections.kinect_skeleton = std::move(users);
  return o;
}

TEST(KinectSkeletonTest, NeedsTheDetectorChannelAndSaysWhyWithoutIt) {
  KinectSkeletonEstimator estimator{Options{}};
  EXPECT_EQ(estimator.Needs(), static_cast<common::Inputs>(common::Input::kKinectSkeleton));
  common::Observation without;
  without.cameras.emplace_back();
  EXPECT_EQ(common::MissingInputs(estimator.Needs(), without), "needs a kinect_skeleton detector");
  const common::Estimate e = estimator.Process(without);
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(e.failure, common::Failure::kMissingInput);
}

TEST(KinectSkeletonTest, EveryUserBecomesAPersonWithItsUserIdAsTrackId) {
  KinectSkeletonEstimator estimator{Options{}};
  const common::Estimate e = estimator.Process(WithUsers({User(3, -0.5, 0.2, common::DegToRad(30.0)), User(5, 0.8, -0.4, 0.0)}));
  ASSERT_TRUE(e.valid);
  ASSERT_EQ(e.people.size(), 2u);
  EXPECT_EQ(e.people[0].track_id, 3);
  EXPECT_EQ(e.people[1].track_id, 5);
  EXPECT_EQ(e.people[0].camera_index, 0);
  // The shoulders give the yaw relative to the camera: the person at (-0.5, 0.2) turned 30
  // degrees from world +Z, which points at the camera only roughly (it is 0.5 m to the side).
  const double bearing = std::atan2(0.0 - -0.5, 3.0 - 0.2);  // heading of the line to the camera
  EXPECT_NEAR(common::RadToDeg(*e.people[0].torso_yaw_rad), common::RadToDeg(common::DegToRad(30.0) - bearing), 1e-9);
  EXPECT_NEAR(*e.people[1].torso_yaw_rad, -std::atan2(-0.8, 3.4), 1e-9);
  // Joints come back to the world frame; the floor position is under the torso joint.
  const auto& joints = *e.people[1].joints_world_m;
  EXPECT_LT((joints[common::Index(common::Joint::kLWrist)] - Eigen::Vector3d(0.8 + 0.21, 0.86, -0.4)).norm(), 1e-12);
  EXPECT_LT((joints[common::Index(common::Joint::kHumanoidRoot)] - Eigen::Vector3d(0.8, 0.92, -0.4)).norm(), 1e-12);
  EXPECT_LT((joints[common::Index(common::Joint::kSkullbase)] - Eigen::Vector3d(0.8, 1.52, -0.4)).norm(), 1e-12);
  EXPECT_LT((*e.people[1].floor_position_world_m - Eigen::Vector3d(0.8, 0.0, -0.4)).norm(), 1e-12);
}

TEST(KinectSkeletonTest, UntrackedShouldersDropTheUserAndNobodyIsAValidAnswer) {
  KinectSkeletonEstimator estimator{Options{}};
  common::SkeletonDetection lost = User(2, 0.0, 0.0, 0.0);
  lost.confidence[Index(NiteJoint::kLeftShoulder)] = 0.0;
  const common::Estimate e = estimator.Process(WithUsers({lost}));
  EXPECT_TRUE(e.valid);
  EXPECT_TRUE(e.people.empty());
  Options strict;
  strict.min_shoulder_confidence = 1.0;
  KinectSkeletonEstimator strict_estimator{strict};
  common::SkeletonDetection inferred = User(2, 0.0, 0.0, 0.0);
  inferred.confidence[Index(NiteJoint::kRightShoulder)] = 0.5;
  EXPECT_TRUE(strict_estimator.Process(WithUsers({inferred})).people.empty());
  EXPECT_EQ(estimator.Process(WithUsers({inferred})).people.size(), 1u);
}

TEST(KinectSkeletonTest, OptionsAreChecked) {
  Options o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error));
  o.skullbase_fraction = 1.5;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("skullbase_fraction"), std::string::npos);
}

}  // namespace
}  // namespace posebench::kinect_skeleton
