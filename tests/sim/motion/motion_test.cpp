#include "sim/motion/motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/random.h"
#include "algorithms/common/rotation.h"
#include "sim/motion/clips.h"

namespace posebench::sim {
namespace {

using common::BodyPose;
using common::DegToRad;
using common::Dof;
using common::Joint;

common::SegmentLengths Lengths175() { return common::Anthropometry().Lengths(); }

double RotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

TEST(BlendPosesTest, RoundTripsEveryJointAndPicksTheNearSolution) {
  common::Random rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    BodyPose a;
    for (int i = 0; i < common::kNumDof; ++i) {
      const auto& info = common::GetDofInfo(static_cast<Dof>(i));
      a.dof_rad[i] = rng.Uniform(info.min_rad, info.max_rad);
    }
    BodyPose out;
    BlendPoses(a, a, 0.5, &out);
    for (int j = 0; j < common::kNumJoints; ++j) {
      const Joint joint = static_cast<Joint>(j);
      EXPECT_LT(RotationDistance(common::JointRotation(out, joint), common::JointRotation(a, joint)), 1e-9);
    }
    // Away from gimbal lock (abduction / lateral near 90 deg) the angles themselves come back.
    if (std::abs(a[Dof::kLShoulderAbduction]) < DegToRad(80)) {
      EXPECT_NEAR(out[Dof::kLShoulderFlexion], a[Dof::kLShoulderFlexion], 1e-9);
      EXPECT_NEAR(out[Dof::kLShoulderRotation], a[Dof::kLShoulderRotation], 1e-9);
    }
  }
  // Shoulder abduction beyond 90 deg needs the second Tait-Bryan solution.
  BodyPose up;
  up[Dof::kRShoulderAbduction] = DegToRad(150);
  BodyPose out;
  BlendPoses(up, up, 0.3, &out);
  EXPECT_NEAR(out[Dof::kRShoulderAbduction], DegToRad(150), 1e-9);
  EXPECT_NEAR(out[Dof::kRShoulderFlexion], 0, 1e-9);
}

TEST(KeyframeMotionTest, SlerpMidpointOnAHandCase) {
  BodyPose a, b;
  a.root_position_m = Eigen::Vector3d(0, 0.9, 0);
  b.root_position_m = Eigen::Vector3d(2, 0.9, 4);
  b.root_rotation = Eigen::Quaterniond(Eigen::AngleAxisd(DegToRad(90), Eigen::Vector3d::UnitY()));
  // Shoulder: flexion 90 at the end. The joint's slerp midpoint is 45 deg about the same axis.
  b[Dof::kLShoulderFlexion] = DegToRad(90);
  // Hip: two rotations about different axes; the midpoint is the quaternion slerp, not the
  // angle average.
  a[Dof::kRHipFlexion] = DegToRad(60);
  b[Dof::kRHipAbduction] = DegToRad(60);
  b[Dof::kLKneeFlexion] = DegToRad(80);
  KeyframeMotion m("hand", {{0.0, a}, {2.0, b}});
  EXPECT_DOUBLE_EQ(m.DurationS(), 2.0);
  const BodyPose mid = m.Sample(1.0);  // smoothstep(0.5) = 0.5
  EXPECT_NEAR((mid.root_position_m - Eigen::Vector3d(1, 0.9, 2)).norm(), 0, 1e-12);
  EXPECT_NEAR(mid.root_rotation.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(DegToRad(45), Eigen::Vector3d::UnitY()))),
              0, 1e-12);
  EXPECT_NEAR(mid[Dof::kLShoulderFlexion], DegToRad(45), 1e-12);
  EXPECT_NEAR(mid[Dof::kLKneeFlexion], DegToRad(40), 1e-12);
  const Eigen::Quaterniond qa = common::JointRotation(a, Joint::kRHip);
  const Eigen::Quaterniond qb = common::JointRotation(b, Joint::kRHip);
  EXPECT_LT(common::JointRotation(mid, Joint::kRHip).angularDistance(qa.slerp(0.5, qb)), 1e-9);
  // Equal angular distance to both ends.
  EXPECT_NEAR(common::JointRotation(mid, Joint::kRHip).angularDistance(qa),
              common::JointRotation(mid, Joint::kRHip).angularDistance(qb), 1e-9);
  // Easing: a quarter of the time gives less than a quarter of the way (smoothstep 0.15625).
  EXPECT_NEAR(m.Sample(0.5).root_position_m.x(), 2 * 0.15625, 1e-12);
  // Clamped outside.
  EXPECT_EQ(m.Sample(-1).root_position_m, a.root_position_m);
  EXPECT_EQ(m.Sample(5).root_position_m, b.root_position_m);
}

TEST(PlacementTest, ComposeInverseAndApply) {
  FloorPlacement a{1.0, 2.0, DegToRad(30)}, b{-0.5, 0.7, DegToRad(-100)};
  const FloorPlacement id = Compose(a, Inverse(a));
  EXPECT_NEAR(id.x_m, 0, 1e-12);
  EXPECT_NEAR(id.z_m, 0, 1e-12);
  EXPECT_NEAR(id.yaw_rad, 0, 1e-12);
  BodyPose p;
  p.root_position_m = Eigen::Vector3d(0.3, 0.9, -0.2);
  p.root_rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
  const BodyPose ab = ApplyPlacement(a, ApplyPlacement(b, p));
  const BodyPose c = ApplyPlacement(Compose(a, b), p);
  EXPECT_LT((ab.root_position_m - c.root_position_m).norm(), 1e-12);
  EXPECT_LT(ab.root_rotation.angularDistance(c.root_rotation), 1e-12);
  // Yaw +90 turns +Z to +X.
  BodyPose fwd;
  fwd.root_position_m = Eigen::Vector3d(0, 0.9, 1);
  const BodyPose turned = ApplyPlacement({0, 0, DegToRad(90)}, fwd);
  EXPECT_NEAR(turned.root_position_m.x(), 1, 1e-12);
  EXPECT_NEAR(turned.root_position_m.z(), 0, 1e-12);
  // A lying body keeps its heading.
  BodyPose lying;
  lying.root_rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY())) *
                        Eigen::Quaterniond(Eigen::AngleAxisd(-common::kPi / 2, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(PlacementOf(lying).yaw_rad, 0.7, 1e-9);
}

std::unique_ptr<Motion> Clip(const std::string& name, double duration = 0) {
  ClipParams p;
  p.name = name;
  p.duration_s = duration;
  std::string error;
  auto m = MakeClip(p, Lengths175(), &error);
  EXPECT_TRUE(m) << error;
  return m;
}

TEST(SequenceTest, ContinuesPositionAndHeadingAndIsContinuous) {
  std::vector<std::unique_ptr<Motion>> parts;
  parts.push_back(Clip("walk_line"));
  parts.push_back(Clip("turn_in_place"));
  parts.push_back(Clip("walk_rectangle"));
  parts.push_back(Clip("wave"));
  const double d0 = parts[0]->DurationS(), d1 = parts[1]->DurationS();
  const double d2 = parts[2]->DurationS(), d3 = parts[3]->DurationS();
  const BodyPose end0 = parts[0]->Sample(d0);
  auto seq = MakeSequence(std::move(parts));
  EXPECT_NEAR(seq->DurationS(), d0 + d1 + d2 + d3, 1e-9);
  EXPECT_NE(seq->Name().find("walk_rectangle"), std::string::npos);
  // The second part starts where the first ended (4 m along +Z).
  const BodyPose p1 = seq->Sample(d0 + 0.5);
  EXPECT_NEAR(p1.root_position_m.z(), end0.root_position_m.z(), 0.02);
  // The rectangle walked from there returns there.
  const BodyPose p2end = seq->Sample(d0 + d1 + d2 - 0.15);
  EXPECT_NEAR(p2end.root_position_m.z(), 4.0, 0.06);
  EXPECT_NEAR(p2end.root_position_m.x(), 0.0, 0.06);
  // Continuity at 30 fps: the root moves less than a fast walk's frame step, joints less than
  // 15 deg (a swing knee turns at ~350 deg/s, 12 deg a frame).
  BodyPose prev = seq->Sample(0);
  for (double t = 1.0 / 30; t <= seq->DurationS(); t += 1.0 / 30) {
    const BodyPose p = seq->Sample(t);
    EXPECT_LT((p.root_position_m - prev.root_position_m).norm(), 0.06) << t;
    EXPECT_LT(p.root_rotation.angularDistance(prev.root_rotation), DegToRad(8)) << t;
    for (int i = 0; i < common::kNumDof; ++i) EXPECT_LT(std::abs(p.dof_rad[i] - prev.dof_rad[i]), DegToRad(15)) << t;
    prev = p;
  }
}

TEST(SequenceTest, HeadingCarriesOver) {
  std::vector<std::unique_ptr<Motion>> parts;
  parts.push_back(Clip("leave_view"));  // ends walking towards -X
  parts.push_back(Clip("walk_line"));   // then walks on, along its own +Z = the sequence's -X
  const double d0 = parts[0]->DurationS();
  const BodyPose end0 = parts[0]->Sample(d0);
  auto seq = MakeSequence(std::move(parts));
  const BodyPose end = seq->Sample(seq->DurationS());
  EXPECT_NEAR(end.root_position_m.x(), end0.root_position_m.x() - 4.0, 0.05);
  EXPECT_NEAR(end.root_position_m.z(), end0.root_position_m.z(), 0.05);
}

TEST(SequenceTest, BlendsAcrossADifferentPose) {
  std::vector<std::unique_ptr<Motion>> parts;
  parts.push_back(Clip("stand", 2.0));
  parts.push_back(Clip("lie_face_up", 2.0));
  auto seq = MakeSequence(std::move(parts), 0.4);
  // Before the blend: standing; after: lying; in the middle: half way.
  EXPECT_LT(seq->Sample(1.7).root_rotation.angularDistance(Eigen::Quaterniond::Identity()), 0.05);
  EXPECT_NEAR(seq->Sample(2.3).root_rotation.angularDistance(Eigen::Quaterniond::Identity()), common::kPi / 2, 0.05);
  EXPECT_NEAR(seq->Sample(2.0).root_rotation.angularDistance(Eigen::Quaterniond::Identity()), common::kPi / 4, 0.05);
  BodyPose prev = seq->Sample(0);
  for (double t = 0.01; t <= 4.0; t += 0.01) {
    const BodyPose p = seq->Sample(t);
    EXPECT_LT(p.root_rotation.angularDistance(prev.root_rotation), 0.1) << t;
    prev = p;
  }
}

}  // namespace
}  // namespace posebench::sim
