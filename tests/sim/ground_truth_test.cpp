#include "sim/ground_truth.h"

#include <gtest/gtest.h>

#include "algorithms/common/anthropometry.h"
#include "algorithms/common/rotation.h"
#include "sim/scenario/rig.h"

namespace posebench::sim {
namespace {

using common::Dof;
using common::Index;
using common::Joint;

struct Person {
  common::SkeletonModel model;
  double root_height;
  common::BodyPose pose;
};

Person Standing() {
  common::Anthropometry body;
  const common::SegmentLengths l = body.Lengths();
  Person p{common::MakeSkeleton(l), common::RootHeight(l), {}};
  p.pose.root_position_m = Eigen::Vector3d(0, p.root_height, 0);
  return p;
}

TEST(GroundTruthTest, YawRelativeToCameraIsZeroWhenFacingItAndGrowsTurningLeft) {
  const Eigen::Vector3d person(0, 1, 0), camera(0, 1.2, 3);
  EXPECT_NEAR(YawRelativeToCamera(0.0, person, camera), 0.0, 1e-12);
  // Facing the camera at +Z means a heading of 0; a person who turns 30 degrees to their own
  // left (a +Y rotation, counter-clockwise seen from above) heads 30 degrees towards +X.
  EXPECT_NEAR(YawRelativeToCamera(common::DegToRad(30), person, camera), common::DegToRad(30), 1e-12);
  EXPECT_NEAR(std::abs(YawRelativeToCamera(common::kPi, person, camera)), common::kPi, 1e-12);
  // A camera to the person's side: facing +Z with the camera at +X is a quarter turn.
  EXPECT_NEAR(std::abs(YawRelativeToCamera(0.0, person, Eigen::Vector3d(3, 1, 0))), common::kPi / 2, 1e-12);
}

TEST(GroundTruthTest, TorsoYawFollowsTheSkeletonsTwistSign) {
  Person p = Standing();
  p.pose[Dof::kVl5Twist] = common::DegToRad(20);  // + turns to the person's left
  const PersonTruth t = MakePersonTruth(1, p.pose, common::ForwardKinematics(p.model, p.pose), p.root_height);
  EXPECT_NEAR(YawRelativeToCamera(t.torso_yaw_world_rad, Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 1, 3)),
              common::DegToRad(20), 1e-9);
}

TEST(GroundTruthTest, PostureFollowsPelvisHeightAndTrunkTilt) {
  Person p = Standing();
  EXPECT_EQ(MakePersonTruth(1, p.pose, common::ForwardKinematics(p.model, p.pose), p.root_height).posture,
            Posture::kStanding);
  // Bending forward 80 degrees keeps the pelvis high: still standing.
  common::BodyPose bend = p.pose;
  bend[Dof::kVl5Flexion] = common::DegToRad(80);
  EXPECT_EQ(MakePersonTruth(1, bend, common::ForwardKinematics(p.model, bend), p.root_height).posture,
            Posture::kStanding);
  common::BodyPose sit = p.pose;
  sit.root_position_m.y() = 0.5;
  EXPECT_EQ(MakePersonTruth(1, sit, common::ForwardKinematics(p.model, sit), p.root_height).posture,
            Posture::kSitting);
  common::BodyPose lie = p.pose;
  lie.root_position_m.y() = 0.1;
  lie.root_rotation = Eigen::Quaterniond(Eigen::AngleAxisd(-common::kPi / 2, Eigen::Vector3d::UnitX()));
  const PersonTruth t = MakePersonTruth(1, lie, common::ForwardKinematics(p.model, lie), p.root_height);
  EXPECT_EQ(t.posture, Posture::kLying);
  EXPECT_NEAR(t.floor_xz_m.x(), 0.0, 1e-12);
}

TEST(GroundTruthTest, ViewProjectsJointsAndReadsBoxesAndVisibilityFromLabels) {
  Person p = Standing();
  const common::SkeletonState state = common::ForwardKinematics(p.model, p.pose);
  const PersonTruth truth = MakePersonTruth(2, p.pose, state, p.root_height);
  const common::PinholeCamera cam = common::PinholeCamera::FromFov(320, 240, common::DegToRad(60));
  const Eigen::Isometry3d T_world_camera = LookAt({0, 1.0, 3.0}, {0, 1.0, 0});
  // Hand-made labels: person 2's left hand in a 5x4 block, right hand in a 3x3 block, head
  // 20x20, plus person 1 elsewhere. Depth: a wall right in front of the camera at 1 m hides
  // everything on the image's left half.
  cv::Mat part(240, 320, CV_8U, cv::Scalar(0)), person(240, 320, CV_8U, cv::Scalar(0));
  part(cv::Rect(10, 20, 5, 4)).setTo(Index(common::Segment::kLHand));
  person(cv::Rect(10, 20, 5, 4)).setTo(2);
  part(cv::Rect(300, 200, 3, 3)).setTo(Index(common::Segment::kRHand));
  person(cv::Rect(300, 200, 3, 3)).setTo(2);
  const Eigen::Vector2d skull = *cam.Project(T_world_camera.inverse() * truth.joints_world_m[Index(Joint::kSkullbase)]);
  const cv::Rect head_block(static_cast<int>(skull.x()) - 10, static_cast<int>(skull.y()) - 25, 20, 20);
  part(head_block).setTo(Index(common::Segment::kHead));
  person(head_block).setTo(2);
  person(cv::Rect(0, 100, 50, 10)).setTo(1);
  cv::Mat depth(240, 320, CV_32F, cv::Scalar(0.0f));
  depth(cv::Rect(0, 0, 160, 240)).setTo(1.0f);

  const PersonView v = MakePersonView(truth, state, cam, T_world_camera, depth, part, person);
  EXPECT_EQ(v.mask_pixels, 20 + 9 + 400);
  EXPECT_EQ(v.left_hand_box, cv::Rect(10, 20, 5, 4));
  EXPECT_EQ(v.right_hand_box, cv::Rect(300, 200, 3, 3));
  // Facing the camera: the face box lies inside the head's pixels.
  EXPECT_GT(v.face_box.area(), 0);
  EXPECT_EQ(v.face_box & head_block, v.face_box);
  for (int j = 0; j < common::kNumJoints; ++j) {
    const auto uv = cam.Project(T_world_camera.inverse() * truth.joints_world_m[j]);
    ASSERT_TRUE(uv.has_value());
    EXPECT_TRUE(v.in_view[j]);
    EXPECT_LT((v.joints_px[j] - *uv).norm(), 1e-9);
    // The wall at 1 m hides the joints projected on the left half (the person's right side
    // and the midline pixels left of centre); the right half has no depth, so it is visible.
    EXPECT_EQ(v.visible[j], std::lround(uv->x()) >= 160) << common::JointName(static_cast<Joint>(j));
  }
  EXPECT_NEAR(v.torso_yaw_rad, 0.0, 1e-9);
}

TEST(GroundTruthTest, FaceBoxOfATurnedHeadHoldsItsCheekAndItsMiddle) {
  // A face turned 70 degrees still shows cheek and temple back to the near ear: the box spans
  // from the face's edge past the head's middle (the skull base's projection), and shrinks
  // towards the face's side, not to the nose alone. Facing the camera it is the whole width.
  const common::PinholeCamera cam = common::PinholeCamera::FromFov(320, 240, common::DegToRad(60));
  const Eigen::Isometry3d T_world_camera = LookAt({0, 1.6, 1.5}, {0, 1.6, 0});
  cv::Mat part(240, 320, CV_8U, cv::Scalar(Index(common::Segment::kHead)));
  cv::Mat person(240, 320, CV_8U, cv::Scalar(1));
  const cv::Mat depth;
  auto view = [&](double yaw_deg, double* skull_x) {
    Person p = Standing();
    p.pose.root_rotation = Eigen::Quaterniond(Eigen::AngleAxisd(common::DegToRad(yaw_deg), Eigen::Vector3d::UnitY()));
    const common::SkeletonState state = common::ForwardKinematics(p.model, p.pose);
    const PersonTruth truth = MakePersonTruth(1, p.pose, state, p.root_height);
    *skull_x = cam.Project(T_world_camera.inverse() * truth.joints_world_m[Index(Joint::kSkullbase)])->x();
    return MakePersonView(truth, state, cam, T_world_camera, depth, part, person);
  };
  double front_x = 0.0, turned_x = 0.0;
  const PersonView front = view(0.0, &front_x);
  const PersonView turned = view(70.0, &turned_x);
  EXPECT_NEAR(common::RadToDeg(turned.head_yaw_rad), 70.0, 1.0);
  ASSERT_GT(front.face_box.area(), 0);
  ASSERT_GT(turned.face_box.area(), 0);
  EXPECT_NEAR(front.face_box.x + 0.5 * front.face_box.width, front_x, 1.5);  // symmetric
  EXPECT_LT(turned.face_box.x, turned_x);
  EXPECT_GT(turned.face_box.x + turned.face_box.width, turned_x);
  EXPECT_LT(turned.face_box.width, front.face_box.width);
  EXPECT_GT(turned.face_box.width, front.face_box.width / 3);  // cos 70 deg of a flat face would be 0.34
}

}  // namespace
}  // namespace posebench::sim
