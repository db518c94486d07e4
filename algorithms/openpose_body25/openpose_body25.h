// OpenPose's BODY_25 keypoints as an estimator: what paper 003 builds on. It reads the camera's
// openpose_body25 detector channel (algorithms/common/detections.h; in a simulated scenario the
// detector model of sim/sensors/openpose_body25.h, in a recorded one OpenPose's own
// --write_json output) and turns each detected person into a person estimate with image
// joints, so that the harness scores the keypoints an estimator starts from (PCK, pixel error,
// people found and false people).
//
// BODY_25 to H-anim's 17 joints (posebench's skeleton.h): shoulders, elbows, wrists, hips,
// knees and ankles as named; MidHip = humanoid_root; Neck (OpenPose's: between the shoulders)
// = vc7. sacroiliac, vl5 and skullbase have no keypoint and are not given (NaN). A keypoint
// below min_confidence is not given either. The head's pixel, for matching people (the
// scorer's image gate), is the ears' midpoint, else the nose, else the eyes' midpoint, else
// the neck.
//
// OpenPose gives no identities (person_id -1): every person has track id 0, so the identity
// figures (switches, IDF1) say nothing about it.
#pragma once

#include <string>
#include <vector>

#include "algorithms/common/estimator.h"

namespace posebench::openpose_body25 {

/// Set by name as openpose_body25.NAME (`posebench run --set`, a suite's options).
struct Options {
  /// Keypoints below this confidence are not given. OpenPose's own renderer draws parts above
  /// 0.05 (--render_threshold, from memory); 0.1 drops the weakest guesses. [0, 1].
  double min_confidence = 0.1;
  /// A person with fewer given keypoints than this is not reported (a stray pair of parts).
  int min_keypoints = 4;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

class OpenPoseBody25Estimator final
    : public common::DescribedEstimator<OpenPoseBody25Estimator, Options> {
 public:
  static constexpr common::EstimatorDescriptor kDescriptor{
      .name = "openpose_body25",
      .description = "detector: the OpenPose BODY_25 keypoint channel as people with image joints "
                     "(paper 003 builds on it)",
      .paper = "reference",
      .needs = common::InputSet(common::Input::kOpenPoseBody25),
      .gives = common::OutputSet(common::Output::kImageJoints),
  };

  explicit OpenPoseBody25Estimator(const Options& options);
  void Reset(const common::Background& background) override;
  common::Estimate Process(const common::Observation& observation) override;
};

}  // namespace posebench::openpose_body25
