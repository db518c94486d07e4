#include "bench/metrics/stats.h"

#include <algorithm>
#include <cmath>

namespace posebench::bench::metrics {

ErrorStats Summarize(const std::vector<double>& errors) {
  ErrorStats s;
  s.count = static_cast<int>(errors.size());
  if (errors.empty()) return s;
  double sum = 0.0;
  double max = errors.front();
  for (double e : errors) {
    sum += e;
    max = std::max(max, e);
  }
  s.mean = sum / static_cast<double>(errors.size());
  double sq = 0.0;
  for (double e : errors) sq += (e - s.mean) * (e - s.mean);
  s.std = std::sqrt(sq / static_cast<double>(errors.size()));
  s.max = max;
  std::vector<double> sorted = errors;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  s.median = (n % 2 == 1) ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  return s;
}

double Percent(int numerator, int denominator) {
  if (denominator == 0) return kNaN;
  return 100.0 * static_cast<double>(numerator) / static_cast<double>(denominator);
}

}  // namespace posebench::bench::metrics
