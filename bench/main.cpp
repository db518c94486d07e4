// posebench: the command line. Library code never prints; this file and bench/commands.cpp do.
#include <cstdio>
#include <string>
#include <vector>

#include "bench/commands.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return posebench::bench::RunCommandLine(args);
}
