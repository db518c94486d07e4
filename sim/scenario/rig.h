// Camera rigs: where each scenario camera is at a time (static, robot-mounted, tilting head).
#pragma once

#include <Eigen/Geometry>

#include "sim/scenario/scenario.h"

namespace posebench::sim {

/// T_world_camera for a camera looking from `position` at `target` with world +Y up; the
/// camera frame is OpenCV's (x right, y down, z forward).
Eigen::Isometry3d LookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target);

/// The tilt angle (radians, + = down) of a tilting head at time t; 0 for other rigs.
double TiltAt(const CameraSpec& camera, double t_s);

/// T_world_camera of a scenario camera at time t.
Eigen::Isometry3d CameraPoseAt(const CameraSpec& camera, double t_s);

}  // namespace posebench::sim
