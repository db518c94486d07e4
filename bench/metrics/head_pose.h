// Paper 002 (Visual human-robot communication in social settings), section III "Results",
// face pose: "The user was standing in front of the camera and turning his head in predefined
// directions, defined in the range of 0 deg +- 180 deg with an angular step of 10 deg. Results
// were derived from image sequences of a total of 7000 image frames and could be seen that the
// algorithm achieves high success rates for low angles ... which are decreased for higher
// angles. The algorithm also maintains significant success rates (more than 50%) for angles up
// to 120 deg". The success criterion itself is in the paper's reference [21], which is not
// among posebench's papers: posebench makes it a parameter (an estimate succeeds when its
// wrapped yaw error is at most success_threshold_rad) with kDefaultHeadPoseSuccessThresholdDeg
// as the scenarios' default, and bins by the true yaw: 10 deg bins of |true yaw|, the paper's
// angular step.
#pragma once

#include <optional>
#include <vector>

#include "bench/metrics/orientation.h"

namespace posebench::bench::metrics {

/// Posebench's default success threshold: paper 002's issue for face_pose_lsm states its
/// success criterion as "error under 15 degrees" (the paper's own is in its reference [21],
/// see the file comment). Half a bin more than the paper's 10 deg direction step: a frame held
/// at a step and estimated within the neighbouring step's middle still counts.
inline constexpr double kDefaultHeadPoseSuccessThresholdDeg = 15.0;

/// How frames are binned: by |true yaw| in [0, 180] (the paper speaks of "angles up to
/// 120 deg", which reads as the magnitude) or by the signed true yaw in (-180, 180].
enum class YawBinning { kAbsolute, kSigned };

struct HeadPoseBin {
  double lower_deg = 0.0;  ///< bin is [lower_deg, upper_deg); the last bin includes upper_deg
  double upper_deg = 0.0;
  int frames_total = 0;
  int frames_with_estimate = 0;
  int successes = 0;
  /// 100 * successes / frames_total: a frame without an estimate is a failure (it is a rate of
  /// frames, like DP). NaN for an empty bin.
  double success_rate_percent = kNaN;
};

struct HeadPoseSummary {
  int frames_total = 0;
  int frames_with_estimate = 0;
  int successes = 0;
  /// Frames whose binned true yaw lies outside every bin (counted in the overall figures only).
  int frames_outside_bins = 0;
  double success_threshold_deg = kDefaultHeadPoseSuccessThresholdDeg;
  double success_rate_percent = kNaN;  ///< 100 * successes / frames_total
  /// 100 * successes / frames_with_estimate: the rate when the estimator answers.
  double success_rate_of_estimated_percent = kNaN;
  std::vector<HeadPoseBin> bins;
  /// The yaw error over frames with an estimate, as OrientationError gives it.
  AngleErrorSummary error;
};

/// Head-pose (yaw) success rate per bin of true yaw and overall. Error per frame =
/// |wrap(estimated - truth)|; success when error <= success_threshold_rad. bin_edges_deg are
/// ascending (at least two); the true yaw, wrapped to (-180, 180] (and its magnitude for
/// kAbsolute), goes into bin i when edges[i] <= v < edges[i + 1], the last bin closed above.
/// Sizes must match.
HeadPoseSummary HeadPoseSuccess(const std::vector<std::optional<double>>& estimated_yaw_rad,
                                const std::vector<double>& truth_yaw_rad,
                                double success_threshold_rad,
                                const std::vector<double>& bin_edges_deg,
                                YawBinning binning = YawBinning::kAbsolute);

/// lower, lower + width, ..., up to and including upper (which must be lower + k * width up to
/// rounding): e.g. (0, 180, 10) gives the paper's 10 deg steps, 19 edges, 18 bins.
std::vector<double> UniformBinEdgesDeg(double lower_deg, double upper_deg, double width_deg);

}  // namespace posebench::bench::metrics
