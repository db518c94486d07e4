// `posebench run`, `posebench check` and `posebench baseline`: the commands CI and users run
// every day. Each returns the process exit status (0 ok, 1 a check failed or the work failed,
// 2 bad input) and prints its own messages.
#pragma once

#include <string>
#include <vector>

#include "bench/registry.h"
#include "sim/scenario/scenario.h"

namespace posebench::bench {

int RunRun(const std::vector<std::string>& argv);
int RunCheck(const std::vector<std::string>& argv);
int RunBaseline(const std::vector<std::string>& argv);
int RunEval(const std::vector<std::string>& argv);

extern const char* const kRunHelp;
extern const char* const kCheckHelp;
extern const char* const kBaselineHelp;
extern const char* const kEvalHelp;

/// `--set` values split by their first dot: "avatar.height_m=1.6" goes to the scenario's
/// people, "torso_pca.band_low=0.5" to that estimator.
struct Settings {
  std::vector<std::pair<std::string, std::string>> avatar;  ///< key (after "avatar.") = value
  std::map<std::string, OptionSettings> estimators;
};
/// Parses "NAME.key=value" items; errors name the item and what was expected.
bool ParseSettings(const std::vector<std::string>& items, Settings* out, std::string* error);
/// Applies avatar settings to every person of the scenario: height_m, global_scale,
/// width_factor, or segments_m.NAME (a Drillis-Contini segment: thigh, shank, ...).
bool ApplyAvatarSettings(const std::vector<std::pair<std::string, std::string>>& avatar,
                         sim::Scenario* scenario, std::string* error);

}  // namespace posebench::bench
