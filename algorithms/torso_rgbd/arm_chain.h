// The arm's joints from its fitted upper arm and the skin tracker's hand (paper 000, "towards
// arm tracking": the hand blobs classified in section 2.1 steer the arm parts).
//
// A depth camera sees a limb's near surface, so a fitted part's far end and a hand's skin lie
// about a limb radius in front of the joint; the joint is that far behind them along the
// viewing ray. The hand blob's centre lies beyond the wrist, on the forearm's line: the wrist
// is a little back from it towards the elbow (WristBehindHand). The two segment lengths, from
// the anthropometric table scaled by the user's height, then bound the elbow: one whose
// distance from the wrist is not the forearm's within a tolerance is a misfit (the upper arm's
// points were the hip's, or the back's side on), and moves to the nearest place where both
// lengths hold.
//
// Points are in one metric frame whose origin is the camera's centre (torso_rgbd: the camera's
// OpenCV frame), metres. Pure functions.
#pragma once

#include <Eigen/Core>

namespace posebench::torso_rgbd {

/// A surface point seen from the camera at the origin, moved depth_m further along its ray:
/// the axis of a limb of radius depth_m whose near surface the camera saw there.
Eigen::Vector3d BehindSurface(const Eigen::Vector3d& surface_m, double depth_m);

/// The wrist from the hand blob's centre on the hand's axis (hand_m): hand_to_wrist_m back
/// from it towards the elbow, the hand's centre lying beyond the wrist on the forearm's line
/// (the hand itself when elbow and hand coincide, or hand_to_wrist_m is 0).
Eigen::Vector3d WristBehindHand(const Eigen::Vector3d& hand_m, const Eigen::Vector3d& elbow_m, double hand_to_wrist_m);

struct ArmChainInput {
  Eigen::Vector3d shoulder_m = Eigen::Vector3d::Zero();
  /// The elbow the upper arm's ellipsoid gave (already behind the surface).
  Eigen::Vector3d elbow_fit_m = Eigen::Vector3d::Zero();
  /// The wrist the hand gave (already behind the surface).
  Eigen::Vector3d wrist_m = Eigen::Vector3d::Zero();
  /// Unit: the way an arm falls (down in the camera frame), for an elbow that the fit leaves
  /// on the shoulder-wrist line.
  Eigen::Vector3d down = Eigen::Vector3d::UnitY();
  double upper_arm_m = 0.0;  ///< shoulder to elbow
  double forearm_m = 0.0;    ///< elbow to wrist
  /// The fitted elbow is kept while | |elbow - wrist| - forearm | <= tolerance * forearm.
  double forearm_tolerance = 0.35;
};

struct ArmChain {
  Eigen::Vector3d elbow_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist_m = Eigen::Vector3d::Zero();
  /// The fitted elbow was a misfit and was moved onto the lengths' circle (or, the wrist out
  /// of reach, onto the shoulder-wrist line at the upper arm's share of it).
  bool elbow_moved = false;
};

/// The elbow, checked against the wrist as the file comment says; the wrist as given. Needs
/// upper_arm_m, forearm_m > 0.
ArmChain ChainFromWrist(const ArmChainInput& in);

}  // namespace posebench::torso_rgbd
