#include "sim/motion/clips.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::sim {
namespace {

using common::BodyPose;
using common::Dof;
using common::EndSite;
using common::Joint;
using common::RadToDeg;

constexpr double kFrame = 1.0 / 30.0;

common::SegmentLengths Lengths175() {
  common::Anthropometry a;
  a.height_m = 1.75;
  return a.Lengths();
}

std::unique_ptr<Motion> Clip(ClipParams p) {
  std::string error;
  auto m = MakeClip(p, Lengths175(), &error);
  EXPECT_TRUE(m) << error;
  return m;
}
std::unique_ptr<Motion> Clip(const std::string& name) {
  ClipParams p;
  p.name = name;
  return Clip(p);
}

double LowestFoot(const common::SkeletonState& s) {
  double lo = 1e9;
  for (EndSite e : {EndSite::kLHeel, EndSite::kLToe, EndSite::kRHeel, EndSite::kRToe}) {
    lo = std::min(lo, s.end_site_world_m[Index(e)].y());
  }
  return lo;
}

double Heading(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d f = T.linear() * Eigen::Vector3d::UnitZ();
  return std::atan2(f.x(), f.z());
}
double FootHeading(const common::SkeletonState& s, EndSite toe, EndSite heel) {
  const Eigen::Vector3d d = s.end_site_world_m[Index(toe)] - s.end_site_world_m[Index(heel)];
  return std::atan2(d.x(), d.z());
}
double AngleDiffDeg(double a_rad, double b_rad) { return RadToDeg(std::abs(common::WrapAngle(a_rad - b_rad))); }

TEST(ClipsTest, EveryClipBuildsSamplesFiniteWithinLimits) {
  const auto model = common::MakeSkeleton(Lengths175());
  for (const std::string& name : ClipNames()) {
    ClipParams p;
    p.name = name;
    if (name == "follow_path") p.path_xz_m = {{0, 0}, {1, 2}, {-1, 3}};
    if (name == "lift_bottle") p.prop = ClipProp{Eigen::Vector3d(-0.1, 1.0, 0.6), 0.3, 0.035};
    auto m = Clip(p);
    ASSERT_TRUE(m) << name;
    EXPECT_EQ(m->Name(), name);
    EXPECT_GT(m->DurationS(), 1.0) << name;
    int clamped = 0;
    for (double t = 0; t <= m->DurationS() + 1e-9; t += kFrame) {
      BodyPose pose = m->Sample(t);
      ASSERT_TRUE(pose.root_position_m.allFinite()) << name << " t=" << t;
      ASSERT_TRUE(pose.root_rotation.coeffs().allFinite()) << name;
      for (double v : pose.dof_rad) ASSERT_TRUE(std::isfinite(v)) << name;
      const int c = common::ClampToLimits(&pose);
      EXPECT_EQ(c, 0) << name << " t=" << t;
      clamped += c;
      // Nothing goes through the floor.
      const auto s = common::ForwardKinematics(model, m->Sample(t));
      for (int j = 0; j < common::kNumJoints; ++j) EXPECT_GT(s.T_world_joint[j].translation().y(), -0.02) << name;
    }
    if (clamped) ADD_FAILURE() << name << " clamped " << clamped << " values";
  }
}

TEST(ClipsTest, UnknownClipAndBadParametersGiveClearErrors) {
  std::string error;
  ClipParams p;
  p.name = "moonwalk";
  EXPECT_FALSE(MakeClip(p, Lengths175(), &error));
  EXPECT_NE(error.find("moonwalk"), std::string::npos);
  EXPECT_NE(error.find("walk_rectangle"), std::string::npos) << error;
  p.name = "walk_line";
  p.speed_mps = -1;
  EXPECT_FALSE(MakeClip(p, Lengths175(), &error));
  EXPECT_NE(error.find("walk_line"), std::string::npos);
  EXPECT_NE(error.find("speed_mps"), std::string::npos) << error;
  p = ClipParams();
  p.name = "raise_hand";
  p.side = "middle";
  EXPECT_FALSE(MakeClip(p, Lengths175(), &error));
  EXPECT_NE(error.find("side"), std::string::npos) << error;
  p = ClipParams();
  p.name = "follow_path";
  EXPECT_FALSE(MakeClip(p, Lengths175(), &error));
  EXPECT_NE(error.find("path_xz_m"), std::string::npos) << error;
}

TEST(ClipsTest, StandingAndWalkingFeetOnTheFloor) {
  const auto model = common::MakeSkeleton(Lengths175());
  for (const char* name : {"stand", "raise_hand", "wave", "turn_torso", "bend_forward", "stretch",
                           "walk_line", "walk_rectangle", "turn_in_place", "head_turn", "enter_view",
                           "leave_view", "point_sideways", "raise_both_hands", "hand_to_face"}) {
    auto m = Clip(name);
    for (double t = 0; t <= m->DurationS(); t += kFrame) {
      const auto s = common::ForwardKinematics(model, m->Sample(t));
      EXPECT_NEAR(LowestFoot(s), 0.0, 0.02) << name << " t=" << t;
    }
  }
}

TEST(ClipsTest, StandingStartsAtOriginFacingZ) {
  for (const char* name : {"stand", "walk_line", "turn_in_place", "head_turn", "sit_on_chair", "leave_view"}) {
    const BodyPose p = Clip(name)->Sample(0);
    EXPECT_NEAR(p.root_position_m.x(), 0, 0.01) << name;
    EXPECT_NEAR(p.root_position_m.z(), 0, 0.01) << name;
    EXPECT_NEAR(RadToDeg(PlacementOf(p).yaw_rad), 0, 1) << name;
  }
}

TEST(ClipsTest, WalkLineSpeedAndDistance) {
  for (double speed : {0.6, 1.0, 1.6}) {
    ClipParams p;
    p.name = "walk_line";
    p.speed_mps = speed;
    p.distance_m = 5.0;
    auto m = Clip(p);
    // Cruise: skip the ramps.
    const double t0 = 1.0, t1 = 5.0 / speed - 0.5;
    const double d = (m->Sample(t1).root_position_m - m->Sample(t0).root_position_m).norm();
    EXPECT_NEAR(d / (t1 - t0), speed, 0.03 * speed);
    const BodyPose end = m->Sample(m->DurationS());
    EXPECT_NEAR(end.root_position_m.z(), 5.0, 0.02);
    EXPECT_NEAR(end.root_position_m.x(), 0.0, 0.02);
  }
}

TEST(ClipsTest, WalkHasAGaitCycle) {
  auto m = Clip("walk_line");
  double hip_min = 1, hip_max = -1, knee_max = 0, root_min = 9, root_max = 0, arm_max = -1;
  for (double t = 1.0; t < 3.0; t += 0.01) {
    const BodyPose p = m->Sample(t);
    hip_min = std::min(hip_min, p[Dof::kLHipFlexion]);
    hip_max = std::max(hip_max, p[Dof::kLHipFlexion]);
    knee_max = std::max(knee_max, p[Dof::kLKneeFlexion]);
    arm_max = std::max(arm_max, p[Dof::kRShoulderFlexion]);
    root_min = std::min(root_min, p.root_position_m.y());
    root_max = std::max(root_max, p.root_position_m.y());
  }
  EXPECT_LT(RadToDeg(hip_min), -8);
  EXPECT_GT(RadToDeg(hip_max), 15);
  EXPECT_GT(RadToDeg(knee_max), 45);
  EXPECT_GT(RadToDeg(arm_max), 6);
  EXPECT_GT(root_max - root_min, 0.01);  // pelvis bob
  EXPECT_LT(root_max - root_min, 0.08);
  // The foot on the floor stays (nearly) planted: its ankle slides at under 15 % of the speed.
  const auto model = common::MakeSkeleton(Lengths175());
  const double ankle_h = Lengths175().ankle_height_m;
  double slide = 0;
  int n = 0;
  for (double t = 1.0; t < 3.0; t += 0.01) {
    const auto s0 = common::ForwardKinematics(model, m->Sample(t));
    const auto s1 = common::ForwardKinematics(model, m->Sample(t + 0.01));
    for (Joint j : {Joint::kLAnkle, Joint::kRAnkle}) {
      if (s0.Position(j).y() > ankle_h + 0.01) continue;
      Eigen::Vector3d v = (s1.Position(j) - s0.Position(j)) / 0.01;
      v.y() = 0;
      slide += v.norm();
      ++n;
    }
  }
  ASSERT_GT(n, 20);
  EXPECT_LT(slide / n, 0.15 * 1.0);
}

TEST(ClipsTest, WalkRectangleReturnsToStartAndTurns) {
  for (const char* side : {"left", "right"}) {
    ClipParams p;
    p.name = "walk_rectangle";
    p.side = side;
    auto m = Clip(p);
    const BodyPose end = m->Sample(m->DurationS());
    EXPECT_NEAR(end.root_position_m.x(), 0, 0.05);
    EXPECT_NEAR(end.root_position_m.z(), 0, 0.05);
    // Travelled the perimeter: 2 * (2 + 3) m at 1 m/s.
    EXPECT_GT(m->DurationS(), 10.0);
    // At the middle of the second side it walks along +-X.
    const double t = 0.6 + 3.0 + 1.0;
    const BodyPose mid = m->Sample(t);
    EXPECT_NEAR(RadToDeg(PlacementOf(mid).yaw_rad), std::string(side) == "left" ? 90 : -90, 8) << side;
    // The heading changes smoothly: no more than 6 degrees per frame.
    double prev = PlacementOf(m->Sample(0)).yaw_rad;
    for (double tt = kFrame; tt < m->DurationS(); tt += kFrame) {
      const double y = PlacementOf(m->Sample(tt)).yaw_rad;
      EXPECT_LT(AngleDiffDeg(y, prev), 6.0) << tt;
      prev = y;
    }
  }
}

TEST(ClipsTest, FollowPathVisitsItsPoints) {
  ClipParams p;
  p.name = "follow_path";
  p.path_xz_m = {{1, 0}, {1, 2}, {3, 2}};
  auto m = Clip(p);
  const BodyPose start = m->Sample(0), end = m->Sample(m->DurationS());
  EXPECT_NEAR(start.root_position_m.x(), 1, 0.02);
  EXPECT_NEAR(end.root_position_m.x(), 3, 0.02);
  EXPECT_NEAR(end.root_position_m.z(), 2, 0.02);
  EXPECT_NEAR(m->DurationS(), 4.0 / 1.0 + 0.6 + 0.5, 0.01);
}

TEST(ClipsTest, TurnInPlaceReachesEightHeadings) {
  const auto model = common::MakeSkeleton(Lengths175());
  for (const char* side : {"left", "right"}) {
    ClipParams p;
    p.name = "turn_in_place";
    p.side = side;
    auto m = Clip(p);
    const double dir = std::string(side) == "left" ? 1 : -1;
    // Middle of each hold: hold 1 s, turn 0.8 s.
    for (int k = 0; k < 8; ++k) {
      const double t = k * 1.8 + 0.5;
      const double yaw = common::TorsoYawWorld(common::ForwardKinematics(model, m->Sample(t)));
      EXPECT_LT(AngleDiffDeg(yaw, dir * common::DegToRad(45.0 * k)), 3.0) << side << " k=" << k;
    }
    const BodyPose end = m->Sample(m->DurationS());
    EXPECT_LT(AngleDiffDeg(PlacementOf(end).yaw_rad, 0), 1.0);
  }
}

TEST(ClipsTest, HeadTurnReachesPlusMinus180InTenDegreeSteps) {
  const auto model = common::MakeSkeleton(Lengths175());
  ClipParams p;
  p.name = "head_turn";
  auto m = Clip(p);
  // Sample at 30 fps and collect the head yaw of frames where the head is still.
  std::vector<double> held;
  double prev = 1e9;
  for (double t = 0; t <= m->DurationS(); t += kFrame) {
    const auto s = common::ForwardKinematics(model, m->Sample(t));
    const double yaw = RadToDeg(Heading(s.T_world_joint[Index(Joint::kSkullbase)]));
    if (std::abs(yaw - prev) < 0.01 && (held.empty() || std::abs(held.back() - yaw) > 1.0)) held.push_back(yaw);
    prev = yaw;
  }
  // 0, +10..+180, 0, -10..-180: every step is held for a few frames.
  ASSERT_EQ(held.size(), 1u + 18u + 1u + 18u);
  for (int k = 0; k <= 18; ++k) EXPECT_NEAR(std::abs(held[k]), 10.0 * k, 0.1) << k;
  EXPECT_GT(held[9], 0);  // + is towards the person's left first
  for (int k = 1; k <= 18; ++k) EXPECT_NEAR(std::abs(held[19 + k]), 10.0 * k, 0.1) << k;
  EXPECT_LT(held[20], 0);
  // Holds last at least 5 frames with the default 0.2 s.
  ClipParams fast = p;
  fast.hold_s = 0.5;
  EXPECT_GT(Clip(fast)->DurationS(), m->DurationS() + 30 * 0.3);
}

TEST(ClipsTest, TurnTorsoReaches90RelativeToFeet) {
  const auto model = common::MakeSkeleton(Lengths175());
  auto m = Clip("turn_torso");
  double max_yaw = -1e9, min_yaw = 1e9, max_foot = 0, max_rel_pelvis = 0;
  for (double t = 0; t <= m->DurationS(); t += kFrame) {
    const BodyPose pose = m->Sample(t);
    const auto s = common::ForwardKinematics(model, pose);
    const double torso = RadToDeg(common::TorsoYawWorld(s));
    const double foot = RadToDeg(FootHeading(s, EndSite::kLToe, EndSite::kLHeel));
    max_yaw = std::max(max_yaw, torso - foot);
    min_yaw = std::min(min_yaw, torso - foot);
    max_foot = std::max(max_foot, std::abs(foot));
    max_rel_pelvis = std::max(max_rel_pelvis, torso - RadToDeg(Heading(s.T_world_joint[Index(Joint::kHumanoidRoot)])));
  }
  EXPECT_NEAR(max_yaw, 90, 1.5);
  EXPECT_NEAR(min_yaw, -90, 1.5);
  EXPECT_LT(max_foot, 1.0);  // the feet keep facing +Z
  EXPECT_NEAR(max_rel_pelvis, 72, 1.5);
}

TEST(ClipsTest, LyingClipsAreHorizontalOnTheFloor) {
  const auto model = common::MakeSkeleton(Lengths175());
  for (const char* name : {"lie_face_up", "lie_face_down", "lie_arm_out"}) {
    auto m = Clip(name);
    const auto s = common::ForwardKinematics(model, m->Sample(1.0));
    const Eigen::Vector3d up = s.T_world_joint[Index(Joint::kVc7)].linear() * Eigen::Vector3d::UnitY();
    EXPECT_LT(std::abs(up.y()), 0.05) << name;  // torso axis horizontal
    const Eigen::Vector3d front = s.T_world_joint[Index(Joint::kVc7)].linear() * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(front.y(), std::string(name) == "lie_face_down" ? -1 : 1, 0.05) << name;
    for (int j = 0; j < common::kNumJoints; ++j) {
      EXPECT_NEAR(s.T_world_joint[j].translation().y(), 0.1, 0.08) << name << " " << common::JointName(static_cast<Joint>(j));
    }
  }
  const auto s = common::ForwardKinematics(model, Clip("lie_arm_out")->Sample(1.0));
  EXPECT_LT(s.Position(Joint::kRWrist).x(), s.Position(Joint::kRShoulder).x() - 0.4);  // right arm out
}

TEST(ClipsTest, SitOnChairLowersPelvisToSeatWithHipsAndKneesBent) {
  const auto model = common::MakeSkeleton(Lengths175());
  auto m = Clip("sit_on_chair");
  const BodyPose sit = m->Sample(3.0 + 1.5);  // stand 1 s, 2 s down, middle of the 3 s hold
  EXPECT_NEAR(RadToDeg(sit[Dof::kLHipFlexion]), 90, 10);
  EXPECT_NEAR(RadToDeg(sit[Dof::kRKneeFlexion]), 90, 10);
  EXPECT_NEAR(sit.root_position_m.y(), 0.45 + 0.048 * 1.75, 0.03);
  const auto s = common::ForwardKinematics(model, sit);
  EXPECT_NEAR(LowestFoot(s), 0, 0.01);
  // Feet stay where they stood.
  const auto s0 = common::ForwardKinematics(model, m->Sample(0));
  EXPECT_LT((s.Position(Joint::kLAnkle) - s0.Position(Joint::kLAnkle)).norm(), 0.03);
  // And stands up again.
  EXPECT_NEAR(m->Sample(m->DurationS()).root_position_m.y(), common::RootHeight(Lengths175()), 0.02);
}

TEST(ClipsTest, RaiseHandPutsTheHandAboveTheHead) {
  const auto model = common::MakeSkeleton(Lengths175());
  for (const char* side : {"left", "right"}) {
    ClipParams p;
    p.name = "raise_hand";
    p.side = side;
    const auto s = common::ForwardKinematics(model, Clip(p)->Sample(2.0));
    const bool left = std::string(side) == "left";
    const double raised = s.end_site_world_m[Index(left ? EndSite::kLHandTip : EndSite::kRHandTip)].y();
    const double other = s.end_site_world_m[Index(left ? EndSite::kRHandTip : EndSite::kLHandTip)].y();
    EXPECT_GT(raised, s.end_site_world_m[Index(EndSite::kSkullTop)].y()) << side;
    EXPECT_LT(other, 1.0) << side;
  }
  const auto s = common::ForwardKinematics(model, Clip("wave")->Sample(2.0));
  EXPECT_GT(s.Position(Joint::kRWrist).y(), s.Position(Joint::kRElbow).y() + 0.15);  // forearm up
}

TEST(ClipsTest, HandToFacePutsTheWristInFrontOfTheFaceAndLowersIt) {
  // Short, median and tall bodies, both sides: at the middle of the hold (0.2 s pause, 0.8 s up,
  // 1 s hold) the wrist is at about the skull base's height, well in front of it along the
  // body's forward axis (in front of the face, not in it) and near the face's midline, with the
  // hand pointing up over the face; before and after, the arm hangs.
  for (double height : {1.52, 1.75, 1.90}) {
    common::Anthropometry a;
    a.height_m = height;
    const auto model = common::MakeSkeleton(a.Lengths());
    for (const char* side : {"left", "right"}) {
      ClipParams p;
      p.name = "hand_to_face";
      p.side = side;
      std::string error;
      auto m = MakeClip(p, a.Lengths(), &error);
      ASSERT_TRUE(m) << error;
      EXPECT_NEAR(m->DurationS(), 3.0, 1e-9);
      const bool left = std::string(side) == "left";
      const Joint wrist = left ? Joint::kLWrist : Joint::kRWrist;
      const EndSite tip = left ? EndSite::kLHandTip : EndSite::kRHandTip;
      const auto s = common::ForwardKinematics(model, m->Sample(1.5));
      const Eigen::Isometry3d& torso = s.T_world_joint[Index(Joint::kVc7)];
      const Eigen::Vector3d forward = torso.linear() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d leftward = torso.linear() * Eigen::Vector3d::UnitX();
      const Eigen::Vector3d d = s.Position(wrist) - s.Position(Joint::kSkullbase);
      const std::string where = std::string(side) + " H=" + std::to_string(height);
      EXPECT_NEAR(d.y(), 0.0, 0.04 * height) << where;
      EXPECT_GT(d.dot(forward), 0.08 * height) << where;   // the nose tip is ~0.08 H in front
      EXPECT_LT(d.dot(forward), 0.16 * height) << where;   // at the face, not at arm's length
      EXPECT_LT(std::abs(d.dot(leftward)), 0.04 * height) << where;
      EXPECT_GT(s.end_site_world_m[Index(tip)].y(), s.Position(wrist).y() + 0.05 * height) << where;
      const Eigen::Vector3d dt = s.end_site_world_m[Index(tip)] - s.Position(Joint::kSkullbase);
      EXPECT_GT(dt.dot(forward), 0.06 * height) << where;  // the hand tip stays out of the head
      // The other hand hangs; the hand is down again at the start and the end.
      const Joint other = left ? Joint::kRWrist : Joint::kLWrist;
      EXPECT_LT(s.Position(other).y(), s.Position(Joint::kHumanoidRoot).y()) << where;
      for (double t : {0.0, m->DurationS()}) {
        const auto r = common::ForwardKinematics(model, m->Sample(t));
        EXPECT_LT(r.Position(wrist).y(), r.Position(Joint::kHumanoidRoot).y()) << where << " t=" << t;
      }
    }
  }
}

TEST(ClipsTest, EnterViewEndsAtOriginFacingZAndLeaveViewWalksOut) {
  auto enter = Clip("enter_view");
  const BodyPose s = enter->Sample(0), e = enter->Sample(enter->DurationS());
  EXPECT_NEAR(s.root_position_m.x(), -3, 0.02);
  EXPECT_NEAR(e.root_position_m.x(), 0, 0.02);
  EXPECT_NEAR(RadToDeg(PlacementOf(e).yaw_rad), 0, 1);
  auto leave = Clip("leave_view");
  const BodyPose le = leave->Sample(leave->DurationS());
  EXPECT_NEAR(le.root_position_m.x(), -3, 0.02);
  EXPECT_NEAR(RadToDeg(PlacementOf(le).yaw_rad), -90, 2);
}

TEST(ClipsTest, DeterministicAndSeeded) {
  ClipParams p;
  p.name = "stand";
  p.seed = 3;
  auto a = Clip(p), b = Clip(p);
  p.seed = 4;
  auto c = Clip(p);
  const BodyPose pa = a->Sample(1.3), pb = b->Sample(1.3), pc = c->Sample(1.3);
  EXPECT_EQ(pa.dof_rad, pb.dof_rad);
  EXPECT_NE(pa.dof_rad, pc.dof_rad);
}

TEST(ClipsTest, DurationOverrideAndScaledBody) {
  ClipParams p;
  p.name = "stand";
  p.duration_s = 2.5;
  EXPECT_DOUBLE_EQ(Clip(p)->DurationS(), 2.5);
  common::Anthropometry small;
  small.height_m = 1.2;
  std::string error;
  p.name = "walk_line";
  auto m = MakeClip(p, small.Lengths(), &error);
  ASSERT_TRUE(m) << error;
  const auto s = common::ForwardKinematics(common::MakeSkeleton(small.Lengths()), m->Sample(1.0));
  EXPECT_NEAR(LowestFoot(s), 0, 0.02);
}

}  // namespace
}  // namespace posebench::sim

namespace posebench::sim {
namespace {

// The palm (half-way along the hand) of one side.
Eigen::Vector3d Palm(const common::SkeletonState& s, bool left) {
  const Eigen::Vector3d w = s.Position(left ? Joint::kLWrist : Joint::kRWrist);
  return w + 0.5 * (s.end_site_world_m[Index(left ? EndSite::kLHandTip : EndSite::kRHandTip)] - w);
}

TEST(ClipsTest, LiftBottleGraspsTheBottleAndPutsItBackFromTheSamePose) {
  const auto model = common::MakeSkeleton(Lengths175());
  for (const bool left : {false, true}) {
    ClipParams p;
    p.name = "lift_bottle";
    p.side = left ? "left" : "right";
    p.hold_s = 1.0;
    // A bottle on a bar 0.75 m in front (the lean is needed) and to the hand's side.
    p.prop = ClipProp{Eigen::Vector3d(left ? 0.12 : -0.12, 1.05, 0.75), 0.3, 0.035};
    std::string error;
    ClipGrasp grasp;
    auto m = MakeClip(p, Lengths175(), &error, &grasp);
    ASSERT_TRUE(m) << error;
    ASSERT_TRUE(grasp.holds);
    EXPECT_EQ(grasp.left, left);
    EXPECT_GT(grasp.grasp_s, 0.5);
    EXPECT_GT(grasp.release_s, grasp.grasp_s + 1.0 + 2.0);  // grip, lift, hold 1 s, lower
    EXPECT_LT(grasp.release_s, m->DurationS());
    // At the grasp the palm is at the bottle's near side, 40 % up.
    const Eigen::Vector3d grip = p.prop->position_m + Eigen::Vector3d(0, 0.4 * 0.3, 0);
    const auto at_grasp = common::ForwardKinematics(model, m->Sample(grasp.grasp_s));
    EXPECT_LT((Palm(at_grasp, left) - grip).norm(), 0.035 + 0.03) << p.side;
    // The same pose at the grasp and the release: a bottle carried rigidly is put back where
    // it stood.
    const BodyPose a = m->Sample(grasp.grasp_s), b = m->Sample(grasp.release_s);
    EXPECT_EQ(a.root_position_m, b.root_position_m);
    EXPECT_EQ(a.root_rotation.coeffs(), b.root_rotation.coeffs());
    for (int d = 0; d < common::kNumDof; ++d) EXPECT_EQ(a.dof_rad[d], b.dof_rad[d]) << d;
    // Lifted: the palm near the face, above the grip.
    const auto lifted = common::ForwardKinematics(model, m->Sample(0.5 * (grasp.grasp_s + grasp.release_s)));
    EXPECT_GT(Palm(lifted, left).y(), grip.y() + 0.2);
    EXPECT_LT((Palm(lifted, left) - lifted.Position(Joint::kSkullbase)).norm(), 0.45);
    // It starts and ends at the origin facing +Z, at rest.
    const BodyPose first = m->Sample(0.0), last = m->Sample(m->DurationS());
    EXPECT_NEAR(first.root_position_m.x(), 0.0, 1e-12);
    EXPECT_NEAR(first.root_position_m.z(), 0.0, 1e-12);
    for (int d = 0; d < common::kNumDof; ++d) EXPECT_NEAR(first.dof_rad[d], last.dof_rad[d], 1e-12) << d;
  }
}

TEST(ClipsTest, LiftBottleOutOfReachOrWithoutABottleNamesProp) {
  ClipParams p;
  p.name = "lift_bottle";
  std::string error;
  EXPECT_FALSE(MakeClip(p, Lengths175(), &error));
  EXPECT_NE(error.find("clip 'lift_bottle': prop:"), std::string::npos) << error;
  p.prop = ClipProp{Eigen::Vector3d(-0.1, 1.05, 1.6), 0.3, 0.035};  // 1.6 m away
  EXPECT_FALSE(MakeClip(p, Lengths175(), &error));
  EXPECT_NE(error.find("prop: the bottle is out of reach of the right hand"), std::string::npos) << error;
  p.prop = ClipProp{Eigen::Vector3d(-0.1, 1.05, 0.6), 0.3, 0.035};
  p.duration_s = 3.0;  // shorter than the lift
  EXPECT_FALSE(MakeClip(p, Lengths175(), &error));
  EXPECT_NE(error.find("duration_s"), std::string::npos) << error;
}

}  // namespace
}  // namespace posebench::sim
