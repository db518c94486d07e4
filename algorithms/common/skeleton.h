// The posebench skeleton: H-anim LOA-1 joints, the 16 articulated DOF of paper 004 plus spine
// and head rotations, joint limits, and forward kinematics. This header is the one place where
// joint-angle signs and the zero pose are defined; every metric uses it.
//
// Frames. The avatar's root frame ("body frame") is H-anim's: +X the person's left, +Y up, +Z
// the direction the person faces. In the zero pose every joint frame is parallel to the body
// frame: the person stands upright, arms hanging at the sides, palms inward, facing +Z.
//
// Angle signs (radians; 0 = zero pose):
//   hip / shoulder flexion   + moves the limb forward (towards +Z), about the body's -X axis
//   hip / shoulder abduction + moves the limb sideways away from the body (left: about +Z,
//                              right: about -Z)
//   hip / shoulder rotation  + is internal (medial) rotation about the limb's long axis
//                              (left: about -Y, right: about +Y)
//   knee flexion             + bends the shank backwards (about +X)
//   elbow flexion            + bends the forearm forwards (about -X)
//   spine / head flexion     + bends forwards (about +X)
//   spine / head lateral     + bends to the person's left (about -Z)
//   spine / head twist       + turns to the person's left (about +Y)
// A 3-DOF joint's rotation is R = R(flexion) * R(abduction or lateral) * R(rotation or twist),
// applied in the parent's frame: flexion first, then abduction, then the twist about the limb.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace posebench::common {

enum class Joint : std::uint8_t {
  kHumanoidRoot,
  kSacroiliac,
  kLHip,
  kLKnee,
  kLAnkle,
  kRHip,
  kRKnee,
  kRAnkle,
  kVl5,
  kVc7,
  kSkullbase,
  kLShoulder,
  kLElbow,
  kLWrist,
  kRShoulder,
  kRElbow,
  kRWrist,
};
inline constexpr int kNumJoints = 17;

/// Points at the ends of the chains, fixed in a joint's frame (head top, finger tips, toes and
/// heels): they bound the mesh and give 2D boxes, but carry no DOF.
enum class EndSite : std::uint8_t {
  kSkullTop,
  kLHandTip,
  kRHandTip,
  kLToe,
  kRToe,
  kLHeel,
  kRHeel,
};
inline constexpr int kNumEndSites = 7;

enum class Dof : std::uint8_t {
  // The 16 articulated DOF of paper 004. Its Table 1 lists flexion, rotation, adduction per
  // limb; here each joint's DOF follow the composition order (flexion, abduction, rotation),
  // and abduction is reported (adduction = -abduction; absolute errors are the same).
  kLShoulderFlexion,
  kLShoulderAbduction,
  kLShoulderRotation,
  kLElbowFlexion,
  kLHipFlexion,
  kLHipAbduction,
  kLHipRotation,
  kLKneeFlexion,
  kRShoulderFlexion,
  kRShoulderAbduction,
  kRShoulderRotation,
  kRElbowFlexion,
  kRHipFlexion,
  kRHipAbduction,
  kRHipRotation,
  kRKneeFlexion,
  // Spine and head, for bending, stretching and turning.
  kVl5Flexion,
  kVl5Lateral,
  kVl5Twist,
  kVc7Flexion,
  kVc7Lateral,
  kVc7Twist,
  kSkullbaseFlexion,
  kSkullbaseLateral,
  kSkullbaseTwist,
};
inline constexpr int kNumArticulatedDof = 16;
inline constexpr int kNumDof = 25;

/// The body segments; the part id in label images is the value (0 = none).
enum class Segment : std::uint8_t {
  kNone = 0,
  kHead,
  kTorso,
  kPelvis,
  kLUpperArm,
  kLLowerArm,
  kLHand,
  kRUpperArm,
  kRLowerArm,
  kRHand,
  kLUpperLeg,
  kLLowerLeg,
  kLFoot,
  kRUpperLeg,
  kRLowerLeg,
  kRFoot,
};
// The issue text says "14 segments" but names 15 (paper 004 counts torso and pelvis as one);
// posebench labels all 15 so pelvis and torso can be told apart.
inline constexpr int kNumSegments = 16;  // including kNone

struct DofInfo {
  const char* name;         ///< e.g. "l_shoulder_flexion"
  Joint joint;              ///< the joint it rotates
  Eigen::Vector3d axis;     ///< unit axis in the parent's frame (zero pose), sign as above
  double min_rad, max_rad;  ///< joint limits
};

const char* JointName(Joint joint);
std::optional<Joint> JointFromName(std::string_view name);
/// The parent joint; nullopt for humanoid_root.
std::optional<Joint> Parent(Joint joint);
const char* EndSiteName(EndSite site);
Joint EndSiteJoint(EndSite site);
const char* SegmentName(Segment segment);
/// The joint whose frame a segment moves with.
Joint SegmentJoint(Segment segment);
const DofInfo& GetDofInfo(Dof dof);
std::optional<Dof> DofFromName(std::string_view name);
/// The DOF of a joint in composition order (0 to 3 of them).
int JointDofs(Joint joint, std::array<Dof, 3>* dofs);

constexpr int Index(Joint j) { return static_cast<int>(j); }
constexpr int Index(Dof d) { return static_cast<int>(d); }
constexpr int Index(EndSite e) { return static_cast<int>(e); }
constexpr int Index(Segment s) { return static_cast<int>(s); }

/// A body configuration: the free root plus every DOF.
struct BodyPose {
  /// humanoid_root (the pelvis centre, between the hip joints) in world coordinates, metres.
  Eigen::Vector3d root_position_m = Eigen::Vector3d(0.0, 0.93, 0.0);
  /// R_world_body: turns body-frame vectors (x left, y up, z forward) into world vectors.
  Eigen::Quaterniond root_rotation = Eigen::Quaterniond::Identity();
  /// Joint angles in radians, indexed by Dof.
  std::array<double, kNumDof> dof_rad{};

  double& operator[](Dof d) { return dof_rad[Index(d)]; }
  double operator[](Dof d) const { return dof_rad[Index(d)]; }
};

/// Rest geometry: where each joint sits in its parent's frame in the zero pose.
struct SkeletonModel {
  std::array<Eigen::Vector3d, kNumJoints> offset_in_parent_m{};  ///< root's is zero
  std::array<Eigen::Vector3d, kNumEndSites> end_site_offset_m{};  ///< in EndSiteJoint's frame
};

/// World transforms of every joint (T_world_joint) and end-site positions for a pose.
struct SkeletonState {
  std::array<Eigen::Isometry3d, kNumJoints> T_world_joint;
  std::array<Eigen::Vector3d, kNumEndSites> end_site_world_m;

  const Eigen::Vector3d Position(Joint j) const { return T_world_joint[Index(j)].translation(); }
};

/// The rotation of a joint relative to its parent for the pose's angles.
Eigen::Quaterniond JointRotation(const BodyPose& pose, Joint joint);
SkeletonState ForwardKinematics(const SkeletonModel& model, const BodyPose& pose);

/// Angles of a joint from its rotation relative to the parent (the inverse of JointRotation),
/// written into pose. 1-DOF joints keep the twist about their axis.
void SetJointRotation(const Eigen::Quaterniond& q_parent_joint, Joint joint, BodyPose* pose);
/// Clamps every DOF to its limits; returns how many were clamped.
int ClampToLimits(BodyPose* pose);

/// Torso yaw: the heading of vc7's forward (+Z) axis projected on the floor, about world +Y,
/// radians, 0 when facing world +Z, + towards world +X.
double TorsoYawWorld(const SkeletonState& state);

}  // namespace posebench::common
