#include "bench/metrics/joints.h"

namespace posebench::bench::metrics {
namespace {

struct Sample {
  int joint;
  double distance_m;
};

// Checks shapes and collects the evaluated (joint, distance) pairs in frame-major order.
std::vector<Sample> CollectSamples(const std::vector<std::optional<JointPositions>>& estimated,
                                   const std::vector<JointPositions>& truth,
                                   const std::vector<std::vector<bool>>& joint_valid,
                                   JointErrorSummary* summary) {
  POSEBENCH_METRICS_CHECK(estimated.size() == truth.size());
  POSEBENCH_METRICS_CHECK(joint_valid.size() == truth.size());
  const std::size_t num_joints = truth.empty() ? 0 : truth.front().size();
  std::vector<Sample> samples;
  for (std::size_t f = 0; f < truth.size(); ++f) {
    POSEBENCH_METRICS_CHECK(truth[f].size() == num_joints);
    POSEBENCH_METRICS_CHECK(joint_valid[f].size() == num_joints);
    if (estimated[f]) POSEBENCH_METRICS_CHECK(estimated[f]->size() == num_joints);
    if (estimated[f]) ++summary->frames_with_estimate;
    for (std::size_t j = 0; j < num_joints; ++j) {
      if (!joint_valid[f][j]) continue;
      if (!estimated[f]) {
        ++summary->joints_in_missing_frames;
        continue;
      }
      const Eigen::Vector3d& e = (*estimated[f])[j];
      if (!e.allFinite()) {
        ++summary->joints_not_estimated;
        continue;
      }
      samples.push_back({static_cast<int>(j), (e - truth[f][j]).norm()});
    }
  }
  summary->frames_total = static_cast<int>(truth.size());
  summary->per_joint_count.assign(num_joints, 0);
  return samples;
}

double FractionBelow(const std::vector<Sample>& samples, double threshold_m) {
  if (samples.empty()) return kNaN;
  int below = 0;
  for (const Sample& s : samples) below += s.distance_m < threshold_m ? 1 : 0;
  return static_cast<double>(below) / static_cast<double>(samples.size());
}

}  // namespace

JointErrorSummary JointErrors(const std::vector<std::optional<JointPositions>>& estimated,
                              const std::vector<JointPositions>& truth,
                              const std::vector<std::vector<bool>>& joint_valid,
                              double threshold_m) {
  JointErrorSummary s;
  s.threshold_m = threshold_m;
  const std::vector<Sample> samples = CollectSamples(estimated, truth, joint_valid, &s);
  std::vector<double> d;
  d.reserve(samples.size());
  const std::size_t num_joints = s.per_joint_count.size();
  std::vector<double> sum(num_joints, 0.0);
  std::vector<int> below(num_joints, 0);
  for (const Sample& x : samples) {
    d.push_back(x.distance_m);
    ++s.per_joint_count[x.joint];
    sum[x.joint] += x.distance_m;
    below[x.joint] += x.distance_m < threshold_m ? 1 : 0;
  }
  const ErrorStats st = Summarize(d);
  s.joints_evaluated = st.count;
  s.ade_m = st.mean;
  s.mpjpe_m = st.mean;
  s.std_m = st.std;
  s.median_m = st.median;
  s.max_m = st.max;
  s.map = FractionBelow(samples, threshold_m);
  s.per_joint_ade_m.assign(num_joints, kNaN);
  s.per_joint_precision.assign(num_joints, kNaN);
  for (std::size_t j = 0; j < num_joints; ++j) {
    if (s.per_joint_count[j] == 0) continue;
    const double n = static_cast<double>(s.per_joint_count[j]);
    s.per_joint_ade_m[j] = sum[j] / n;
    s.per_joint_precision[j] = static_cast<double>(below[j]) / n;
  }
  return s;
}

JointErrorSummary JointErrors(const std::vector<std::optional<JointPositions>>& estimated,
                              const std::vector<JointPositions>& truth, double threshold_m) {
  std::vector<std::vector<bool>> valid(truth.size());
  for (std::size_t f = 0; f < truth.size(); ++f) valid[f].assign(truth[f].size(), true);
  return JointErrors(estimated, truth, valid, threshold_m);
}

double Pck(const std::vector<std::optional<JointPositions>>& estimated,
           const std::vector<JointPositions>& truth,
           const std::vector<std::vector<bool>>& joint_valid, double threshold_m) {
  JointErrorSummary s;
  return FractionBelow(CollectSamples(estimated, truth, joint_valid, &s), threshold_m);
}

std::vector<std::pair<double, double>> PrecisionCurve(
    const std::vector<std::optional<JointPositions>>& estimated,
    const std::vector<JointPositions>& truth, const std::vector<std::vector<bool>>& joint_valid,
    const std::vector<double>& thresholds_m) {
  JointErrorSummary s;
  const std::vector<Sample> samples = CollectSamples(estimated, truth, joint_valid, &s);
  std::vector<std::pair<double, double>> curve;
  curve.reserve(thresholds_m.size());
  for (double t : thresholds_m) curve.emplace_back(t, FractionBelow(samples, t));
  return curve;
}

}  // namespace posebench::bench::metrics
