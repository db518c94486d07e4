#include "bench/metrics/angles.h"

namespace posebench::bench::metrics {

DofErrorSummary DofErrors(const std::vector<std::optional<ArticulatedAngles>>& estimated_rad,
                          const std::vector<ArticulatedAngles>& truth_rad) {
  POSEBENCH_METRICS_CHECK(estimated_rad.size() == truth_rad.size());
  DofErrorSummary s;
  s.frames_total = static_cast<int>(truth_rad.size());
  std::vector<std::optional<double>> err(truth_rad.size());
  double sum_mean = 0.0, sum_std = 0.0;
  for (int d = 0; d < common::kNumArticulatedDof; ++d) {
    for (std::size_t f = 0; f < truth_rad.size(); ++f) {
      err[f] = estimated_rad[f] ? std::optional<double>(AngleErrorRad((*estimated_rad[f])[d],
                                                                      truth_rad[f][d]))
                                : std::nullopt;
    }
    s.per_dof[d] = SummarizeAngleErrors(err);
    sum_mean += s.per_dof[d].mean_error_deg;
    sum_std += s.per_dof[d].std_error_deg;
  }
  s.frames_used = s.per_dof[0].frames_used;
  if (s.frames_used > 0) {
    s.average_mean_error_deg = sum_mean / common::kNumArticulatedDof;
    s.average_std_error_deg = sum_std / common::kNumArticulatedDof;
  }
  return s;
}

}  // namespace posebench::bench::metrics
