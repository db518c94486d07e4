#include "bench/metrics/people_tracking.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace posebench::bench::metrics {

std::vector<int> OptimalAssignment(const Eigen::MatrixXd& cost, double max_cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  std::vector<int> out(static_cast<std::size_t>(rows), -1);
  if (rows == 0 || cols == 0) return out;
  const int n = std::max(rows, cols);
  // Forbidden and padding entries cost more than any set of allowed pairs, so the minimum
  // first takes as many allowed pairs as there can be, then the cheapest of those.
  double largest = 0.0;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      if (std::isfinite(cost(i, j)) && cost(i, j) <= max_cost) largest = std::max(largest, std::abs(cost(i, j)));
    }
  }
  const double forbidden = (largest + 1.0) * (n + 1);
  auto at = [&](int i, int j) {
    if (i >= rows || j >= cols) return forbidden;
    const double c = cost(i, j);
    return std::isfinite(c) && c <= max_cost ? c : forbidden;
  };
  // Kuhn-Munkres with row and column potentials (1-based; column 0 is the sentinel): each row
  // in turn joins by a shortest augmenting path under the reduced costs.
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<int> row_of_col(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    row_of_col[0] = i;
    int j0 = 0;
    std::vector<double> min_to(n + 1, std::numeric_limits<double>::infinity());
    std::vector<bool> used(n + 1, false);
    do {
      used[j0] = true;
      const int i0 = row_of_col[j0];
      double delta = std::numeric_limits<double>::infinity();
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double reduced = at(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < min_to[j]) {
          min_to[j] = reduced;
          way[j] = j0;
        }
        if (min_to[j] < delta) {
          delta = min_to[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[row_of_col[j]] += delta;
          v[j] -= delta;
        } else {
          min_to[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of_col[j0] != 0);
    do {
      const int j1 = way[j0];
      row_of_col[j0] = row_of_col[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= n; ++j) {
    const int i = row_of_col[j] - 1;
    if (i < rows && j - 1 < cols && at(i, j - 1) < forbidden) out[static_cast<std::size_t>(i)] = j - 1;
  }
  return out;
}

double PeopleTrackingCounts::MotaPercent() const {
  if (true_people == 0) return kNaN;
  return 100.0 * (1.0 - static_cast<double>(misses + false_positives + identity_switches) / true_people);
}

PeopleFrameResult PeopleTrackingScorer::Add(const PeopleFrame& frame) {
  const int num_truth = static_cast<int>(frame.truth_ids.size());
  const int num_estimates = static_cast<int>(frame.track_ids.size());
  assert(frame.distance.rows() == num_truth && frame.distance.cols() == num_estimates);
  auto within_gate = [&](int i, int j) {
    const double d = frame.distance(i, j);
    return std::isfinite(d) && d <= 1.0;
  };
  PeopleFrameResult r;
  r.estimate_of_truth.assign(static_cast<std::size_t>(num_truth), -1);
  std::vector<bool> estimate_taken(static_cast<std::size_t>(num_estimates), false);
  // 1. Correspondences of the previous frame that still hold are kept. A track id that more
  // than one estimate carries (a detector without identities gives them all 0) names no single
  // correspondence: those go to the assignment.
  std::map<int, int> id_count;
  for (int id : frame.track_ids) ++id_count[id];
  for (int i = 0; i < num_truth; ++i) {
    const auto previous = previous_match_.find(frame.truth_ids[i]);
    if (previous == previous_match_.end() || id_count[previous->second] != 1) continue;
    for (int j = 0; j < num_estimates; ++j) {
      if (estimate_taken[j] || frame.track_ids[j] != previous->second || !within_gate(i, j)) continue;
      r.estimate_of_truth[i] = j;
      estimate_taken[j] = true;
      break;
    }
  }
  // 2. The rest by an optimal assignment.
  std::vector<int> free_truth, free_estimates;
  for (int i = 0; i < num_truth; ++i) {
    if (r.estimate_of_truth[i] < 0) free_truth.push_back(i);
  }
  for (int j = 0; j < num_estimates; ++j) {
    if (!estimate_taken[j]) free_estimates.push_back(j);
  }
  Eigen::MatrixXd cost(static_cast<Eigen::Index>(free_truth.size()), static_cast<Eigen::Index>(free_estimates.size()));
  for (std::size_t a = 0; a < free_truth.size(); ++a) {
    for (std::size_t b = 0; b < free_estimates.size(); ++b) {
      cost(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = frame.distance(free_truth[a], free_estimates[b]);
    }
  }
  const std::vector<int> assigned = OptimalAssignment(cost, 1.0);
  for (std::size_t a = 0; a < free_truth.size(); ++a) {
    if (assigned[a] >= 0) r.estimate_of_truth[free_truth[a]] = free_estimates[static_cast<std::size_t>(assigned[a])];
  }
  // 3. Count.
  previous_match_.clear();
  int matched = 0;
  for (int i = 0; i < num_truth; ++i) {
    const int j = r.estimate_of_truth[i];
    if (j < 0) {
      ++r.misses;
      continue;
    }
    ++matched;
    const int truth_id = frame.truth_ids[i], track_id = frame.track_ids[j];
    const auto last = last_track_of_truth_.find(truth_id);
    if (last != last_track_of_truth_.end() && last->second != track_id) ++r.identity_switches;
    last_track_of_truth_[truth_id] = track_id;
    previous_match_[truth_id] = track_id;
  }
  r.false_positives = num_estimates - matched;
  // IDF1's weights: each (truth, track) pair within the gate counts once per frame.
  std::map<std::pair<int, int>, bool> seen;
  for (int i = 0; i < num_truth; ++i) {
    for (int j = 0; j < num_estimates; ++j) {
      if (!within_gate(i, j)) continue;
      const std::pair<int, int> key(frame.truth_ids[i], frame.track_ids[j]);
      if (seen.emplace(key, true).second) ++pair_frames_[key];
    }
  }
  for (PeopleTrackingCounts* c : {&total_, &by_people_[num_truth]}) {
    ++c->frames;
    c->true_people += num_truth;
    c->estimated_people += num_estimates;
    c->matched += matched;
    c->misses += r.misses;
    c->false_positives += r.false_positives;
    c->identity_switches += r.identity_switches;
  }
  return r;
}

int PeopleTrackingScorer::IdTruePositives() const {
  if (pair_frames_.empty()) return 0;
  std::map<int, int> truth_index, track_index;
  for (const auto& [key, frames] : pair_frames_) {
    truth_index.emplace(key.first, static_cast<int>(truth_index.size()));
    track_index.emplace(key.second, static_cast<int>(track_index.size()));
  }
  // Maximise the frames matched: minimise their negation. Pairs never within the gate weigh
  // 0 and stay allowed: the most weight, not the most pairs, is what IDF1 asks for.
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(truth_index.size()),
                                               static_cast<Eigen::Index>(track_index.size()));
  for (const auto& [key, frames] : pair_frames_) cost(truth_index[key.first], track_index[key.second]) = -frames;
  const std::vector<int> assigned = OptimalAssignment(cost, 0.0);
  int idtp = 0;
  for (std::size_t i = 0; i < assigned.size(); ++i) {
    if (assigned[i] >= 0) idtp += static_cast<int>(-cost(static_cast<Eigen::Index>(i), assigned[i]));
  }
  return idtp;
}

double PeopleTrackingScorer::Idf1Percent() const {
  const int denominator = total_.true_people + total_.estimated_people;
  if (denominator == 0) return kNaN;
  return 100.0 * 2.0 * IdTruePositives() / denominator;
}

}  // namespace posebench::bench::metrics
