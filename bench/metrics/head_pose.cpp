#include "bench/metrics/head_pose.h"

#include <algorithm>
#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::bench::metrics {

HeadPoseSummary HeadPoseSuccess(const std::vector<std::optional<double>>& estimated_yaw_rad,
                                const std::vector<double>& truth_yaw_rad,
                                double success_threshold_rad,
                                const std::vector<double>& bin_edges_deg, YawBinning binning) {
  POSEBENCH_METRICS_CHECK(estimated_yaw_rad.size() == truth_yaw_rad.size());
  POSEBENCH_METRICS_CHECK(bin_edges_deg.size() >= 2);
  for (std::size_t i = 1; i < bin_edges_deg.size(); ++i) {
    POSEBENCH_METRICS_CHECK(bin_edges_deg[i - 1] < bin_edges_deg[i]);
  }
  HeadPoseSummary s;
  s.success_threshold_deg = common::RadToDeg(success_threshold_rad);
  const std::size_t num_bins = bin_edges_deg.size() - 1;
  s.bins.resize(num_bins);
  for (std::size_t b = 0; b < num_bins; ++b) {
    s.bins[b].lower_deg = bin_edges_deg[b];
    s.bins[b].upper_deg = bin_edges_deg[b + 1];
  }
  s.error = OrientationError(estimated_yaw_rad, truth_yaw_rad);
  s.frames_total = static_cast<int>(truth_yaw_rad.size());
  for (std::size_t f = 0; f < truth_yaw_rad.size(); ++f) {
    const bool has = estimated_yaw_rad[f].has_value();
    const bool ok = has && AngleErrorRad(*estimated_yaw_rad[f], truth_yaw_rad[f]) <=
                               success_threshold_rad;
    s.frames_with_estimate += has ? 1 : 0;
    s.successes += ok ? 1 : 0;
    double v = common::RadToDeg(common::WrapAngle(truth_yaw_rad[f]));
    // A wrapped yaw is within [-180, 180] deg; clamp so that a rounding of the degree
    // conversion cannot push +-180 out of the last bin.
    v = std::clamp(v, -180.0, 180.0);
    if (binning == YawBinning::kAbsolute) v = std::abs(v);
    std::optional<std::size_t> bin;
    for (std::size_t b = 0; b < num_bins && !bin; ++b) {
      const bool last = b + 1 == num_bins;
      if (v >= bin_edges_deg[b] && (v < bin_edges_deg[b + 1] || (last && v == bin_edges_deg[b + 1])))
        bin = b;
    }
    if (!bin) {
      ++s.frames_outside_bins;
      continue;
    }
    HeadPoseBin& hb = s.bins[*bin];
    ++hb.frames_total;
    hb.frames_with_estimate += has ? 1 : 0;
    hb.successes += ok ? 1 : 0;
  }
  for (HeadPoseBin& hb : s.bins) hb.success_rate_percent = Percent(hb.successes, hb.frames_total);
  s.success_rate_percent = Percent(s.successes, s.frames_total);
  s.success_rate_of_estimated_percent = Percent(s.successes, s.frames_with_estimate);
  return s;
}

std::vector<double> UniformBinEdgesDeg(double lower_deg, double upper_deg, double width_deg) {
  POSEBENCH_METRICS_CHECK(width_deg > 0.0 && upper_deg > lower_deg);
  const double steps = (upper_deg - lower_deg) / width_deg;
  const long n = std::lround(steps);
  POSEBENCH_METRICS_CHECK(n >= 1 && std::abs(steps - static_cast<double>(n)) < 1e-9 * (1.0 + steps));
  std::vector<double> edges;
  edges.reserve(static_cast<std::size_t>(n) + 1);
  // Each edge from lower + i * width (no accumulated sum), the last exactly upper.
  for (long i = 0; i < n; ++i) edges.push_back(lower_deg + static_cast<double>(i) * width_deg);
  edges.push_back(upper_deg);
  return edges;
}

}  // namespace posebench::bench::metrics
