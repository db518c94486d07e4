#include "algorithms/common/detections.h"

#include <cmath>

#include <Eigen/Geometry>

namespace posebench::common {

const char* NiteJointName(NiteJoint joint) {
  static constexpr const char* kNames[kNumNiteJoints] = {
      "head",       "neck",          "torso",          "left_shoulder", "left_elbow",
      "left_hand",  "right_shoulder", "right_elbow",   "right_hand",    "left_hip",
      "left_knee",  "left_foot",     "right_hip",      "right_knee",    "right_foot",
  };
  return kNames[Index(joint)];
}

const char* Body25Name(Body25 keypoint) {
  static constexpr const char* kNames[kNumBody25] = {
      "Nose",     "Neck",      "RShoulder", "RElbow",  "RWrist",    "LShoulder", "LElbow",
      "LWrist",   "MidHip",    "RHip",      "RKnee",   "RAnkle",    "LHip",      "LKnee",
      "LAnkle",   "REye",      "LEye",      "REar",    "LEar",      "LBigToe",   "LSmallToe",
      "LHeel",    "RBigToe",   "RSmallToe", "RHeel",
  };
  return kNames[Index(keypoint)];
}

std::optional<double> NiteTorsoYawRad(const SkeletonDetection& skeleton,
                                      const Eigen::Vector3d& up_camera) {
  const int l = Index(NiteJoint::kLeftShoulder), r = Index(NiteJoint::kRightShoulder);
  if (!(skeleton.confidence[l] > 0.0) || !(skeleton.confidence[r] > 0.0)) return std::nullopt;
  const double up_norm = up_camera.norm();
  if (!(up_norm > 0.0)) return std::nullopt;
  const Eigen::Vector3d up = up_camera / up_norm;
  const auto flat = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d { return v - v.dot(up) * up; };
  const Eigen::Vector3d left = flat(skeleton.joints_camera_m[l] - skeleton.joints_camera_m[r]);
  const Eigen::Vector3d middle = 0.5 * (skeleton.joints_camera_m[l] + skeleton.joints_camera_m[r]);
  const Eigen::Vector3d to_camera = flat(-middle);
  if (left.norm() < 1e-9 || to_camera.norm() < 1e-9) return std::nullopt;
  // Body frame: x left, y up, z forward, so forward = left x up.
  const Eigen::Vector3d forward = left.cross(up);
  return std::atan2(to_camera.cross(forward).dot(up), to_camera.dot(forward));
}

}  // namespace posebench::common
