// What the harness reads from a suite file beyond its scenario list (sim/scenario/scenario.h):
// which estimators to run, their option settings, and the regression check's tolerances.
//
//   suite: ci
//   scenarios: [wave_kinect.yaml, ...]
//   estimators: [torso_pca, floor_centroid]       # default: every registered estimator
//   options:                                      # per estimator, name: value
//     torso_pca: {band_low: 0.5}
//   check:
//     tolerances:           # allowed worsening of a figure against the baseline, in its unit
//       torso_yaw.mean_error_deg: 1.0             # FIGURE, ESTIMATOR/FIGURE or
//       torso_pca/torso_yaw.dp_percent: 2.0       #   SCENARIO/ESTIMATOR/FIGURE (most specific wins)
//     default_tolerance_percent: 1.0  # figures not listed: worsening allowed, % of the baseline
//     bounds:               # absolute limits, whatever the baseline says
//       torso_pca/torso_yaw.mean_error_deg: {max: 40}
//     speed_tolerance_ratio: 2.0  # an estimator's cost relative to the run's reference
//                                 # workload may grow by at most this factor
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/registry.h"
#include "sim/scenario/scenario.h"

namespace posebench::bench {

struct FigureBound {
  std::optional<double> min, max;
};

struct CheckConfig {
  /// Pattern (FIGURE, ESTIMATOR/FIGURE, SCENARIO/ESTIMATOR/FIGURE) -> allowed worsening, in
  /// the figure's unit.
  std::map<std::string, double> tolerances;
  /// For figures without a tolerance: allowed worsening as a percentage of |baseline|. Results
  /// are deterministic, so any movement means the code changed; the default allows only
  /// rounding-level change.
  double default_tolerance_percent = 0.0;
  std::map<std::string, FigureBound> bounds;
  /// Frame rate: relative cost (estimator ms / reference workload ms, both in one run) may be
  /// at most this many times the baseline's.
  double speed_tolerance_ratio = 2.0;
  bool IsValid(std::string* error) const;
};

/// The most specific pattern that matches (scenario, estimator, figure), or nullptr.
template <typename T>
const T* FindForFigure(const std::map<std::string, T>& by_pattern, const std::string& scenario,
                       const std::string& estimator, const std::string& figure) {
  for (const std::string& key :
       {scenario + "/" + estimator + "/" + figure, estimator + "/" + figure, figure}) {
    const auto it = by_pattern.find(key);
    if (it != by_pattern.end()) return &it->second;
  }
  return nullptr;
}

struct HarnessSuite {
  std::string name;
  std::string source_path;               ///< the suite or scenario file
  std::vector<std::string> scenario_paths;
  std::vector<std::string> estimators;   ///< names; every registered one when the file says none
  std::map<std::string, OptionSettings> options;  ///< estimator name -> settings
  CheckConfig check;
};

/// Reads a suite file, or makes a one-scenario suite of a scenario file (every estimator,
/// default check). Checks every scenario file, estimator name and option (by building each
/// estimator once), naming file, line and key of anything wrong.
bool LoadHarnessSuite(const std::string& path, HarnessSuite* out, std::string* error);

}  // namespace posebench::bench
