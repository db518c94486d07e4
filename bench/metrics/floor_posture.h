// Paper 003 (Human 3D pose estimation with a tilting camera for social mobile robot
// interaction). Floor position: section 5.2.1, Test #1, Figure 7: "The errors measured as
// L2-distances from the estimated user positions to their corresponding ground truth value",
// and Figures 8b and 12: "Average errors measured as L2-distances from the estimated positions
// to their corresponding ground truth". Posture: section 4.1, "Human Posture Identification":
// the method infers "the human's posture (horizontal or vertical)", i.e. lying down or
// standing up. The paper reports posture only qualitatively (section 5.2.1, lying humans; the
// Orbbec baseline gives nothing there), so the confusion matrix and accuracy below are
// posebench's figures for it; sitting is added because the Multi-View tests (Figure 11) have
// seated people.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/posture.h"
#include "bench/metrics/stats.h"

namespace posebench::bench::metrics {

struct FloorPositionSummary {
  int frames_total = 0;
  int frames_used = 0;  ///< frames with an estimate
  double mean_error_m = kNaN;
  double std_error_m = kNaN;  ///< population standard deviation
  double median_error_m = kNaN;
  double max_error_m = kNaN;
};

/// Floor-position error of paper 003: per frame the L2 distance on the floor plane,
/// ||(x_e, z_e) - (x_t, z_t)||, between world positions (metres; world +Y is up and the floor
/// is Y = 0, so Y is ignored: a lying person's height above the floor does not count). Frames
/// with std::nullopt are left out; sizes must match.
FloorPositionSummary FloorPositionError(
    const std::vector<std::optional<Eigen::Vector3d>>& estimated_world_m,
    const std::vector<Eigen::Vector3d>& truth_world_m);

using common::kNumPostures;
using common::Posture;

struct PostureSummary {
  int frames_total = 0;
  int frames_used = 0;  ///< frames with an estimate
  int frames_correct = 0;
  /// confusion[truth][estimate] over the frames used, indexed by Posture's value.
  std::array<std::array<int, kNumPostures>, kNumPostures> confusion{};
  /// 100 * frames_correct / frames_used; NaN with no frames used.
  double accuracy_percent = kNaN;
};

/// Posture classification accuracy and confusion matrix (see the file comment). Frames with
/// std::nullopt are left out of the matrix and the accuracy; sizes must match.
PostureSummary PostureAccuracy(const std::vector<std::optional<Posture>>& estimated,
                               const std::vector<Posture>& truth);

}  // namespace posebench::bench::metrics
