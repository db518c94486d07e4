// The Kinect v1 skeleton tracker (OpenNI / NiTE) as an estimator: what papers 000 and 001
// compare their methods with, and what paper 001 starts its tracker from. It reads the
// camera's kinect_skeleton detector channel (algorithms/common/detections.h; in a simulated
// scenario the detector model of sim/sensors/kinect_skeleton.h, in a recorded one the real
// tracker's output) and turns each tracked user into a person estimate: the 17 H-anim joints
// from NiTE's 15, the torso yaw from the shoulders, the floor position under the torso.
// Scoring it like any estimator shows what an estimator that starts from the skeleton starts
// from, and reproduces paper 000's OpenNI column of Table 1.
//
// NiTE's 15 joints to H-anim's 17 (posebench's skeleton.h):
//   humanoid_root, sacroiliac = the hips' midpoint; vl5 = torso; vc7 = neck;
//   skullbase = neck + skullbase_fraction (head - neck); hips, knees, shoulders, elbows as
//   named; ankles = feet; wrists = hands. A joint NiTE does not track (confidence 0) keeps
//   NiTE's position, as a program reading NiTE would; the joints are scored where the truth
//   is visible.
#pragma once

#include <string>
#include <vector>

#include "algorithms/common/estimator.h"

namespace posebench::kinect_skeleton {

/// Set by name as kinect_skeleton.NAME (`posebench run --set`, a suite's options).
struct Options {
  /// Where the skullbase (the top of the neck) lies from NiTE's neck towards its head joint
  /// (the head's centre), as a fraction. 0.5: the head joint sits about a head's half-height
  /// above the skullbase, the neck joint as far below it. Dimensionless.
  double skullbase_fraction = 0.5;
  /// A user is reported only with both shoulders at least this confident (NiTE's 0, 0.5, 1):
  /// 0.5 takes inferred shoulders, as paper 000's comparison read every skeleton OpenNI gave.
  double min_shoulder_confidence = 0.5;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

class KinectSkeletonEstimator final
    : public common::DescribedEstimator<KinectSkeletonEstimator, Options> {
 public:
  static constexpr common::EstimatorDescriptor kDescriptor{
      .name = "kinect_skeleton",
      .description = "detector: the Kinect v1 (OpenNI/NiTE) skeleton channel as people, joints, "
                     "torso yaw and floor position (papers 000 and 001 compare with it)",
      .paper = "reference",
      .needs = common::InputSet(common::Input::kKinectSkeleton),
      .gives = common::Output::kTorsoYaw | common::Output::kJoints | common::Output::kFloorPosition,
  };

  explicit KinectSkeletonEstimator(const Options& options);
  void Reset(const common::Background& background) override;
  common::Estimate Process(const common::Observation& observation) override;
};

}  // namespace posebench::kinect_skeleton
