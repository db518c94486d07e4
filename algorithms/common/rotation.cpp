#include "algorithms/common/rotation.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace posebench::common {

Eigen::Vector3d DecomposeTaitBryan(const Eigen::Matrix3d& R, int i, int j, int k) {
  assert(i != j && j != k && i != k);
  // +1 for the cyclic orders (xyz, yzx, zxy), -1 for the others.
  const double e = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const double sb = std::clamp(e * R(i, k), -1.0, 1.0);
  const double b = std::asin(sb);
  double a, c;
  if (std::abs(sb) < 1.0 - 1e-12) {
    a = std::atan2(-e * R(j, k), R(k, k));
    c = std::atan2(-e * R(i, j), R(i, i));
  } else {
    // Gimbal lock: only a + c (or a - c) is defined; put it all in a.
    c = 0.0;
    a = std::atan2(e * R(k, j), R(j, j));
  }
  return Eigen::Vector3d(a, b, c);
}

double TwistAngle(const Eigen::Quaterniond& q, const Eigen::Vector3d& axis) {
  const double p = q.vec().dot(axis);
  double angle = 2.0 * std::atan2(p, q.w());
  return WrapAngle(angle);
}

double WrapAngle(double a) {
  a = std::fmod(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

}  // namespace posebench::common
