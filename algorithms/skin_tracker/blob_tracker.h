// Skin blobs and their tracks (paper 002, section II-A; paper 000, section 2.1; after Argyros
// and Lourakis, ECCV 2004, with the propagated pixel hypotheses of Baltzakis et al., ICVS 2008).
//
// Detection: a skin-probability image (CV_8U, 255 = certain) is thresholded with hysteresis:
// connected components (8-connected) of the pixels above low_threshold (closed by a disc of
// close_radius_px, then opened by one of open_radius_px) that hold at least one pixel above
// high_threshold, and at least min_blob_area_px pixels, are the frame's blobs.
//
// Tracking: each track keeps the position and speed of its blob's centre in a discrete-time
// constant-velocity Kalman filter and, for its shape, a set of pixel hypotheses (offsets from
// the centre) sampled from the pixels it was given last. Each frame the hypotheses are carried
// to the predicted centre; their kernel density (a Gaussian whose width grows with the
// filter's position uncertainty) says how strongly each image cell belongs to the track, and
// every blob pixel goes to the track whose density there is highest, provided it reaches a
// fraction of that track's peak. So a hand passing in front of the face keeps its own pixels
// through the merge: the blob is one, the tracks stay two, and each carries its shape through it
// unchanged. A blob's owners are the tracks it is
// the main blob of (where they own most) and those that own most of it (a piece of their object
// broken off); its pixels that reach no owner go to the nearest owner; a blob no track reaches goes to a
// track that has no pixels this frame if the blob lies within its predicted ellipse (or to a
// seen track deep inside whose ellipse it lies: a piece come loose), or else starts a new track. Two tracks that share a blob and move together for merge_after_s are
// one object that broke in two: the younger is absorbed. A track without pixels coasts on its prediction for up to
// max_coast_s, then ends.
//
// Coordinates are pixels (OpenCV: x right, y down, (0, 0) the centre of the top-left pixel);
// times seconds, from the caller (Track's time_s), so tests are exact.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/common/option_fields.h"

namespace posebench::skin_tracker {

struct BlobDetectionOptions {
  /// Hysteresis: a blob needs a pixel of at least high_threshold (P(s | c) for skin, P(c_k | x)
  /// for an object class) and grows over the connected pixels of at least low_threshold.
  /// Argyros and Lourakis' 0.5 and 0.15.
  double high_threshold = 0.5;
  double low_threshold = 0.15;
  /// Smaller components are noise: a hand at 4 m from a Kinect is about 12 x 12 pixels.
  int min_blob_area_px = 60;
  /// Radius of a morphological closing of the low-threshold mask before the components: joins
  /// the pieces of a blob that noise or a shadowed fold broke apart. 0 = none.
  int close_radius_px = 2;
  /// Radius of a morphological opening of the low-threshold mask, before the closing: removes
  /// lines and specks this thin (the blended edges of a patterned shirt's colours, which pass
  /// for skin and, closed, would join into a mesh). 0 = none.
  int open_radius_px = 1;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// The frame's blobs, their pixels grouped by blob (raster order within a blob).
struct SkinBlobs {
  struct Blob {
    int area_px = 0;
    cv::Rect box;
    Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();
    int first = 0;  ///< its pixels are pixels[first, first + area_px)
  };
  std::vector<Blob> blobs;
  std::vector<cv::Point> pixels;
  /// CV_32S, the blob index + 1 of every pixel, 0 elsewhere.
  cv::Mat labels;
};

/// Hysteresis thresholding and connected components of `probability` (CV_8U, P * 255) into
/// `out` (buffers reused).
void DetectBlobs(const cv::Mat& probability, const BlobDetectionOptions& options, SkinBlobs* out);

struct BlobTrackerOptions {
  /// Pixel hypotheses each track carries (its shape).
  int hypotheses_per_track = 160;
  /// Cell of the density grid, pixels: the association's resolution.
  int cell_px = 4;
  /// Width of the density kernel with no motion uncertainty, pixels.
  double kernel_sigma_px = 3.0;
  /// The widest kernel, whatever the uncertainty, pixels: a third of an arm's reach at 1.5 m
  /// (wide enough to catch a hand a frame late, narrow enough not to claim the image).
  double max_kernel_sigma_px = 40.0;
  /// A cell belongs to a track at densities of at least this fraction of the track's peak.
  double support_fraction = 0.04;
  /// Kalman process noise: the standard deviation of the blob's acceleration, pixels / s^2
  /// (a hand waving at 1.5 m accelerates by about 1500 px / s^2).
  double acceleration_sigma_px_s2 = 1500.0;
  /// Kalman measurement noise of a blob's centroid, pixels.
  double measurement_sigma_px = 3.0;
  /// Speed uncertainty of a new track, pixels / s.
  double initial_speed_sigma_px_s = 150.0;
  /// Fewest pixels that start a track: a hand at 4 m from a Kinect is about 250.
  int min_new_track_px = 120;
  /// Fewest pixels for a track to count as seen in a frame (fewer: it coasts).
  int min_support_px = 30;
  /// How long a track without pixels is kept on its prediction, seconds.
  double max_coast_s = 0.6;
  /// A blob no track's density reaches goes, whole, to a track that has no pixels this frame
  /// when the blob's centre lies within this many standard deviations of the track's
  /// predicted ellipse (its shape widened by its position uncertainty); only otherwise does it
  /// start a track. Keeps the identity of a hand that moved faster than predicted.
  double reacquire_gate_sigma = 3.0;
  /// A blob no track's density reaches whose centre lies within this many standard deviations
  /// of a seen track's ellipse is a piece of that object that came loose, and joins it.
  double attach_gate_sigma = 1.5;
  /// Two tracks that share a blob and move together (relative speed below
  /// merge_max_relative_speed blob diameters per second) for merge_after_s are one object
  /// that had broken in two (a forearm in two pieces for a frame): MergeTogether absorbs the
  /// younger, unless its caller says the pair is two objects (a hand held before a face).
  double merge_after_s = 1.0;
  double merge_max_relative_speed = 0.5;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// One tracked blob.
struct BlobTrack {
  int id = 0;
  /// Kalman state: centre x, y (px) and velocity (px / s), and its covariance.
  Eigen::Vector4d state = Eigen::Vector4d::Zero();
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();
  /// Pixel hypotheses: offsets from the centre, pixels.
  std::vector<Eigen::Vector2f> hypotheses_px;
  /// This frame's pixels (raster order); empty while coasting.
  std::vector<cv::Point> pixels;
  /// Moments of this frame's pixels: mean and covariance (px, px^2); the last seen ones while
  /// coasting, and the covariance of the last frame it was alone while it shares a blob (its
  /// hypotheses too keep their shape through a merge).
  Eigen::Vector2d mean_px = Eigen::Vector2d::Zero();
  Eigen::Matrix2d shape_cov_px2 = Eigen::Matrix2d::Identity();
  int blob = -1;          ///< index into this frame's SkinBlobs::blobs; -1 while coasting
  bool shares_blob = false;  ///< another track owns pixels of the same blob (a merge)
  int frames_seen = 0;    ///< frames with pixels, in all
  /// The track it has shared its main blob with, moving together, since merge_since_s (0:
  /// none).
  int merge_partner_id = 0;
  double merge_since_s = 0.0;
  double last_seen_s = 0.0;
  bool Seen() const { return !pixels.empty(); }
  Eigen::Vector2d Centre() const { return state.head<2>(); }
  Eigen::Vector2d Velocity() const { return state.tail<2>(); }
};

/// Not thread-safe. One per camera.
class BlobTracker {
 public:
  /// Track ids count from first_id (> 0): several trackers of one image keep their ids apart.
  explicit BlobTracker(const BlobTrackerOptions& options = {}, int first_id = 1);
  void Reset();
  /// One frame's blobs at time_s (seconds, increasing).
  void Track(double time_s, const SkinBlobs& blobs);
  /// After Track: merges the pairs of tracks that have shared a blob and moved together for
  /// merge_after_s (the younger is absorbed by the older), except those keep_apart(a, b) says
  /// are two objects. Call once per frame.
  void MergeTogether(double time_s, const std::function<bool(const BlobTrack&, const BlobTrack&)>& keep_apart = {});
  /// Live tracks (seen this frame or coasting), in the order they were started.
  const std::vector<BlobTrack>& tracks() const { return tracks_; }

 private:
  void Predict(double dt_s);
  void BuildSupport(const SkinBlobs& blobs);
  void UpdateTrack(BlobTrack* track, double time_s);
  BlobTrack NewTrack(const std::vector<cv::Point>& pixels, int blob, double time_s);

  BlobTrackerOptions options_;
  std::vector<BlobTrack> tracks_;
  int first_id_ = 1;
  int next_id_ = 1;
  double last_time_s_ = 0.0;
  bool started_ = false;
  // Per frame, reused: the best density and its track per cell.
  cv::Mat best_density_;  ///< CV_32F
  cv::Mat owner_;         ///< CV_16S, track index or -1
  cv::Mat splat_;         ///< CV_32F scratch
};

/// A blob's diameter, pixels: that of the disc of its area (at least 1); while it coasts, that of
/// its last shape's ellipse.
double Diameter(const BlobTrack& track);
/// A blob's elongation: the square root of its shape ellipse's axis ratio (1 = round).
double Elongation(const BlobTrack& track);

/// Mean and covariance of pixel positions (px, px^2); covariance floored at 1/12 px^2 per axis
/// (a pixel's own extent).
void PixelMoments(const std::vector<cv::Point>& pixels, Eigen::Vector2d* mean, Eigen::Matrix2d* cov);

}  // namespace posebench::skin_tracker
