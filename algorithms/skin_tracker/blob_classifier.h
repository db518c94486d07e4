// Paper 002's incremental hand / face classifier (section II-C, after Baltzakis et al.): for
// every blob track a belief over {face, left hand, right hand} (the person's own left), kept
// and improved frame by frame from "the previous belief state and the likelihood of the
// currently observed feature set". The features are those the paper names: the blob's shape
// (the elongation of its ellipse), its orientation (the major axis' tilt from the image
// vertical), its motion (speed in blob diameters per second relative to the other blobs of
// its body, from the tracks' Kalman velocities) and its location relative to other blobs (a
// face is the highest skin blob of its body, so a blob well below a more face-like one within
// reach is likely a hand; a hand lies on the side of its face that the person's own side is on, which for a
// person facing the camera is the image's other side).
//
// Each feature's likelihood under each class is a fixed density (the parameters below, each
// with its reason); a frame's likelihoods are tempered (likelihood_weight) so that one odd
// frame, a hand held still before the face, cannot flip a belief built over many, and the
// belief is mixed with a floor so that it can still change when the evidence does.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "algorithms/common/estimate.h"
#include "algorithms/skin_tracker/blob_tracker.h"
#include <opencv2/core.hpp>

#include "algorithms/common/option_fields.h"

namespace posebench::skin_tracker {

using Belief = std::array<double, common::kNumBlobClasses>;  ///< face, left hand, right hand

struct BlobClassifierOptions {
  /// Exponent on a frame's likelihoods (0..1]: 0.3 needs several consistent frames to turn a
  /// belief around.
  double likelihood_weight = 0.3;
  /// Each frame the belief is mixed with the uniform one at this weight, so no class becomes
  /// impossible.
  double belief_floor = 0.01;
  /// Face elongation (sqrt of the ellipse's axis ratio): a head with its neck, about 1.35.
  double face_elongation = 1.35;
  double face_elongation_sigma = 0.3;
  /// Face tilt from vertical, degrees (a head is upright within about 15 deg).
  double face_tilt_sigma_deg = 15.0;
  /// Mean speed relative to the other blobs within reach (its body), blob diameters per second:
  /// faces move little, hands a lot when they move (they rest half the time, as still as a
  /// face).
  double face_mean_speed = 0.4;
  double hand_mean_speed = 1.5;
  /// Probability that no other skin blob at least as face-like lies above the blob within
  /// reach: nearly always for a face; for a hand only when it is raised over the head or its
  /// person's face is unseen.
  double face_top_probability = 0.99;
  double hand_top_probability = 0.3;
  /// "Above" means higher by at least this many diameters of the higher blob: a hand hangs or
  /// gestures more than a face (with neck) height below its face, while the face of someone
  /// beside, taller or further back, is less than that higher.
  double above_gap_diameters = 1.2;
  /// Horizontal reach of "above", in diameters of the higher blob: a hand lies within about
  /// two and a half face (with neck) widths of its own face.
  double reach_diameters = 2.5;
  /// Left / right: a hand's horizontal offset from its face, in face diameters, at which the
  /// side likelihood is 73 % (a logistic of offset / side_scale).
  double side_scale_diameters = 0.5;
  /// How far a hand may be from its face, in face diameters (an arm is about 3.5 face heights).
  double hand_face_max_diameters = 6.0;
  /// Location against the foreground silhouette (when Update is given the foreground mask): a
  /// face is the top of its person's silhouette, with only hair above it, while a hand before
  /// the body or hanging beside it has the torso, the arm or the head above it. A blob is
  /// "under the silhouette" when, over the middle half of its columns, the median run of
  /// foreground straight above its top is longer than this many times the silhouette's width
  /// on the row above its top: hair is less than half a head's width high, a torso and head
  /// above a hand before the chest are more than the torso is wide, an arm above a hanging
  /// hand many times the arm's width. (Widths, not the blob's diameters: a face seen in
  /// profile is a small blob under the same hair.) Gaps of 2 px in the silhouette are bridged.
  double under_silhouette_widths = 0.8;
  /// Probability of being under the silhouette: a face only behind someone taller or under a
  /// hand or a bottle held above it; a hand unless it is raised above the head.
  double face_under_probability = 0.1;
  double hand_under_probability = 0.8;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// Not thread-safe. Beliefs are keyed by track id.
class BlobClassifier {
 public:
  explicit BlobClassifier(const BlobClassifierOptions& options = {});
  void Reset();
  /// One frame: updates the belief of every seen track and forgets ended tracks. foreground:
  /// the frame's foreground mask (CV_8U, nonzero = foreground; the tracks' pixel frame), for
  /// the silhouette feature; empty leaves that feature out.
  void Update(const std::vector<BlobTrack>& tracks, const cv::Mat& foreground = cv::Mat());
  /// The belief of a track (uniform for an unknown id).
  Belief BeliefOf(int track_id) const;
  common::BlobClass ClassOf(int track_id) const;
  /// The index (into tracks) of the face track a hand track belongs to, or -1: of the tracks
  /// classified as faces within hand_face_max_diameters (as of the last Update), the nearest
  /// in that face's diameters, a drop below it counting 1 / 1.6 of a reach to the side.
  int FaceOf(const std::vector<BlobTrack>& tracks, std::size_t hand_index) const;

 private:
  BlobClassifierOptions options_;
  std::map<int, Belief> beliefs_;  ///< ordered: iteration is deterministic
};


}  // namespace posebench::skin_tracker
