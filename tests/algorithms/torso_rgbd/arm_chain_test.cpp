// The arm's joints from the fitted upper arm and the hand (arm_chain.h), against arms built by
// hand: the wrist behind the hand, an elbow the fit got right left alone, a misfit moved.
#include "algorithms/torso_rgbd/arm_chain.h"

#include <gtest/gtest.h>

#include <cmath>

namespace posebench::torso_rgbd {
namespace {

constexpr double kUpper = 0.30, kForearm = 0.26;

// A right arm hanging in the camera frame (y down): shoulder 2 m ahead, elbow bent forward.
struct Arm {
  Eigen::Vector3d shoulder{0.2, -0.3, 2.0};
  Eigen::Vector3d elbow = shoulder + Eigen::Vector3d(0.0, kUpper, 0.0);
  // Forearm forward and down at 45 degrees towards the camera (-z).
  Eigen::Vector3d wrist = elbow + Eigen::Vector3d(0.0, 1.0, -1.0).normalized() * kForearm;
};

ArmChainInput InputFor(const Arm& arm, const Eigen::Vector3d& elbow_fit) {
  ArmChainInput in;
  in.shoulder_m = arm.shoulder;
  in.elbow_fit_m = elbow_fit;
  in.wrist_m = arm.wrist;
  in.down = Eigen::Vector3d::UnitY();
  in.upper_arm_m = kUpper;
  in.forearm_m = kForearm;
  in.forearm_tolerance = 0.35;
  return in;
}

TEST(BehindSurfaceTest, MovesAlongTheViewingRayByTheDepth) {
  const Eigen::Vector3d p(0.3, -0.4, 1.2);  // 1.3 m from the camera
  const Eigen::Vector3d q = BehindSurface(p, 0.04);
  EXPECT_NEAR(q.norm(), 1.34, 1e-12);
  EXPECT_NEAR(q.normalized().dot(p.normalized()), 1.0, 1e-12);
  // The camera's centre itself has no ray: it stays.
  EXPECT_EQ(BehindSurface(Eigen::Vector3d::Zero(), 0.04), Eigen::Vector3d::Zero());
}

TEST(WristBehindHandTest, TheWristLiesBackFromTheHandTowardsTheElbow) {
  const Eigen::Vector3d hand(0.2, 0.1, 1.8), elbow(0.2, -0.2, 2.2);  // 0.5 m apart
  const Eigen::Vector3d wrist = WristBehindHand(hand, elbow, 0.05);
  EXPECT_NEAR((wrist - hand).norm(), 0.05, 1e-12);
  EXPECT_NEAR((wrist - hand).dot(elbow - hand) / (0.05 * 0.5), 1.0, 1e-12);
  // Never past the elbow, and the hand itself with no distance or no direction.
  EXPECT_LT((WristBehindHand(hand, elbow, 0.8) - elbow).norm(), 1e-12);
  EXPECT_EQ(WristBehindHand(hand, elbow, 0.0), hand);
  EXPECT_EQ(WristBehindHand(hand, hand, 0.05), hand);
}

TEST(ArmChainTest, AGoodFitKeepsItsElbow) {
  const Arm arm;
  // The fit's elbow 2 cm off: well within the forearm's tolerance.
  const Eigen::Vector3d fit = arm.elbow + Eigen::Vector3d(0.02, 0.0, 0.0);
  const ArmChain chain = ChainFromWrist(InputFor(arm, fit));
  EXPECT_FALSE(chain.elbow_moved);
  EXPECT_EQ(chain.elbow_m, fit);
  EXPECT_EQ(chain.wrist_m, arm.wrist);
}

TEST(ArmChainTest, AMisfitElbowMovesToWhereBothLengthsHold) {
  const Arm arm;
  // The upper arm's points were the back's, side on: the fit's elbow up behind the shoulder,
  // far from the forearm's length away from the wrist.
  const Eigen::Vector3d fit = arm.shoulder + Eigen::Vector3d(0.0, 0.1, 0.28);
  ASSERT_GT(std::abs((fit - arm.wrist).norm() - kForearm), 0.35 * kForearm);
  const ArmChain chain = ChainFromWrist(InputFor(arm, fit));
  EXPECT_TRUE(chain.elbow_moved);
  EXPECT_NEAR((chain.elbow_m - arm.shoulder).norm(), kUpper, 1e-9);
  EXPECT_NEAR((chain.elbow_m - chain.wrist_m).norm(), kForearm, 1e-9);
  // The misfit lies on the true elbow's side of the shoulder-wrist line, in the plane of the
  // arm: the circle's nearest point is the true elbow.
  EXPECT_LT((chain.elbow_m - arm.elbow).norm(), 1e-9);
}

TEST(ArmChainTest, AWristOutOfReachPutsTheElbowOnTheStraightArm) {
  Arm arm;
  // The wrist 0.8 m straight below the shoulder: farther than both segments reach.
  arm.wrist = arm.shoulder + Eigen::Vector3d(0.0, 0.8, 0.0);
  const ArmChain chain = ChainFromWrist(InputFor(arm, arm.shoulder + Eigen::Vector3d(0.1, 0.1, 0.0)));
  EXPECT_TRUE(chain.elbow_moved);
  EXPECT_LT((chain.elbow_m - (arm.shoulder + Eigen::Vector3d(0.0, 0.8 * kUpper / (kUpper + kForearm), 0.0))).norm(), 1e-12);
}

TEST(ArmChainTest, AWristOnTheShoulderDoesNotDivide) {
  Arm arm;
  arm.wrist = arm.shoulder;  // degenerate: the wrist's point at the shoulder
  const ArmChain chain = ChainFromWrist(InputFor(arm, arm.shoulder + Eigen::Vector3d(0.0, 0.0, 0.0)));
  EXPECT_TRUE(chain.elbow_moved);
  EXPECT_TRUE(chain.elbow_m.allFinite());
  EXPECT_NEAR((chain.elbow_m - arm.shoulder).norm(), kUpper, 1e-12);
}

}  // namespace
}  // namespace posebench::torso_rgbd
