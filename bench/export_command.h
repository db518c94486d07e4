// `posebench export SCENARIO|SUITE DIR`: writes what the sensors give (colour, depth,
// calibration, camera poses per frame) and no ground truth, for an estimator outside posebench.
// The folder and the estimates file it answers with are documented in bench/PROTOCOL.md.
#pragma once

#include <string>
#include <vector>

namespace posebench::bench {

/// argv: the arguments after "export". Returns the exit code (0, 1 a write failed, 2 usage or
/// a bad scenario file).
int RunExport(const std::vector<std::string>& argv);
/// The command's help text.
const char* ExportHelp();

}  // namespace posebench::bench
