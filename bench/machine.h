// The machine a run was timed on, and the reference workload that frame rates are compared
// against: speeds from different runs on shared, noisy machines are compared only as ratios to
// a workload measured in the same run (issue 3, section 4).
#pragma once

#include <nlohmann/json.hpp>

namespace posebench::bench {

/// Cores (std::thread::hardware_concurrency), CPU model (/proc/cpuinfo), kernel (uname), and
/// posebench's version.
nlohmann::json MachineDescription();

/// A fixed, deterministic piece of per-frame work of the kind estimators do (back-projecting a
/// 640x480 depth image, accumulating second moments, a 5x5 median filter), timed `repetitions`
/// times on the calling thread. Returns the median in milliseconds.
double ReferenceWorkloadMs(int repetitions);

/// Median of a list of times (NaN when empty).
double MedianMs(std::vector<double> ms);

}  // namespace posebench::bench
