#include "algorithms/common/skeleton.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "algorithms/common/rotation.h"

namespace posebench::common {
namespace {

struct JointEntry {
  const char* name;
  int parent;  // -1 for the root
};

constexpr JointEntry kJoints[kNumJoints] = {
    {"humanoid_root", -1}, {"sacroiliac", 0}, {"l_hip", 1},      {"l_knee", 2},
    {"l_ankle", 3},        {"r_hip", 1},      {"r_knee", 5},     {"r_ankle", 6},
    {"vl5", 0},            {"vc7", 8},        {"skullbase", 9},  {"l_shoulder", 9},
    {"l_elbow", 11},       {"l_wrist", 12},   {"r_shoulder", 9}, {"r_elbow", 14},
    {"r_wrist", 15},
};

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

constexpr double D(double deg) { return DegToRad(deg); }

const DofInfo kDofs[kNumDof] = {
    {"l_shoulder_flexion", Joint::kLShoulder, -kX, D(-60), D(180)},
    {"l_shoulder_abduction", Joint::kLShoulder, kZ, D(-30), D(180)},
    {"l_shoulder_rotation", Joint::kLShoulder, -kY, D(-90), D(90)},
    {"l_elbow_flexion", Joint::kLElbow, -kX, D(0), D(150)},
    {"l_hip_flexion", Joint::kLHip, -kX, D(-30), D(120)},
    {"l_hip_abduction", Joint::kLHip, kZ, D(-30), D(60)},
    {"l_hip_rotation", Joint::kLHip, -kY, D(-45), D(45)},
    {"l_knee_flexion", Joint::kLKnee, kX, D(0), D(150)},
    {"r_shoulder_flexion", Joint::kRShoulder, -kX, D(-60), D(180)},
    {"r_shoulder_abduction", Joint::kRShoulder, -kZ, D(-30), D(180)},
    {"r_shoulder_rotation", Joint::kRShoulder, kY, D(-90), D(90)},
    {"r_elbow_flexion", Joint::kRElbow, -kX, D(0), D(150)},
    {"r_hip_flexion", Joint::kRHip, -kX, D(-30), D(120)},
    {"r_hip_abduction", Joint::kRHip, -kZ, D(-30), D(60)},
    {"r_hip_rotation", Joint::kRHip, kY, D(-45), D(45)},
    {"r_knee_flexion", Joint::kRKnee, kX, D(0), D(150)},
    {"vl5_flexion", Joint::kVl5, kX, D(-30), D(90)},
    {"vl5_lateral", Joint::kVl5, -kZ, D(-35), D(35)},
    {"vl5_twist", Joint::kVl5, kY, D(-45), D(45)},
    {"vc7_flexion", Joint::kVc7, kX, D(-30), D(45)},
    {"vc7_lateral", Joint::kVc7, -kZ, D(-30), D(30)},
    {"vc7_twist", Joint::kVc7, kY, D(-45), D(45)},
    {"skullbase_flexion", Joint::kSkullbase, kX, D(-45), D(45)},
    {"skullbase_lateral", Joint::kSkullbase, -kZ, D(-35), D(35)},
    {"skullbase_twist", Joint::kSkullbase, kY, D(-90), D(90)},
};

const char* const kEndSiteNames[kNumEndSites] = {"skull_top", "l_hand_tip", "r_hand_tip", "l_toe",
                                                 "r_toe",     "l_heel",     "r_heel"};
constexpr Joint kEndSiteJoints[kNumEndSites] = {Joint::kSkullbase, Joint::kLWrist, Joint::kRWrist,
                                                Joint::kLAnkle,    Joint::kRAnkle, Joint::kLAnkle,
                                                Joint::kRAnkle};

const char* const kSegmentNames[kNumSegments] = {
    "none",        "head",        "torso",       "pelvis",      "l_upper_arm",
    "l_lower_arm", "l_hand",      "r_upper_arm", "r_lower_arm", "r_hand",
    "l_upper_leg", "l_lower_leg", "l_foot",      "r_upper_leg", "r_lower_leg",
    "r_foot"};
constexpr Joint kSegmentJoints[kNumSegments] = {
    Joint::kHumanoidRoot, Joint::kSkullbase, Joint::kVc7,    Joint::kSacroiliac, Joint::kLShoulder,
    Joint::kLElbow,       Joint::kLWrist,    Joint::kRShoulder, Joint::kRElbow,  Joint::kRWrist,
    Joint::kLHip,         Joint::kLKnee,     Joint::kLAnkle, Joint::kRHip,       Joint::kRKnee,
    Joint::kRAnkle};

int AxisIndex(const Eigen::Vector3d& axis, double* sign) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(axis[i]) > 0.5) {
      *sign = axis[i] > 0 ? 1.0 : -1.0;
      return i;
    }
  }
  return 0;
}

}  // namespace

const char* JointName(Joint joint) { return kJoints[Index(joint)].name; }

std::optional<Joint> JointFromName(std::string_view name) {
  for (int i = 0; i < kNumJoints; ++i) {
    if (name == kJoints[i].name) return static_cast<Joint>(i);
  }
  return std::nullopt;
}

std::optional<Joint> Parent(Joint joint) {
  const int p = kJoints[Index(joint)].parent;
  if (p < 0) return std::nullopt;
  return static_cast<Joint>(p);
}

const char* EndSiteName(EndSite site) { return kEndSiteNames[Index(site)]; }
Joint EndSiteJoint(EndSite site) { return kEndSiteJoints[Index(site)]; }
const char* SegmentName(Segment segment) { return kSegmentNames[Index(segment)]; }
Joint SegmentJoint(Segment segment) { return kSegmentJoints[Index(segment)]; }
const DofInfo& GetDofInfo(Dof dof) { return kDofs[Index(dof)]; }

std::optional<Dof> DofFromName(std::string_view name) {
  for (int i = 0; i < kNumDof; ++i) {
    if (name == kDofs[i].name) return static_cast<Dof>(i);
  }
  return std::nullopt;
}

int JointDofs(Joint joint, std::array<Dof, 3>* dofs) {
  int n = 0;
  for (int i = 0; i < kNumDof; ++i) {
    if (kDofs[i].joint == joint) (*dofs)[n++] = static_cast<Dof>(i);
  }
  return n;
}

Eigen::Quaterniond JointRotation(const BodyPose& pose, Joint joint) {
  std::array<Dof, 3> dofs;
  const int n = JointDofs(joint, &dofs);
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int i = 0; i < n; ++i) {
    const DofInfo& info = kDofs[Index(dofs[i])];
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(pose[dofs[i]], info.axis));
  }
  return q;
}

SkeletonState ForwardKinematics(const SkeletonModel& model, const BodyPose& pose) {
  SkeletonState s;
  // Parents precede children in kJoints, so one forward pass suffices.
  for (int i = 0; i < kNumJoints; ++i) {
    const Joint j = static_cast<Joint>(i);
    Eigen::Isometry3d T_parent_joint = Eigen::Isometry3d::Identity();
    T_parent_joint.linear() = JointRotation(pose, j).toRotationMatrix();
    T_parent_joint.translation() = model.offset_in_parent_m[i];
    const int p = kJoints[i].parent;
    if (p < 0) {
      Eigen::Isometry3d T_world_root = Eigen::Isometry3d::Identity();
      T_world_root.linear() = pose.root_rotation.normalized().toRotationMatrix();
      T_world_root.translation() = pose.root_position_m;
      s.T_world_joint[i] = T_world_root * T_parent_joint;
    } else {
      s.T_world_joint[i] = s.T_world_joint[p] * T_parent_joint;
    }
  }
  for (int e = 0; e < kNumEndSites; ++e) {
    s.end_site_world_m[e] =
        s.T_world_joint[Index(kEndSiteJoints[e])] * model.end_site_offset_m[e];
  }
  return s;
}

void SetJointRotation(const Eigen::Quaterniond& q, Joint joint, BodyPose* pose) {
  std::array<Dof, 3> dofs;
  const int n = JointDofs(joint, &dofs);
  if (n == 1) {
    (*pose)[dofs[0]] = TwistAngle(q.normalized(), kDofs[Index(dofs[0])].axis);
  } else if (n == 3) {
    double s[3];
    int ax[3];
    for (int i = 0; i < 3; ++i) ax[i] = AxisIndex(kDofs[Index(dofs[i])].axis, &s[i]);
    const Eigen::Vector3d a =
        DecomposeTaitBryan(q.normalized().toRotationMatrix(), ax[0], ax[1], ax[2]);
    for (int i = 0; i < 3; ++i) (*pose)[dofs[i]] = s[i] * a[i];
  }
}

int ClampToLimits(BodyPose* pose) {
  int clamped = 0;
  for (int i = 0; i < kNumDof; ++i) {
    const double v = std::clamp(pose->dof_rad[i], kDofs[i].min_rad, kDofs[i].max_rad);
    if (v != pose->dof_rad[i]) ++clamped;
    pose->dof_rad[i] = v;
  }
  return clamped;
}

double TorsoYawWorld(const SkeletonState& state) {
  const Eigen::Vector3d forward = state.T_world_joint[Index(Joint::kVc7)].linear() * kZ;
  return std::atan2(forward.x(), forward.z());
}

}  // namespace posebench::common
