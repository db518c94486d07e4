// `posebench sweep`: runs a suite across values of one estimator option or avatar parameter
// and writes a table, a plot and the best value (issue 3, section 6). Each point is an
// independent `posebench run` in its own process, so the points run on both cores at once.
#pragma once

#include <string>
#include <vector>

namespace posebench::bench {

extern const char* const kSweepHelp;
int RunSweep(const std::vector<std::string>& argv);

/// "NAME=from:to:step" (inclusive, step > 0, at most 1000 values) or "NAME=v1,v2,...".
/// Values are kept as the text passed to --set (ranges formatted with FormatDouble).
bool ParseSweepParam(const std::string& text, std::string* name, std::vector<std::string>* values,
                     std::string* error);

}  // namespace posebench::bench
