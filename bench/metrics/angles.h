// Paper 004 (Towards real-time body pose estimation for presenters in meeting environments),
// section 4 "Experimental Results", Tests with Poser Movies Sequences: "the angles for each of
// the 16 DOF were measured and compared to the estimated angles ... The average and standard
// deviation of the joint angle errors are summarized in Table 1" ("Average and standard
// deviation of joint angle error distance in degrees").
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "algorithms/common/skeleton.h"
#include "bench/metrics/orientation.h"

namespace posebench::bench::metrics {

/// The 16 articulated DOF in radians, indexed by common::Dof (the first kNumArticulatedDof
/// values), signs and zero pose as algorithms/common/skeleton.h defines them.
using ArticulatedAngles = std::array<double, common::kNumArticulatedDof>;

struct DofErrorSummary {
  int frames_total = 0;
  int frames_used = 0;  ///< frames with an estimate
  /// Per DOF, indexed by common::Index(Dof): error = |wrap(estimated - truth)| per frame (the
  /// "joint angle error distance"), mean / population SD / median / max in degrees.
  std::array<AngleErrorSummary, common::kNumArticulatedDof> per_dof{};
  /// Table 1's "Average" row: the unweighted mean over the 16 DOF of the per-DOF mean and of
  /// the per-DOF SD (the paper's default-limb column checks: its 16 Avg values average to
  /// 6.107, printed 6.11, its SDs to 3.14). NaN with no frames used.
  double average_mean_error_deg = kNaN;
  double average_std_error_deg = kNaN;
};

/// Per-DOF joint-angle error of paper 004 Table 1. Plain absolute angle difference per DOF,
/// wrapped to [0, 180] deg (a DOF whose limits stay inside (-180, 180] is unaffected), no
/// re-parameterisation: both sides use the skeleton header's one angle definition. Frames with
/// std::nullopt are left out; sizes must match.
DofErrorSummary DofErrors(const std::vector<std::optional<ArticulatedAngles>>& estimated_rad,
                          const std::vector<ArticulatedAngles>& truth_rad);

}  // namespace posebench::bench::metrics
