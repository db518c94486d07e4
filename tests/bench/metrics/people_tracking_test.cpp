#include "bench/metrics/people_tracking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <gtest/gtest.h>

#include "algorithms/common/random.h"

namespace posebench::bench::metrics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Brute force over every partial matching: the most pairs within max_cost, then the least
// total cost. An independent check of the Kuhn-Munkres solver.
std::pair<int, double> BestByEnumeration(const Eigen::MatrixXd& cost, double max_cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  int best_pairs = -1;
  double best_cost = kInf;
  std::vector<int> assignment(static_cast<std::size_t>(rows), -1);
  std::vector<bool> used(static_cast<std::size_t>(cols), false);
  auto recurse = [&](auto&& self, int row, int pairs, double total) -> void {
    if (row == rows) {
      if (pairs > best_pairs || (pairs == best_pairs && total < best_cost - 1e-12)) {
        best_pairs = pairs;
        best_cost = total;
      }
      return;
    }
    self(self, row + 1, pairs, total);
    for (int j = 0; j < cols; ++j) {
      if (used[j] || !(std::isfinite(cost(row, j)) && cost(row, j) <= max_cost)) continue;
      used[j] = true;
      self(self, row + 1, pairs + 1, total + cost(row, j));
      used[j] = false;
    }
  };
  recurse(recurse, 0, 0, 0.0);
  return {best_pairs, best_cost};
}

TEST(OptimalAssignment, MatchesExhaustiveSearchOnRandomMatrices) {
  common::Random rng(7, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 1 + static_cast<int>(rng.NextU32() % 5), cols = 1 + static_cast<int>(rng.NextU32() % 5);
    Eigen::MatrixXd cost(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        const double u = rng.Uniform();
        cost(i, j) = u < 0.15 ? kInf : 2.0 * rng.Uniform();  // some above the gate of 1, some forbidden
      }
    }
    const std::vector<int> got = OptimalAssignment(cost, 1.0);
    ASSERT_EQ(got.size(), static_cast<std::size_t>(rows));
    int pairs = 0;
    double total = 0.0;
    std::vector<int> seen;
    for (int i = 0; i < rows; ++i) {
      if (got[i] < 0) continue;
      ASSERT_LT(got[i], cols);
      ASSERT_LE(cost(i, got[i]), 1.0) << "a pair outside the gate was matched";
      seen.push_back(got[i]);
      ++pairs;
      total += cost(i, got[i]);
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end()) << "a column used twice";
    const auto [best_pairs, best_cost] = BestByEnumeration(cost, 1.0);
    EXPECT_EQ(pairs, best_pairs) << "trial " << trial;
    EXPECT_NEAR(total, best_cost, 1e-9) << "trial " << trial;
  }
}

TEST(OptimalAssignment, PrefersTheGlobalOptimumToTheGreedyPair) {
  // Greedy would take (0, 0) at 0.1 and leave row 1 with 0.9: total 1.0. The optimum crosses:
  // (0, 1) + (1, 0) = 0.2 + 0.3.
  Eigen::MatrixXd cost(2, 2);
  cost << 0.1, 0.2,
          0.3, 0.9;
  EXPECT_EQ(OptimalAssignment(cost, 1.0), (std::vector<int>{1, 0}));
}

TEST(OptimalAssignment, EmptyAndAllForbidden) {
  EXPECT_TRUE(OptimalAssignment(Eigen::MatrixXd(0, 3), 1.0).empty());
  EXPECT_EQ(OptimalAssignment(Eigen::MatrixXd(2, 0), 1.0), (std::vector<int>{-1, -1}));
  EXPECT_EQ(OptimalAssignment(Eigen::MatrixXd::Constant(2, 2, 5.0), 1.0), (std::vector<int>{-1, -1}));
}

PeopleFrame Frame(std::vector<int> truth, std::vector<int> tracks, std::vector<std::vector<double>> d) {
  PeopleFrame f;
  f.truth_ids = std::move(truth);
  f.track_ids = std::move(tracks);
  f.distance = Eigen::MatrixXd(static_cast<Eigen::Index>(f.truth_ids.size()), static_cast<Eigen::Index>(f.track_ids.size()));
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d[i].size(); ++j) f.distance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = d[i][j];
  }
  return f;
}

// A hand-made sequence of two people, A (id 1) and B (id 2), worked out on paper:
//   frame 0: tracks 10 near A, 20 near B                      -> 2 matches
//   frame 1: the same                                         -> 2 matches
//   frame 2: A and B cross; 10 is now nearer B, 20 nearer A, but each is still within the
//            gate of its old partner: CLEAR MOT keeps the correspondences (no switch)
//   frame 3: the tracker swaps: 10 is out of A's gate, only near B; 20 only near A
//            -> A matched to 20, B to 10: 2 identity switches
//   frame 4: B hidden; tracks 20 (near A) and 30 (a false person near nobody)
//            -> A matched to 20 (its last track: no switch), 1 false positive
//   frame 5: A and B back; only track 40, near B        -> B to 40: a switch; A missed
TEST(PeopleTrackingScorer, HandMadeCrossingCountsSwitchesMissesAndFalsePositives) {
  PeopleTrackingScorer scorer;
  PeopleFrameResult r = scorer.Add(Frame({1, 2}, {10, 20}, {{0.1, 2.0}, {2.0, 0.2}}));
  EXPECT_EQ(r.estimate_of_truth, (std::vector<int>{0, 1}));
  r = scorer.Add(Frame({1, 2}, {10, 20}, {{0.1, 2.0}, {2.0, 0.1}}));
  EXPECT_EQ(r.identity_switches, 0);
  r = scorer.Add(Frame({1, 2}, {10, 20}, {{0.8, 0.3}, {0.2, 0.9}}));
  EXPECT_EQ(r.estimate_of_truth, (std::vector<int>{0, 1})) << "a correspondence that still holds is kept";
  EXPECT_EQ(r.identity_switches, 0);
  r = scorer.Add(Frame({1, 2}, {10, 20}, {{1.5, 0.2}, {0.3, 1.6}}));
  EXPECT_EQ(r.estimate_of_truth, (std::vector<int>{1, 0}));
  EXPECT_EQ(r.identity_switches, 2);
  r = scorer.Add(Frame({1}, {20, 30}, {{0.1, kInf}}));
  EXPECT_EQ(r.estimate_of_truth, (std::vector<int>{0}));
  EXPECT_EQ(r.identity_switches, 0);
  EXPECT_EQ(r.false_positives, 1);
  r = scorer.Add(Frame({1, 2}, {40}, {{3.0}, {0.5}}));
  EXPECT_EQ(r.estimate_of_truth, (std::vector<int>{-1, 0}));
  EXPECT_EQ(r.misses, 1);
  EXPECT_EQ(r.identity_switches, 1);

  const PeopleTrackingCounts& t = scorer.Total();
  EXPECT_EQ(t.frames, 6);
  EXPECT_EQ(t.true_people, 11);
  EXPECT_EQ(t.estimated_people, 11);
  EXPECT_EQ(t.matched, 10);
  EXPECT_EQ(t.misses, 1);
  EXPECT_EQ(t.false_positives, 1);
  EXPECT_EQ(t.identity_switches, 3);
  EXPECT_NEAR(t.MotaPercent(), 100.0 * (1.0 - 5.0 / 11.0), 1e-12);
  // By people in view: frames 0-3 and 5 have two, frame 4 one.
  ASSERT_EQ(scorer.ByPeopleInView().size(), 2u);
  EXPECT_EQ(scorer.ByPeopleInView().at(2).frames, 5);
  EXPECT_EQ(scorer.ByPeopleInView().at(2).identity_switches, 3);
  EXPECT_EQ(scorer.ByPeopleInView().at(1).false_positives, 1);
  // IDF1: within-gate frames per pair: (1,10): frames 0,1,2 = 3; (1,20): 2,3,4 = 3;
  // (2,20): 0,1,2 = 3; (2,10): 2,3 = 2; (2,40): 5 = 1. The best identity matching is
  // 1-10 + 2-20: IDTP = 6 (1-20 + 2-10 gives 5, anything with 40 at most 4).
  EXPECT_EQ(scorer.IdTruePositives(), 6);
  EXPECT_NEAR(scorer.Idf1Percent(), 100.0 * 2 * 6 / 22.0, 1e-12);
}

TEST(PeopleTrackingScorer, PerfectTrackingIsHundredPercent) {
  PeopleTrackingScorer scorer;
  for (int f = 0; f < 10; ++f) scorer.Add(Frame({1, 2, 3, 4}, {7, 8, 9, 5}, {{0, 9, 9, 9}, {9, 0, 9, 9}, {9, 9, 0, 9}, {9, 9, 9, 0}}));
  EXPECT_DOUBLE_EQ(scorer.Total().MotaPercent(), 100.0);
  EXPECT_DOUBLE_EQ(scorer.Idf1Percent(), 100.0);
  EXPECT_EQ(scorer.Total().identity_switches, 0);
}

TEST(PeopleTrackingScorer, IdentityMatchingWeighsFramesNotPairs) {
  // Truth 1 is with track 10 for 9 frames and once near 11; truth 2 once near 10. Matching the
  // most pairs (1-11, 2-10) would give 2; the most frames (1-10) gives 9.
  PeopleTrackingScorer scorer;
  for (int f = 0; f < 8; ++f) scorer.Add(Frame({1}, {10}, {{0.1}}));
  scorer.Add(Frame({1, 2}, {10, 11}, {{0.1, 0.5}, {0.4, kInf}}));
  EXPECT_EQ(scorer.IdTruePositives(), 9);
}

// A detector without identities (every track id 0): nothing is kept from the previous frame,
// so people crossing are matched by distance, not to whichever id-0 estimate comes first.
TEST(PeopleTrackingScorer, SharedTrackIdsAreMatchedAfreshEachFrame) {
  PeopleTrackingScorer scorer;
  scorer.Add(Frame({1, 2}, {0, 0}, {{0.1, 2.0}, {2.0, 0.1}}));
  // Estimate 0 is now near 2 and within 1's gate too; estimate 1 is near 1 only. Keeping
  // "1 -> first id-0 estimate within the gate" would take estimate 0 for 1 and leave 2 out.
  const PeopleFrameResult r = scorer.Add(Frame({1, 2}, {0, 0}, {{0.9, 0.1}, {0.2, 3.0}}));
  EXPECT_EQ(r.estimate_of_truth, (std::vector<int>{1, 0}));
  EXPECT_EQ(r.misses, 0);
  EXPECT_EQ(r.false_positives, 0);
}

TEST(PeopleTrackingScorer, NoPeopleGivesNaN) {
  PeopleTrackingScorer scorer;
  scorer.Add(Frame({}, {}, {}));
  EXPECT_TRUE(std::isnan(scorer.Total().MotaPercent()));
  EXPECT_TRUE(std::isnan(scorer.Idf1Percent()));
}

}  // namespace
}  // namespace posebench::bench::metrics
