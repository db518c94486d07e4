// Reference estimator: the person's floor position from the centroid of their depth points,
// and posture (standing, sitting, lying) from the height and footprint of those points.
//
// A floor for the reports to compare paper 003's method with, not a paper's method. The
// centroid of the visible surface lies in front of the body's axis (towards the camera), by
// about half the body's depth: that bias is part of what it measures.
#pragma once

#include <string>
#include <vector>

#include "algorithms/common/estimator.h"
#include "algorithms/common/person_segmenter.h"

namespace posebench::floor_centroid {

/// Set by name as floor_centroid.NAME (`posebench run --set`, a suite's options).
struct Options {
  common::PersonSegmenterOptions segmenter;
  /// Top of the points above the floor, metres: below lying_max_height_m the person is lying;
  /// below sitting_max_height_m (and not lying) sitting; otherwise standing. For the avatars
  /// (1.52 m to 1.90 m) the top is about 0.35 m lying, 1.19 to 1.46 m seated (0.78 H) and
  /// 1.52 to 1.90 m standing; the thresholds sit in the gaps, the sitting one in a narrow
  /// gap (the tallest seated against the shortest standing).
  double lying_max_height_m = 0.75;
  double sitting_max_height_m = 1.49;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

class FloorCentroidEstimator final
    : public common::DescribedEstimator<FloorCentroidEstimator, Options> {
 public:
  static constexpr common::EstimatorDescriptor kDescriptor{
      .name = "floor_centroid",
      .description = "reference: floor position from the centroid of the person's depth points; "
                     "posture from their height",
      .paper = "reference",
      .needs = common::InputSet(common::Input::kDepth),
      .gives = common::Output::kFloorPosition | common::Output::kPosture,
  };

  explicit FloorCentroidEstimator(const Options& options);
  void Reset(const common::Background& background) override;
  common::Estimate Process(const common::Observation& observation) override;

 private:
  common::PersonSegmenter segmenter_;
};

}  // namespace posebench::floor_centroid
