// Skin-blob detection, classification and tracking, for paper 002 (Visual human-robot
// communication in social settings), section II (hand and face tracking: blobs "classified
// into face and hands", "left and right hands are also classified separately") and section III
// ("The proposed approach has been successful in classifying up to twelve observed tracks and it
// also managed to maintain its belief over the whole sequence"). The paper reports these only
// qualitatively (Figures 4-5), so the figures here are posebench's, in the usual
// multi-object-tracking form (CLEAR MOT, Bernardin and Stiefelhagen 2008):
//   - Matching per frame: an estimated blob can match a true blob of the same camera when its
//     centre lies in the true blob's box (inclusive). Every camera the estimator was given is
//     scored, so naming a camera that shows nobody hides no missed blob. The skin tracker reports blob centres (ellipse centres), not
//     boxes, so centre-in-box is used rather than IoU. First, as CLEAR MOT's first step, a true
//     blob keeps the track it was last matched to while that track's centre is still in its
//     box (posebench takes the last match, not only the previous frame's, so a blob missed for
//     a frame does not lose its track to a neighbour); without it, two tracks inside one box
//     (a hand passing over the face) would trade the box every frame and count a switch each
//     time. Then the remaining candidate pairs are taken greedily by
//     increasing squared distance from the estimated centre to the box centre, ties by true
//     blob index then estimated blob index; each blob is matched at most once. Deterministic.
//   - Detection rate (recall) = matched / true blobs over all frames; a frame without an
//     estimate (nullopt) leaves all its true blobs missed, so it counts against the rate.
//   - Precision = matched / estimated blobs.
//   - Classification accuracy = matched pairs whose classes agree / matched pairs.
//   - Identity switch: a true blob matched to a track id different from the track id it was
//     last matched to (in any earlier frame; unmatched frames in between do not reset it).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/estimate.h"
#include "bench/metrics/stats.h"

namespace posebench::bench::metrics {

// One blob vocabulary: the estimators' (algorithms/common/estimate.h).
using common::BlobClass;
using common::kNumBlobClasses;

/// A ground-truth blob in the image: a person's face or hand, or (kObject) the visible pixels
/// of an object, pixels.
struct TrueBlob {
  int id = 0;  ///< stable over the sequence (e.g. person * 3 + class); unique within a frame
  BlobClass blob_class = BlobClass::kFace;
  Eigen::Vector2d box_min_px = Eigen::Vector2d::Zero();  ///< (x, y) of the box's corners
  Eigen::Vector2d box_max_px = Eigen::Vector2d::Zero();
  int camera = 0;  ///< index of the image it is in
  /// kObject: the object's id (its views in several cameras share it; ObjectTracking's
  /// per-object rates are over it). Unused for skin blobs.
  int object_id = 0;
};

/// A blob an estimator reports: its track id, the class it believes, and its centre.
struct EstimatedBlob {
  int track_id = 0;
  BlobClass blob_class = BlobClass::kFace;
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  int camera = 0;  ///< index of the image its centre is in
};

struct BlobMatch {
  int truth_index;
  int estimate_index;
};

/// One frame's matching (see the file comment), in the order the pairs were taken.
/// last_track_of_true_id: the track each true id was last matched to (CLEAR MOT's kept
/// correspondences); nullptr or empty for none.
std::vector<BlobMatch> MatchBlobs(const std::vector<TrueBlob>& truth,
                                  const std::vector<EstimatedBlob>& estimated,
                                  const std::map<int, int>* last_track_of_true_id = nullptr);

/// MatchBlobs over a sequence, frame by frame in order, keeping each true id's last track
/// (what the identity switches and the kept correspondences are judged by).
class SequenceBlobMatcher {
 public:
  /// The next frame's matching; a frame without an estimate passes an empty list.
  std::vector<BlobMatch> Next(const std::vector<TrueBlob>& truth,
                              const std::vector<EstimatedBlob>& estimated);
  /// Identity switches so far: a true id matched to a track other than its last.
  int identity_switches() const { return identity_switches_; }

 private:
  std::map<int, int> last_track_of_true_id_;  // ordered: no unordered iteration anywhere
  int identity_switches_ = 0;
};

struct BlobTrackingSummary {
  int frames_total = 0;
  int frames_with_estimate = 0;
  int true_blobs = 0;       ///< over all frames
  int estimated_blobs = 0;  ///< over all frames with an estimate
  int matched = 0;
  int missed = 0;           ///< true_blobs - matched
  int false_positives = 0;  ///< estimated_blobs - matched
  double detection_rate_percent = kNaN;  ///< 100 * matched / true_blobs
  double precision_percent = kNaN;       ///< 100 * matched / estimated_blobs
  int correctly_classified = 0;
  double classification_accuracy_percent = kNaN;  ///< 100 * correctly_classified / matched
  /// confusion[true class][estimated class] over matched pairs.
  std::array<std::array<int, kNumBlobClasses>, kNumBlobClasses> confusion{};
  /// Per true class: true blobs, matched, and the detection rate.
  std::array<int, kNumBlobClasses> true_blobs_per_class{};
  std::array<int, kNumBlobClasses> matched_per_class{};
  std::array<double, kNumBlobClasses> detection_rate_per_class_percent{kNaN, kNaN, kNaN};
  int identity_switches = 0;
  /// Matched true blobs per frame (0 in a frame without an estimate).
  std::vector<int> matched_per_frame;
};

/// Blob detection, classification and identity figures over a sequence (see the file
/// comment). estimated[f] is nullopt when the estimator gave nothing in frame f (an empty list
/// is a valid answer: no blobs). Sizes must match; true ids must be unique within a frame.
BlobTrackingSummary BlobTracking(
    const std::vector<std::optional<std::vector<EstimatedBlob>>>& estimated,
    const std::vector<std::vector<TrueBlob>>& truth);

/// Paper 002's object tracking (section II-B: coloured bottles tracked by colour classes, in
/// Fig. 5 only qualitatively; the issue asks "bottles tracked in at least 95 % of the frames
/// where they are visible"), matched as the skin blobs are (MatchBlobs through a
/// SequenceBlobMatcher of its own: centre in the box of the object's visible pixels, kept
/// correspondences first). truth[f] holds one kObject TrueBlob per object visible in a camera
/// (ids unique within the frame, object_id the object's); estimated[f] the estimator's kObject
/// blobs, nullopt for a frame without an estimate (its true views are missed). Colour classes
/// are not compared: the truth knows bottles, not the estimator's classes; identity is the
/// track id.
struct ObjectTrackingSummary {
  int true_views = 0;       ///< visible object views over all frames and cameras
  int estimated_blobs = 0;  ///< estimated object blobs over all frames with an estimate
  int matched = 0;
  double detection_rate_percent = kNaN;  ///< 100 * matched / true_views
  double precision_percent = kNaN;       ///< 100 * matched / estimated_blobs
  /// Per object id: visible views, matched views and their rate (%), ids ascending.
  struct PerObject {
    int object_id = 0;
    int views = 0;
    int matched = 0;
    double detection_rate_percent = kNaN;
  };
  std::vector<PerObject> per_object;
  /// The least-tracked object's rate (the 95 % is per bottle) and its id; NaN / 0
  /// without any visible object.
  double worst_detection_rate_percent = kNaN;
  int worst_object_id = 0;
  int identity_switches = 0;  ///< an object view matched to a track other than its last
};
ObjectTrackingSummary ObjectTracking(
    const std::vector<std::optional<std::vector<EstimatedBlob>>>& estimated,
    const std::vector<std::vector<TrueBlob>>& truth);

}  // namespace posebench::bench::metrics
