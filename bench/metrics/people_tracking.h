// Several people per frame: which estimated person is which true person, and how well an
// estimator keeps them apart over time. Papers 000 (one and two users) and 002 (bar scenes
// with up to four people) track several people at once; neither defines a multi-person figure,
// so posebench uses the standard ones:
//   - CLEAR MOT (Bernardin and Stiefelhagen, "Evaluating multiple object tracking performance:
//     the CLEAR MOT metrics", 2008). Per frame, a correspondence of the previous frame is kept
//     while both people are still there and within the gate; the rest are matched by an
//     optimal assignment (minimum total distance, each pair within the gate). A true person
//     left unmatched is a miss, an estimated one a false positive, and a true person matched
//     to a track id other than the one it was last matched to (in any earlier frame) an
//     identity switch. MOTA = 1 - (misses + false positives + switches) / true people, over the
//     frames, as a percentage (it can be negative). A track id that several estimates of one
//     frame share (a detector without identities) keeps no correspondence: the assignment
//     matches those afresh every frame.
//   - IDF1 (Ristani et al., "Performance measures and a data set for multi-target, multi-camera
//     tracking", 2016): true identities and track ids are matched once for the whole sequence
//     (an optimal assignment maximising the frames where the pair is within the gate); IDF1 =
//     2 IDTP / (true people + estimated people), over all frames.
// Distances are in units of the gate (a distance d within the gate has d <= 1), so that the
// scorer can mix people matched on the floor and in the image (bench/scoring.h); +inf (or any
// value above 1) forbids a pair.
#pragma once

#include <limits>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bench/metrics/stats.h"

namespace posebench::bench::metrics {

/// The minimum-cost assignment of rows to columns among pairs with cost <= max_cost: first as
/// many pairs as possible, then the least total cost (Kuhn-Munkres on the padded square
/// matrix, O(n^3)). Returns, per row, its column or -1. Deterministic (no hashing, no
/// randomness): equal input, equal answer on every machine. Non-finite costs are forbidden.
std::vector<int> OptimalAssignment(const Eigen::MatrixXd& cost, double max_cost);

/// One frame of a multi-person sequence.
struct PeopleFrame {
  std::vector<int> truth_ids;  ///< the true people present, each id unique in the frame
  std::vector<int> track_ids;  ///< the estimated people's track ids (may repeat: a bad tracker)
  /// distance(i, j) between truth i and estimate j, in units of the gate (<= 1 may match).
  Eigen::MatrixXd distance;
};

/// The matches of one frame and what they cost.
struct PeopleFrameResult {
  std::vector<int> estimate_of_truth;  ///< per truth, the matched estimate's index, or -1
  int misses = 0;
  int false_positives = 0;
  int identity_switches = 0;
};

/// Counts over a set of frames (the whole sequence, or those with k people in view).
struct PeopleTrackingCounts {
  int frames = 0;
  int true_people = 0;       ///< sum over frames of the people present
  int estimated_people = 0;  ///< sum over frames of the people estimated
  int matched = 0;
  int misses = 0;
  int false_positives = 0;
  int identity_switches = 0;
  /// 100 * (1 - (misses + false_positives + identity_switches) / true_people); NaN without
  /// true people.
  double MotaPercent() const;
};

/// CLEAR MOT over a sequence, fed frame by frame, and IDF1 at the end.
class PeopleTrackingScorer {
 public:
  /// Matches one frame (see the file comment) and counts it.
  PeopleFrameResult Add(const PeopleFrame& frame);

  const PeopleTrackingCounts& Total() const { return total_; }
  /// Counts of the frames with k true people present, by k (frames with none included).
  const std::map<int, PeopleTrackingCounts>& ByPeopleInView() const { return by_people_; }
  /// IDTP of the sequence-wide identity matching, and IDF1 in percent (NaN without people).
  int IdTruePositives() const;
  double Idf1Percent() const;

 private:
  PeopleTrackingCounts total_;
  std::map<int, PeopleTrackingCounts> by_people_;
  std::map<int, int> last_track_of_truth_;  ///< the track id each truth was last matched to
  std::map<int, int> previous_match_;       ///< truth id -> track id, in the previous frame
  /// Frames each (truth id, track id) pair was within the gate: the IDF1 matching's weights.
  std::map<std::pair<int, int>, int> pair_frames_;
};

}  // namespace posebench::bench::metrics
