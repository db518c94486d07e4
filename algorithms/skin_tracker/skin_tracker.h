// Paper 002's hand and face tracker (section II-A to II-D; paper 000, section 2.1): foreground
// from a background model (background_model.h), Bayesian skin probability with online
// adaptation (skin_colour.h), hysteresis and connected components into blobs, Kalman tracks
// with propagated pixel hypotheses (blob_tracker.h) and the incremental face / left hand /
// right hand classifier (blob_classifier.h); and the objects of the bar's colour classes
// (colour_classes.h, section II-B), each class tracked "in the same manner as with skin colour
// classes": hysteresis, components and Kalman tracks of its own, reported as kObject blobs.
//
// Two ways in: SkinTracker is the library, one camera's colour stream at a time, for another
// estimator to call (paper 000's torso_rgbd takes its faces from it); SkinTrackerEstimator is
// the registry entry, which runs one SkinTracker per colour camera and reports the blobs and,
// per face, a person.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/common/estimator.h"
#include "algorithms/skin_tracker/background_model.h"
#include "algorithms/skin_tracker/blob_classifier.h"
#include "algorithms/skin_tracker/blob_tracker.h"
#include "algorithms/skin_tracker/colour_classes.h"
#include "algorithms/skin_tracker/skin_colour.h"

namespace posebench::skin_tracker {

/// The object classes' blob detection: the skin's, without the opening, which would eat the
/// thin necks and labels' edges of bottles that no patterned shirt draws.
inline BlobDetectionOptions ObjectDetectionDefaults() {
  BlobDetectionOptions o;
  o.open_radius_px = 0;
  return o;
}

/// Set by name as skin_tracker.NAME (`posebench run --set`, a suite's options).
struct Options {
  BackgroundModelOptions background;
  SkinColourOptions colour;
  BlobDetectionOptions detection;
  BlobTrackerOptions tracking;
  BlobClassifierOptions classifier;
  /// Track the objects of the bar's colour classes (colour_classes.h) beside the skin blobs.
  bool track_objects = true;
  ColourClassOptions objects;
  /// Hysteresis on an object class's posterior P(c_k | x) and the smallest object blob: the
  /// skin's thresholds, as the paper tracks object classes "in the same manner".
  BlobDetectionOptions object_detection = ObjectDetectionDefaults();
  BlobTrackerOptions object_tracking;
  /// P(skin | c) at which a pixel stays skin before the object classes compete for it: the
  /// skin's high threshold. At the low one, once the online model had learnt a dark face, a
  /// dark-skinned customer's amber bottle was kept as skin and lost (bartender_1: its worst
  /// bottle 99.8 -> 90.4 % of frames).
  double skin_first_probability = 0.5;
  /// A face track's pixels teach the online skin model (eq. 3's P_h) once its face belief is
  /// at least this ("tracks classified as facial tracks with high confidence").
  double confident_face_belief = 0.9;
  /// Frames a track must have been seen before it is reported (one-frame noise is not a blob).
  int min_frames_reported = 2;
  /// A hand blob longer than this (elongation) is a hand with its bare forearm: its reported
  /// centre is the centroid of its far end (see HandCentre), not of the whole blob.
  double forearm_elongation = 1.8;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// One reported blob of a frame.
struct ClassifiedBlob {
  /// Unique within the tracker over the sequence: skin tracks count from 1, class k's object
  /// tracks from (k + 1) * kObjectTrackIdStride.
  int track_id = 0;
  common::BlobClass blob_class = common::BlobClass::kFace;
  Belief belief{};
  /// Where the blob is: a face's or compact hand's track centre; a hand with a bare forearm,
  /// the centroid of its end away from the face. Pixels.
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  /// The ellipse of the track's pixels this frame: mean and covariance, pixels.
  Eigen::Vector2d mean_px = Eigen::Vector2d::Zero();
  Eigen::Matrix2d shape_cov_px2 = Eigen::Matrix2d::Identity();
  /// Hands: the track id of the face it belongs to, or 0 for none. Faces and objects: 0.
  int face_track_id = 0;
  /// Objects (blob_class kObject): the colour class (ColourClassModel's index); else -1.
  int colour_class = -1;
  bool merged = false;  ///< shares its connected component with another track this frame
  int area_px = 0;
};

/// Where class k's object track ids start: (k + 1) * kObjectTrackIdStride, above any skin
/// track id a sequence reaches (a new track a frame for 30 hours at 30 frames/s).
inline constexpr int kObjectTrackIdStride = 1 << 22;

/// What the tracker found in a frame.
struct SkinFrame {
  /// Reported tracks: the skin tracks in the order they were started, then each object
  /// class's.
  std::vector<ClassifiedBlob> blobs;
  int foreground_px = 0;
  int skin_px = 0;  ///< foreground pixels of P(skin) >= the detection's low threshold
};

/// One camera's tracker (the library). Not thread-safe.
class SkinTracker {
 public:
  explicit SkinTracker(const Options& options);
  /// A new sequence: learns the background from the camera's empty-scene frames (colour
  /// images, CV_8UC3; none: the first frame becomes the background) and forgets every track
  /// and all online evidence.
  void Reset(const std::vector<cv::Mat>& empty_frames);
  /// One colour frame (CV_8UC3 BGR) at time_s (seconds, increasing).
  const SkinFrame& Process(double time_s, const cv::Mat& bgr);

  /// The last frame's intermediate images, valid until the next Process: foreground mask
  /// (CV_8U, 255) and skin probability (CV_8U, P * 255).
  const cv::Mat& foreground() const { return foreground_; }
  const cv::Mat& skin_probability() const { return probability_; }
  const std::vector<BlobTrack>& tracks() const { return tracker_.tracks(); }
  const SkinColourModel& colour_model() const { return colour_; }

 private:
  Options options_;
  BackgroundModel background_;
  SkinColourModel colour_;
  BlobTracker tracker_;
  BlobClassifier classifier_;
  ColourClassModel object_colours_;
  std::vector<BlobTracker> object_trackers_;  ///< one per object class (track_objects)
  ClassPosteriorImages object_posteriors_;
  cv::Mat object_probability_;  ///< one class's posterior as 8-bit, for DetectBlobs
  cv::Mat skin_first_;          ///< 255 where P(skin) reaches the low threshold: skin's pixels
  SkinBlobs object_blobs_;
  SkinBlobs blobs_;
  SkinFrame frame_;
  cv::Mat foreground_, probability_, bins_;
  ColourTable foreground_counts_{}, face_counts_{};
};

/// Each camera's empty-scene colour images (CV_8UC3), by camera index: what SkinTracker::Reset
/// takes. Shallow copies of background's images, valid as long as they are.
std::vector<std::vector<cv::Mat>> EmptyColourFrames(const common::Background& background);

/// Where a hand is in its blob (pixels): the centroid of the pixels beyond one standard
/// deviation along the blob's major axis, on the end farther from `chest_px` (or the lower end
/// without one). A hand with its bare forearm is a rod, and the hand is its end away from the
/// body: below a hanging arm's elbow, above a raised one's, at the face when it touches it.
Eigen::Vector2d HandCentre(const BlobTrack& track, const Eigen::Vector2d* chest_px);
/// Where a face's chest is in the image: kChestBelowFaceDiameters face diameters below the
/// face's centre (about 0.4 m, between the shoulders and the elbows of a hanging arm).
Eigen::Vector2d ChestBelow(const BlobTrack& face);
inline constexpr double kChestBelowFaceDiameters = 2.0;

class SkinTrackerEstimator final : public common::DescribedEstimator<SkinTrackerEstimator, Options> {
 public:
  static constexpr common::EstimatorDescriptor kDescriptor{
      .name = "skin_tracker",
      .description = "paper 002: skin-colour blobs (Bayesian skin model with online adaptation, Kalman "
                     "tracks with pixel hypotheses), classified face / left hand / right hand; bottles "
                     "by colour classes",
      .paper = "002",
      .needs = common::Input::kRgb | common::Input::kEmptyScene,
      .gives = common::OutputSet(common::Output::kBlobs),
  };

  explicit SkinTrackerEstimator(const Options& options);
  void Reset(const common::Background& background) override;
  common::Estimate Process(const common::Observation& observation) override;

 private:
  std::vector<SkinTracker> trackers_;  ///< one per camera, by index
  std::vector<std::vector<cv::Mat>> empty_frames_;
};

}  // namespace posebench::skin_tracker
