// What a simulated (or real) person detector gives for one camera frame: the Kinect v1 skeleton
// tracker (OpenNI / NiTE 15 joints, 3D) and OpenPose's BODY_25 keypoints (2D). They are
// observation channels (algorithms/common/observation.h), made by sensor models of the world
// (sim/sensors/kinect_skeleton.h, sim/sensors/openpose_body25.h) or read from a real
// detector's files; an estimator that starts from them never sees ground truth.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace posebench::common {

/// NiTE's 15 skeleton joints, in NiTE's order. "Left" and "right" are the person's own (NiTE's
/// own convention when the person faces the camera; a back-facing person confuses them).
enum class NiteJoint : std::uint8_t {
  kHead,
  kNeck,
  kTorso,
  kLeftShoulder,
  kLeftElbow,
  kLeftHand,
  kRightShoulder,
  kRightElbow,
  kRightHand,
  kLeftHip,
  kLeftKnee,
  kLeftFoot,
  kRightHip,
  kRightKnee,
  kRightFoot,
};
inline constexpr int kNumNiteJoints = 15;
/// Stable lower-case names ("head", "neck", "torso", "left_shoulder", ... "right_foot").
const char* NiteJointName(NiteJoint joint);
constexpr int Index(NiteJoint j) { return static_cast<int>(j); }

/// One user of a kinect_skeleton detector: NiTE's joints in the camera frame. NiTE's own
/// real-world frame has y up and millimetres; posebench keeps OpenCV's camera frame (x right,
/// y down, z forward) in metres, like every other camera-frame quantity.
struct SkeletonDetection {
  /// The detector's user id: from 1, kept while it tracks the user, a new one after it loses
  /// and re-acquires them (NiTE's UserId).
  int user_id = 0;
  std::array<Eigen::Vector3d, kNumNiteJoints> joints_camera_m{};
  /// NiTE's position confidences: 1 tracked, 0.5 inferred (occluded or unsure), 0 not tracked
  /// (the position is then meaningless).
  std::array<double, kNumNiteJoints> confidence{};
};

/// Torso yaw of a NiTE skeleton relative to the camera, radians in (-pi, pi], in the convention
/// of the ground truth (sim/ground_truth.h): 0 when the person faces the camera, + when they
/// turn to their own left (counter-clockwise seen from above). Computed from the shoulders
/// only (NiTE's hips follow the pelvis, which may twist against the torso): the person's
/// left-right axis is left_shoulder - right_shoulder, the forward direction is
/// (left - right) x up, both projected on the plane normal to `up_camera`, and the yaw is the
/// signed angle from the direction to the camera (minus the shoulders' midpoint) to that
/// forward direction about `up_camera`. `up_camera` is world up in the camera frame; the
/// default (0, -1, 0) is exact for a level camera and close for a slightly tilted one.
/// nullopt when either shoulder has confidence 0 or the shoulders coincide after projection.
std::optional<double> NiteTorsoYawRad(const SkeletonDetection& skeleton,
                                      const Eigen::Vector3d& up_camera = Eigen::Vector3d(0, -1, 0));

/// OpenPose's BODY_25 keypoints, in OpenPose's order.
enum class Body25 : std::uint8_t {
  kNose,
  kNeck,
  kRShoulder,
  kRElbow,
  kRWrist,
  kLShoulder,
  kLElbow,
  kLWrist,
  kMidHip,
  kRHip,
  kRKnee,
  kRAnkle,
  kLHip,
  kLKnee,
  kLAnkle,
  kREye,
  kLEye,
  kREar,
  kLEar,
  kLBigToe,
  kLSmallToe,
  kLHeel,
  kRBigToe,
  kRSmallToe,
  kRHeel,
};
inline constexpr int kNumBody25 = 25;
/// OpenPose's own names ("Nose", "Neck", "RShoulder", ... "RHeel").
const char* Body25Name(Body25 keypoint);
constexpr int Index(Body25 k) { return static_cast<int>(k); }

/// One person of an openpose_body25 detector, as OpenPose writes `pose_keypoints_2d`.
struct KeypointDetection {
  /// Pixels of the camera's image, OpenCV convention (x right, y down, (0, 0) the centre of
  /// the top-left pixel); meaningless where confidence is 0.
  std::array<Eigen::Vector2d, kNumBody25> keypoints_px{};
  /// OpenPose's part confidence in [0, 1]; 0 = not detected (OpenPose writes 0, 0, 0).
  std::array<double, kNumBody25> confidence{};
};

/// The detector outputs of one camera frame. nullopt: the camera has no such detector (an
/// empty list: it has one, and it found nobody).
struct Detections {
  std::optional<std::vector<SkeletonDetection>> kinect_skeleton;
  std::optional<std::vector<KeypointDetection>> openpose_body25;
};

/// Detector names, as scenarios declare them (`detectors: [kinect_skeleton]`).
inline constexpr const char* kKinectSkeletonName = "kinect_skeleton";
inline constexpr const char* kOpenPoseBody25Name = "openpose_body25";

}  // namespace posebench::common
