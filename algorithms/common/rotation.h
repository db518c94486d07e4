// Rotation helpers shared by the skeleton, BVH retargeting and the estimators.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace posebench::common {

/// Angles (a, b, c) with R = R_i(a) * R_j(b) * R_k(c), where i, j, k are distinct axis indices
/// (0 = x, 1 = y, 2 = z). The middle angle is in [-pi/2, pi/2]; the others in (-pi, pi].
Eigen::Vector3d DecomposeTaitBryan(const Eigen::Matrix3d& R, int i, int j, int k);

/// The twist angle of q about a unit axis (swing-twist decomposition), in (-pi, pi].
double TwistAngle(const Eigen::Quaterniond& q, const Eigen::Vector3d& axis);

/// Wraps an angle in radians to (-pi, pi].
double WrapAngle(double angle_rad);

constexpr double kPi = 3.14159265358979323846;
constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace posebench::common
