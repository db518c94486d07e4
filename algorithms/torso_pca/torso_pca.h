// Reference estimator: torso orientation from the principal axes of the person's depth points.
//
// A floor for the reports to compare paper 000's method with, not a paper's method. It finds
// the person in the depth image without labels (common/person_segmenter.h), takes the points
// of the torso band, and reads the torso's left-right axis as the major principal axis of those
// points projected on the floor; the facing direction is its perpendicular. Depth alone cannot tell
// front from back, so it reports the hemisphere facing the camera: |yaw| <= 90 deg. It also
// says where the torso band stands on the floor (its mean), which is how the harness tells
// which of several people its yaw belongs to.
#pragma once

#include <string>
#include <vector>

#include "algorithms/common/estimator.h"
#include "algorithms/common/person_segmenter.h"

namespace posebench::torso_pca {

/// Set by name as torso_pca.NAME (`posebench run --set`, a suite's options).
struct Options {
  common::PersonSegmenterOptions segmenter;
  /// Torso band: from band_low to band_high of the person's top height above the floor
  /// (fractions of the segmented height; chest to below the shoulders). 0.6 from
  /// `posebench sweep scenarios/ci.yaml --param torso_pca.band_low=0.4:0.7:0.05`: mean error
  /// 4.1 deg against 10.1 at 0.55, and better on every scenario of the default suite too.
  double band_low = 0.6;
  double band_high = 0.78;
  /// Fewest torso points for an estimate.
  int min_torso_points = 50;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

class TorsoPcaEstimator final : public common::DescribedEstimator<TorsoPcaEstimator, Options> {
 public:
  static constexpr common::EstimatorDescriptor kDescriptor{
      .name = "torso_pca",
      .description = "reference: torso yaw from the principal axes of the person's depth points "
                     "(front/back ambiguous: reports the camera-facing half)",
      .paper = "reference",
      .needs = common::InputSet(common::Input::kDepth),
      .gives = common::Output::kTorsoYaw | common::Output::kFloorPosition,
  };

  explicit TorsoPcaEstimator(const Options& options);
  void Reset(const common::Background& background) override;
  common::Estimate Process(const common::Observation& observation) override;

 private:
  common::PersonSegmenter segmenter_;
};

}  // namespace posebench::torso_pca
