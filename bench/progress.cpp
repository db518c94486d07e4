#include "bench/progress.h"

#include <unistd.h>

#include <algorithm>

namespace posebench::bench {

ProgressBar::ProgressBar(std::string label, int total, bool enabled)
    : label_(std::move(label)),
      total_(std::max(total, 1)),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Update(int done) {
  if (!enabled_ || finished_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = done * kWidth / total_;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r%s [%s] %d/%d  %.1f/s  eta %.0fs ", label_.c_str(), bar.c_str(), done,
                 total_, rate, eta);
    std::fflush(stderr);
  } else {
    const int decile = done * 10 / total_;
    if (decile != last_decile_) {
      last_decile_ = decile;
      std::fprintf(stderr, "%s %d/%d (%.1f/s)\n", label_.c_str(), done, total_, rate);
    }
  }
}

void ProgressBar::Finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace posebench::bench
