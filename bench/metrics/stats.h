// Shared building blocks of the metrics: the always-on precondition check and the summary
// statistics (mean, standard deviation, median, maximum) of a list of errors.
//
// Conventions for every metric in bench/metrics (see metrics.h):
//   - Inputs are per frame, in the same order for estimate and ground truth. An estimate that is
//     missing for a frame (the estimator gave nothing) is std::nullopt.
//   - Missing frames count against detection figures (DP, recall, success rates) and are left
//     out of error means, as papers 000 and 001 do; every summary says how many frames there
//     were (frames_total) and how many were used.
//   - An error figure over no samples is NaN (quiet NaN, not 0), with its count 0: "no data" must
//     not read as "perfect". A percentage over no frames is NaN too.
//   - Mismatched lengths or shapes between estimate and truth are a programmer's mistake (the
//     harness builds both from one sequence): POSEBENCH_METRICS_CHECK aborts, in every build
//     type (the bench builds Release, where assert() would be compiled out and the metric would
//     read past the end of a vector).
//   - Pure functions: no state, no printing, no randomness; the same inputs give the same bits.
#pragma once

#include <cstdlib>
#include <limits>
#include <vector>

/// Aborts (in every build type, without printing: library code does not print) when a
/// precondition a caller must guarantee does not hold.
#define POSEBENCH_METRICS_CHECK(cond) \
  do {                                \
    if (!(cond)) std::abort();        \
  } while (false)

namespace posebench::bench::metrics {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Statistics of a list of errors, in the unit the errors came in.
struct ErrorStats {
  int count = 0;
  double mean = kNaN;
  /// Population standard deviation, sqrt(sum (e - mean)^2 / N). The papers do not say which
  /// they use (000 Table 1 "standard deviation of error", 004 Table 1 "SD"); the figure
  /// describes the errors of the frames that were evaluated, not a sample of some larger set,
  /// so it divides by N, and it is defined (0) for a single frame. Over > 100 frames the two
  /// differ by < 0.5 %.
  double std = kNaN;
  /// Middle value; the mean of the two middle values for an even count.
  double median = kNaN;
  double max = kNaN;
};

/// Summarises errors; all figures NaN and count 0 for an empty list. Summation is in input
/// order, so the result is bit-for-bit deterministic.
ErrorStats Summarize(const std::vector<double>& errors);

/// 100 * numerator / denominator; NaN when the denominator is 0.
double Percent(int numerator, int denominator);

}  // namespace posebench::bench::metrics
