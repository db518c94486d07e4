// An estimator as a folder of algorithms/ holds one (algorithms/README.md), kept in tests/: it
// reports the same torso yaw every frame. It proves that adding an estimator is this file and
// one registration line (estimator_kit_test.cpp), with no change to the harness.
#pragma once

#include <string>
#include <vector>

#include "algorithms/common/estimator.h"

namespace posebench::constant_yaw {

/// Set by name as constant_yaw.NAME.
struct Options {
  /// The yaw reported every frame, relative to the camera, degrees.
  double yaw_deg = 0.0;
  bool IsValid(std::string* error) const {
    if (yaw_deg > -180.0 && yaw_deg <= 180.0) return true;
    if (error) *error = "yaw_deg must be in (-180, 180]";
    return false;
  }
  std::vector<common::OptionField> Fields() {
    return {{"yaw_deg", "deg", "the torso yaw reported every frame", &yaw_deg}};
  }
};

class ConstantYawEstimator final : public common::DescribedEstimator<ConstantYawEstimator, Options> {
 public:
  static constexpr common::EstimatorDescriptor kDescriptor{
      .name = "constant_yaw",
      .description = "test: the same torso yaw every frame",
      .paper = "reference",
      .needs = common::InputSet(common::Input::kRgb),
      .gives = common::OutputSet(common::Output::kTorsoYaw),
  };

  explicit ConstantYawEstimator(const Options& options) : DescribedEstimator(options) {}
  void Reset(const common::Background&) override {}
  common::Estimate Process(const common::Observation&) override {
    common::Estimate estimate;
    estimate.valid = true;
    estimate.AddPerson().torso_yaw_rad = options_.yaw_deg * 3.14159265358979323846 / 180.0;
    return estimate;
  }
};

}  // namespace posebench::constant_yaw
