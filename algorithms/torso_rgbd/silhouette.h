// Paper 000, section 2.1: a user's silhouette from the depth image, seeded at their face; and
// section 2.2's curvature analysis of it, on a cubic spline fitted to the outline.
//
// Images are OpenCV's (x right, y down, pixel (0, 0) the centre of the top-left pixel); depth is
// the camera's z in metres, 0 where it has no measurement. The extractor owns its buffers and
// reuses them from user to user and frame to frame.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/common/option_fields.h"

namespace posebench::torso_rgbd {

struct SilhouetteOptions {
  /// Depth thresholding: pixels within this of the face's depth may belong to the user (a
  /// hand stretched towards the camera, a torso bent away). Metres.
  double depth_band_m = 0.9;
  /// Connected components: 4-neighbours join when their depths differ by at most
  /// max_depth_step_m + depth_step_per_m2 * z^2 (the Kinect's depth quantisation grows with
  /// the square of the distance; a person and the wall behind differ by far more). Metres,
  /// metres per square metre.
  double max_depth_step_m = 0.04;
  double depth_step_per_m2 = 0.006;
  /// Spline: a closed uniform cubic B-spline is fitted by least squares to the outline with its
  /// knots this many face widths apart (at least min_knot_spacing_px): the paper's "cubic
  /// spline fitting to secure piecewise continuity", at a scale that follows the user's size,
  /// so that curvatures measured on it are scale invariant.
  double knot_spacing_face_widths = 0.3;
  double min_knot_spacing_px = 3.0;
  /// Fewest pixels for a silhouette.
  int min_area_px = 200;
  bool IsValid(std::string* error) const;
  /// Names, units and one-line docs of the fields, for setting them by name.
  std::vector<common::OptionField> Fields();
};

/// One user's silhouette and its curvature. Curvature is signed so that concave parts (the
/// neck, an armpit) are positive and convex ones (the acromion, the top of the head) negative,
/// as paper 000 reports them, and made scale-free by multiplying by the face width in pixels.
struct Silhouette {
  bool ok = false;
  std::string failure;  ///< why not ok (for the estimate's detail)
  cv::Rect window;      ///< the image window searched
  int area_px = 0;
  /// The user's pixels: 255 inside `window`, 0 elsewhere (the whole image size).
  cv::Mat mask;
  /// Outline samples on the spline, one per outline pixel, in order around the silhouette.
  std::vector<Eigen::Vector2d> points_px;
  std::vector<Eigen::Vector2d> tangents;  ///< unit tangents, in the order of points_px
  std::vector<double> curvature;          ///< concave > 0, times the face width (dimensionless)
};

class SilhouetteExtractor {
 public:
  explicit SilhouetteExtractor(const SilhouetteOptions& options) : options_(options) {}
  /// The connected depth component that holds `seed_px` (depth seed_depth_m) within `window`,
  /// its outline and the outline's spline and curvature. face_width_px scales the spline and
  /// the curvature. The result refers to buffers of this extractor, valid until the next call.
  ///
  /// A tracked user's body may join in as a second seed: `body_seed_px` where the tracker
  /// predicts the chest, at about body_seed_depth_m (within body_seed_tolerance_m). Seen side
  /// on, the near shoulder stands a shoulder's half width in front of the neck and hides it:
  /// the head's only image neighbours below are the shoulder's top, a depth jump larger than
  /// any step, and the face's component is the head alone. The silhouette is then the union of
  /// the two components (both within the face's depth band).
  struct BodySeed {
    Eigen::Vector2d px = Eigen::Vector2d::Zero();
    double depth_m = 0.0;
    double tolerance_m = 0.0;
  };
  const Silhouette& Extract(const cv::Mat& depth_m, const Eigen::Vector2d& seed_px, double seed_depth_m,
                            const cv::Rect& window, double face_width_px, const BodySeed* body_seed = nullptr);

 private:
  SilhouetteOptions options_;
  Silhouette result_;
  std::vector<int> stack_;
  std::vector<std::vector<cv::Point>> contours_;
};

/// Least-squares closed uniform cubic B-spline through an ordered closed outline with
/// `num_control` control points (at least 4), evaluated back at each outline point's
/// arc-length parameter: positions, unit tangents and signed curvature (1/px; positive where
/// the outline turns the way its overall orientation does). Exposed for tests.
struct SplineSamples {
  std::vector<Eigen::Vector2d> points, tangents;
  std::vector<double> curvature;
  double signed_area = 0.0;  ///< of the outline, px^2; its sign is the outline's orientation
};
SplineSamples FitClosedSpline(const std::vector<Eigen::Vector2d>& outline, int num_control);

}  // namespace posebench::torso_rgbd
