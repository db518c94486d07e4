// Paper 001 (Robust human pose tracking for realistic service robot applications), section 7
// "Experimental evaluation": "a) Average Distance Error (ADE): Average distance between the
// ground truth and the estimated joint positions, and b) Mean Average Precision at 0.1m (mAP):
// Percentage of body joints where the distance between the ground truth and the estimated joint
// position is less than 0.1m." Figures 6 and 9 also give both per joint. Section 7.3: the
// ground truth "includes only joints visible in the specific frame", hence joint_valid.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bench/metrics/stats.h"

namespace posebench::bench::metrics {

/// One frame's joints, world metres, in a fixed joint order (the harness's choice, e.g.
/// common::Joint order or paper 001's 9 annotated joints). The same order in every frame.
using JointPositions = std::vector<Eigen::Vector3d>;

inline constexpr double kPaper001ThresholdM = 0.1;

struct JointErrorSummary {
  int frames_total = 0;
  int frames_with_estimate = 0;
  /// (frame, joint) pairs with valid truth in frames with an estimate and a finite estimated
  /// joint: the samples every figure below is computed over.
  int joints_evaluated = 0;
  /// Valid truth joints in frames without an estimate (left out, as the papers leave out
  /// frames without an estimate).
  int joints_in_missing_frames = 0;
  /// Valid truth joints whose estimated position is not finite (an estimator that did not
  /// place that joint): left out like a missing frame, and counted here.
  int joints_not_estimated = 0;
  double threshold_m = kPaper001ThresholdM;
  /// ADE: mean Euclidean distance over joints_evaluated pairs, pooled (each annotated joint in
  /// each frame counts once), metres.
  double ade_m = kNaN;
  /// MPJPE as computed here: the plain mean per-joint position error in world coordinates
  /// with no root or Procrustes alignment, so it equals ade_m; named for readers who expect it.
  double mpjpe_m = kNaN;
  double std_m = kNaN;     ///< population standard deviation of the distances
  double median_m = kNaN;
  double max_m = kNaN;
  /// mAP at threshold_m as paper 001 defines it: the fraction (0..1, as the paper prints it:
  /// "mAP 0.825") of evaluated joints whose distance is strictly less than threshold_m.
  double map = kNaN;
  /// Per joint (index = joint order): samples, ADE and precision at threshold_m (paper 001
  /// Figures 6 and 9). NaN for a joint with no samples. Empty when there are no frames.
  std::vector<int> per_joint_count;
  std::vector<double> per_joint_ade_m;
  std::vector<double> per_joint_precision;
};

/// ADE, MPJPE, mAP and the per-joint figures of paper 001 section 7. estimated[f] is nullopt
/// when the estimator gave no skeleton in frame f; otherwise it has as many joints as
/// truth[f]. joint_valid[f][j] says whether truth joint j counts in frame f (visible,
/// annotated). Every frame must have the same number of joints; sizes must match.
JointErrorSummary JointErrors(const std::vector<std::optional<JointPositions>>& estimated,
                              const std::vector<JointPositions>& truth,
                              const std::vector<std::vector<bool>>& joint_valid,
                              double threshold_m = kPaper001ThresholdM);

/// The same with every truth joint valid.
JointErrorSummary JointErrors(const std::vector<std::optional<JointPositions>>& estimated,
                              const std::vector<JointPositions>& truth,
                              double threshold_m = kPaper001ThresholdM);

/// PCK (3D): fraction of evaluated joints (as in JointErrors) closer than threshold_m, strictly;
/// the same number as JointErrors(...).map. NaN with no evaluated joints.
double Pck(const std::vector<std::optional<JointPositions>>& estimated,
           const std::vector<JointPositions>& truth,
           const std::vector<std::vector<bool>>& joint_valid, double threshold_m);

/// (threshold_m, PCK) for each threshold, in the order given.
std::vector<std::pair<double, double>> PrecisionCurve(
    const std::vector<std::optional<JointPositions>>& estimated,
    const std::vector<JointPositions>& truth, const std::vector<std::vector<bool>>& joint_valid,
    const std::vector<double>& thresholds_m);

}  // namespace posebench::bench::metrics
