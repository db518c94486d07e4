// Paper 000 (Robust model-based 3D torso pose estimation in RGB-D sequences), section 3,
// "Quantitative Results" and Table 1: detection percentage (DP) and the mean and standard
// deviation of the torso (body) orientation error. Also the angle-error summary every angular
// metric shares (paper 002's torso orientation, paper 003 section 5.3, paper 004's DOF).
#pragma once

#include <optional>
#include <vector>

#include "bench/metrics/stats.h"

namespace posebench::bench::metrics {

/// Paper 000 Table 1: "DP= percentage of frames where body orientation was estimated".
struct DetectionSummary {
  int frames_total = 0;     ///< frames that count (all frames, or those with a person present)
  int frames_detected = 0;  ///< of those, frames with an estimate
  double dp_percent = kNaN;  ///< 100 * frames_detected / frames_total; NaN with no frames
  /// Frames with an estimate but no person present (only the overload with person_present
  /// counts them; they are not in frames_detected).
  int false_detections = 0;
};

/// DP over every frame, as paper 000 counts it: "percentage of frames where an estimation has
/// been provided (DP)" (section 3, Quantitative Results). Its six test sequences are "single
/// users performing a variety of poses" in view throughout, so the paper's denominator is all
/// frames of the sequence.
DetectionSummary DetectionPercentage(const std::vector<bool>& detected);

/// DP over the frames with a person present only (a posebench extension for scenarios where
/// the person walks in and out of view, not in paper 000): frames without a person are out of
/// the denominator, and an estimate there is a false detection. Sizes must match.
DetectionSummary DetectionPercentage(const std::vector<bool>& detected,
                                     const std::vector<bool>& person_present);

/// Summary of absolute angle errors, in degrees (the papers report degrees).
struct AngleErrorSummary {
  int frames_total = 0;  ///< frames given
  int frames_used = 0;   ///< frames with an estimate, over which the figures are computed
  double mean_error_deg = kNaN;
  double std_error_deg = kNaN;  ///< population standard deviation (see ErrorStats::std)
  double median_error_deg = kNaN;
  double max_error_deg = kNaN;
};

/// The angular error of one estimate, |wrap(estimated - truth)| in radians, in [0, pi]:
/// 179 deg against -179 deg is 2 deg, not 358.
double AngleErrorRad(double estimated_rad, double truth_rad);

/// Paper 000 section 3: "mean error of the estimated from the actual orientation (muE) and
/// standard deviation of the error (sigmaE). The average values shown, are calculated over only
/// the frames where an estimation has been derived." Error per frame = |wrap(e - t)|, wrapped to
/// (-180, 180] so that orientations either side of +-180 deg compare correctly. Frames with
/// std::nullopt are left out (frames_used says how many were used). Input radians; figures in
/// degrees. Sizes must match.
AngleErrorSummary OrientationError(const std::vector<std::optional<double>>& estimated_rad,
                                   const std::vector<double>& truth_rad);

/// Summarises per-frame angle errors already computed (radians, >= 0; nullopt = no estimate).
AngleErrorSummary SummarizeAngleErrors(const std::vector<std::optional<double>>& error_rad);

/// One row of paper 000's Table 1: DP, muE, sigmaE for one sequence.
struct OrientationSummary {
  DetectionSummary detection;  ///< DP over all frames
  AngleErrorSummary error;     ///< over the frames with an estimate
};

/// Paper 000 Table 1 for one sequence: DP and the orientation error together.
OrientationSummary TorsoOrientation(const std::vector<std::optional<double>>& estimated_rad,
                                    const std::vector<double>& truth_rad);

/// Paper 000 Table 1's "Average" row over several sequences.
struct OrientationAverage {
  int sequences_total = 0;
  int sequences_used = 0;  ///< sequences with at least one estimate (DP > 0)
  double dp_percent = kNaN;
  double mean_error_deg = kNaN;
  double std_error_deg = kNaN;
};

/// Table 1's "Average" row as the paper computes it: the unweighted mean, over sequences, of
/// each sequence's DP, muE and sigmaE (not a pooled mean over frames), over only the sequences
/// where an estimation was derived. The paper's own numbers prove both choices: its "Ours"
/// average DP 96.80 % is (99.43 + 97.06 + 92.30 + 99.47 + 98.83 + 93.76) / 6, and its OpenNI
/// average DP 68.56 % is (88.07 + 25.35 + 83.81 + 77.02) / 4, leaving out test cases 5-6 where
/// OpenNI's DP was 0 % ("calculated over only the frames where an estimation has been
/// derived"). Note that this makes the averaged DP flattering for a method that fails whole
/// sequences; sequences_total and sequences_used say so.
OrientationAverage AverageOverSequences(const std::vector<OrientationSummary>& sequences);

}  // namespace posebench::bench::metrics
