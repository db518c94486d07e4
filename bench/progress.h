// A progress bar for long work, on stderr. On a terminal it redraws one line; otherwise it
// prints a line at every 10 % so CI logs stay short. The command line owns it; library code
// never prints.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace posebench::bench {

class ProgressBar {
 public:
  ProgressBar(std::string label, int total, bool enabled = true);
  ~ProgressBar();
  /// done items so far (0..total).
  void Update(int done);
  void Finish();

 private:
  std::string label_;
  int total_;
  bool enabled_;
  bool tty_;
  bool finished_ = false;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace posebench::bench
