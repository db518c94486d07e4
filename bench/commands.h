// posebench's subcommands. Each returns the process exit code: 0 success, 1 a failed check or
// run, 2 a usage error (bad option, missing argument, bad input file).
#pragma once

#include <string>
#include <vector>

namespace posebench::bench {

int RunCommandLine(const std::vector<std::string>& args);

}  // namespace posebench::bench
