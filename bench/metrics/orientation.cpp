#include "bench/metrics/orientation.h"

#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::bench::metrics {

DetectionSummary DetectionPercentage(const std::vector<bool>& detected) {
  DetectionSummary s;
  s.frames_total = static_cast<int>(detected.size());
  for (bool d : detected) s.frames_detected += d ? 1 : 0;
  s.dp_percent = Percent(s.frames_detected, s.frames_total);
  return s;
}

DetectionSummary DetectionPercentage(const std::vector<bool>& detected,
                                     const std::vector<bool>& person_present) {
  POSEBENCH_METRICS_CHECK(detected.size() == person_present.size());
  DetectionSummary s;
  for (std::size_t i = 0; i < detected.size(); ++i) {
    if (person_present[i]) {
      ++s.frames_total;
      s.frames_detected += detected[i] ? 1 : 0;
    } else if (detected[i]) {
      ++s.false_detections;
    }
  }
  s.dp_percent = Percent(s.frames_detected, s.frames_total);
  return s;
}

double AngleErrorRad(double estimated_rad, double truth_rad) {
  return std::abs(common::WrapAngle(estimated_rad - truth_rad));
}

AngleErrorSummary SummarizeAngleErrors(const std::vector<std::optional<double>>& error_rad) {
  AngleErrorSummary s;
  s.frames_total = static_cast<int>(error_rad.size());
  std::vector<double> deg;
  deg.reserve(error_rad.size());
  for (const auto& e : error_rad) {
    if (e) deg.push_back(common::RadToDeg(*e));
  }
  const ErrorStats st = Summarize(deg);
  s.frames_used = st.count;
  s.mean_error_deg = st.mean;
  s.std_error_deg = st.std;
  s.median_error_deg = st.median;
  s.max_error_deg = st.max;
  return s;
}

AngleErrorSummary OrientationError(const std::vector<std::optional<double>>& estimated_rad,
                                   const std::vector<double>& truth_rad) {
  POSEBENCH_METRICS_CHECK(estimated_rad.size() == truth_rad.size());
  std::vector<std::optional<double>> err(estimated_rad.size());
  for (std::size_t i = 0; i < estimated_rad.size(); ++i) {
    if (estimated_rad[i]) err[i] = AngleErrorRad(*estimated_rad[i], truth_rad[i]);
  }
  return SummarizeAngleErrors(err);
}

OrientationSummary TorsoOrientation(const std::vector<std::optional<double>>& estimated_rad,
                                    const std::vector<double>& truth_rad) {
  OrientationSummary s;
  s.error = OrientationError(estimated_rad, truth_rad);
  std::vector<bool> detected(estimated_rad.size());
  for (std::size_t i = 0; i < estimated_rad.size(); ++i) detected[i] = estimated_rad[i].has_value();
  s.detection = DetectionPercentage(detected);
  return s;
}

OrientationAverage AverageOverSequences(const std::vector<OrientationSummary>& sequences) {
  OrientationAverage a;
  a.sequences_total = static_cast<int>(sequences.size());
  double dp = 0.0, mean = 0.0, std_dev = 0.0;
  for (const OrientationSummary& s : sequences) {
    if (s.detection.frames_detected == 0 || s.error.frames_used == 0) continue;
    ++a.sequences_used;
    dp += s.detection.dp_percent;
    mean += s.error.mean_error_deg;
    std_dev += s.error.std_error_deg;
  }
  if (a.sequences_used == 0) return a;
  const double n = static_cast<double>(a.sequences_used);
  a.dp_percent = dp / n;
  a.mean_error_deg = mean / n;
  a.std_error_deg = std_dev / n;
  return a;
}

}  // namespace posebench::bench::metrics
