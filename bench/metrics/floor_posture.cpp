#include "bench/metrics/floor_posture.h"

#include <cmath>

namespace posebench::bench::metrics {

FloorPositionSummary FloorPositionError(
    const std::vector<std::optional<Eigen::Vector3d>>& estimated_world_m,
    const std::vector<Eigen::Vector3d>& truth_world_m) {
  POSEBENCH_METRICS_CHECK(estimated_world_m.size() == truth_world_m.size());
  FloorPositionSummary s;
  s.frames_total = static_cast<int>(truth_world_m.size());
  std::vector<double> err;
  err.reserve(truth_world_m.size());
  for (std::size_t f = 0; f < truth_world_m.size(); ++f) {
    if (!estimated_world_m[f]) continue;
    const double dx = estimated_world_m[f]->x() - truth_world_m[f].x();
    const double dz = estimated_world_m[f]->z() - truth_world_m[f].z();
    err.push_back(std::sqrt(dx * dx + dz * dz));
  }
  const ErrorStats st = Summarize(err);
  s.frames_used = st.count;
  s.mean_error_m = st.mean;
  s.std_error_m = st.std;
  s.median_error_m = st.median;
  s.max_error_m = st.max;
  return s;
}

PostureSummary PostureAccuracy(const std::vector<std::optional<Posture>>& estimated,
                               const std::vector<Posture>& truth) {
  POSEBENCH_METRICS_CHECK(estimated.size() == truth.size());
  PostureSummary s;
  s.frames_total = static_cast<int>(truth.size());
  for (std::size_t f = 0; f < truth.size(); ++f) {
    if (!estimated[f]) continue;
    const int t = static_cast<int>(truth[f]);
    const int e = static_cast<int>(*estimated[f]);
    POSEBENCH_METRICS_CHECK(t >= 0 && t < kNumPostures && e >= 0 && e < kNumPostures);
    ++s.frames_used;
    ++s.confusion[t][e];
    s.frames_correct += t == e ? 1 : 0;
  }
  s.accuracy_percent = Percent(s.frames_correct, s.frames_used);
  return s;
}

}  // namespace posebench::bench::metrics
