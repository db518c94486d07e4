#include "algorithms/torso_rgbd/arm_chain.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace posebench::torso_rgbd {
namespace {

constexpr double kTiny = 1e-9;

// The elbow nearest `near_m` with |elbow - shoulder| = l1 and |elbow - wrist| = l2; out of
// reach (or too close to tell a circle), the shoulder-wrist line at l1's share of the way.
Eigen::Vector3d ElbowOnLengths(const Eigen::Vector3d& shoulder_m, const Eigen::Vector3d& wrist_m,
                               const Eigen::Vector3d& near_m, const Eigen::Vector3d& down, double l1, double l2) {
  const Eigen::Vector3d sw = wrist_m - shoulder_m;
  const double d = sw.norm();
  if (d < kTiny) return shoulder_m + down.normalized() * l1;
  const Eigen::Vector3d axis = sw / d;
  if (d >= l1 + l2 || d <= std::abs(l1 - l2)) return shoulder_m + axis * (d * l1 / (l1 + l2));
  // The circle of elbows: about the axis, a along it from the shoulder, radius r.
  const double a = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
  const double r = std::sqrt(std::max(0.0, l1 * l1 - a * a));
  const Eigen::Vector3d centre = shoulder_m + axis * a;
  Eigen::Vector3d out = near_m - centre;
  out -= axis * axis.dot(out);
  if (out.norm() < kTiny) {
    out = down - axis * axis.dot(down);
    if (out.norm() < kTiny) out = axis.unitOrthogonal();
  }
  return centre + out.normalized() * r;
}

}  // namespace

Eigen::Vector3d BehindSurface(const Eigen::Vector3d& surface_m, double depth_m) {
  const double n = surface_m.norm();
  return n > kTiny ? Eigen::Vector3d(surface_m * ((n + depth_m) / n)) : surface_m;
}

Eigen::Vector3d WristBehindHand(const Eigen::Vector3d& hand_m, const Eigen::Vector3d& elbow_m, double hand_to_wrist_m) {
  const Eigen::Vector3d back = elbow_m - hand_m;
  const double n = back.norm();
  return n > kTiny ? Eigen::Vector3d(hand_m + back * (std::min(std::max(hand_to_wrist_m, 0.0), n) / n)) : hand_m;
}

ArmChain ChainFromWrist(const ArmChainInput& in) {
  ArmChain chain;
  chain.elbow_m = in.elbow_fit_m;
  chain.wrist_m = in.wrist_m;
  const double forearm_now = (chain.elbow_m - chain.wrist_m).norm();
  if (std::abs(forearm_now - in.forearm_m) <= in.forearm_tolerance * in.forearm_m) return chain;
  chain.elbow_moved = true;
  chain.elbow_m = ElbowOnLengths(in.shoulder_m, in.wrist_m, in.elbow_fit_m, in.down, in.upper_arm_m, in.forearm_m);
  return chain;
}

}  // namespace posebench::torso_rgbd
