// The machine a run was timed on, and the reference workload that frame rates are compared
// against: speeds from different runs on shared, noisy machines are compared only as ratios to
// a workload measured in the same run (issue 3, section 4).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

namespace posebench::bench {

/// Cores (std::thread::hardware_concurrency), CPU model (/proc/cpuinfo), kernel (uname), and
/// posebench's version.
nlohmann::json MachineDescription();

/// A fixed, deterministic piece of per-frame work of the kind estimators do (back-projecting a
/// 320x240 depth image, accumulating second moments, a 3x3 median filter; about 0.7 ms here).
/// The runner times it on the estimating thread between frames, under the same load as the
/// estimators, so that an estimator's cost relative to it is comparable across runs and
/// machines. It is short on purpose: a long task is preempted more often than a short one on a
/// loaded machine, which would skew the ratio.
class ReferenceWorkload {
 public:
  ReferenceWorkload();
  /// Runs the work once on the calling thread; milliseconds.
  double RunOnceMs();

 private:
  cv::Mat depth_, gray_, filtered_;
  double sink_ = 0;
};

/// Median of a list of times (NaN when empty).
double MedianMs(std::vector<double> ms);

}  // namespace posebench::bench
