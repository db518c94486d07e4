#include "sim/scenario/rig.h"

#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::sim {

Eigen::Isometry3d LookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - position).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = position;
  return T;
}

double TiltAt(const CameraSpec& c, double t_s) {
  if (c.rig != RigKind::kTiltingHead || c.tilt_deg.empty()) return 0.0;
  const auto step = static_cast<long long>(std::floor(t_s / c.tilt_hold_s + 1e-9));
  const auto n = static_cast<long long>(c.tilt_deg.size());
  const long long index = ((step % n) + n) % n;
  return common::DegToRad(c.tilt_deg[static_cast<std::size_t>(index)]);
}

Eigen::Isometry3d CameraPoseAt(const CameraSpec& c, double t_s) {
  if (c.rig == RigKind::kStatic) return LookAt(c.position_m, c.look_at_m);
  const double yaw = common::DegToRad(c.robot_yaw_deg);
  const Eigen::Vector3d base(c.robot_xz_m.x(), c.height_m, c.robot_xz_m.y());
  const Eigen::Vector3d forward(std::sin(yaw), 0.0, std::cos(yaw));
  // The level head frame: OpenCV axes, looking along the robot's heading.
  const Eigen::Isometry3d T_world_level = LookAt(base, base + forward);
  // + pitch looks down: a rotation of -pitch about the camera's x (right) axis.
  const double pitch = c.rig == RigKind::kRobot ? common::DegToRad(c.pitch_deg) : TiltAt(c, t_s);
  Eigen::Isometry3d T_world_head = T_world_level;
  T_world_head.linear() =
      T_world_level.linear() * Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
  if (c.rig == RigKind::kRobot) return T_world_head;
  return T_world_head * Eigen::Translation3d(c.axis_to_camera_m);
}

}  // namespace posebench::sim
