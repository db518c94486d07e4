// Paper 000, section 2.2, with paper 002's section II-E: shoulder candidates on a user's
// silhouette, their 3D spheres, and the anthropometric choice of the pair.
//
//  1. Curvature analysis (silhouette.h's spline): on each side of the face the neck is the
//     point of highest positive (concave) curvature next to the face; it steers the search for
//     the acromial points (high negative, convex curvature) and the axillary points
//     (significant positive curvature) further out, within bounds proportional to the user's
//     height as seen at the face's distance.
//  2. Paper 002's tests against the face area: an acromial point's tangent line, and an
//     axillary point's normal, must intersect the face (the tracked face blob's ellipse).
//     Each run of outline points that passes gives one candidate, at its curvature extremum.
//  3. The 2D shoulder area: the user's pixels connected (in the image and in depth) to a point
//     one joint size inside the candidate; their 3D points; a least-squares sphere with its
//     radius bounded by the expected joint size (primitives.h). The centre is the hypothesis.
//  4. Pairs, one candidate from each side: scored by the torso width (about torso_width_h of H)
//     and the face-centroid to shoulder-midpoint distance (about face_to_shoulders_h of H).
//
// Pixels: OpenCV image convention. 3D: the camera's OpenCV frame, metres.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/torso_rgbd/camera_rays.h"
#include "algorithms/torso_rgbd/primitives.h"
#include "algorithms/torso_rgbd/silhouette.h"

#include "algorithms/common/option_fields.h"

namespace posebench::torso_rgbd {

/// The tracked face as the skin tracker gives it: the blob's mean and pixel covariance (a
/// uniform ellipse of semi-axes a has variance a^2 / 4 along them).
struct FaceArea {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_px2 = Eigen::Matrix2d::Identity();
  /// Whether the infinite line p + s d (any s) meets the ellipse of the face's pixels scaled
  /// by `scale` (1: the blob's own ellipse, semi-axes two standard deviations).
  bool LineIntersects(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double scale) const;
  /// The face's width in pixels: twice the semi-axis along the image's x.
  double WidthPx() const;
};

struct ShoulderDetectionOptions {
  /// Neck search: within neck_max_beside_h of H sideways from the face centre, and from the
  /// face centre down to neck_max_below_h of H below it.
  double neck_max_beside_h = 0.10;
  double neck_max_below_h = 0.16;
  /// Shoulder search: outline points sideways at least as far out as the neck and at most
  /// shoulder_max_beside_h of H from the face centre, from shoulder_max_above_h above the face
  /// centre down to shoulder_max_below_h below it.
  double shoulder_max_beside_h = 0.26;
  double shoulder_max_above_h = 0.02;
  double shoulder_max_below_h = 0.24;
  /// Curvature thresholds (dimensionless: curvature times the face width in pixels): an
  /// acromial point is at most -acromial_min_curvature, an axillary point at least
  /// axillary_min_curvature.
  double acromial_min_curvature = 0.15;
  double axillary_min_curvature = 0.25;
  /// The face area of the tangent-line and normal tests: the face blob's ellipse times this.
  double face_area_scale = 1.5;
  /// The 2D shoulder area: a disk of shoulder_area_radius_h of H around a point that far inside
  /// an acromial candidate (along the inward normal) or armpit_to_joint_h towards the face from
  /// an axillary one. Fractions of H.
  double shoulder_area_radius_h = 0.03;
  double armpit_to_joint_h = 0.07;
  /// Every pixel_stride-th pixel of the area gives a 3D point. Pixels.
  int pixel_stride = 2;
  /// Fewest 3D points for a sphere.
  int min_area_points = 12;
  /// The sphere's radius bounds, fractions of H (the shoulder's joint size, about 0.035 H).
  double min_sphere_radius_h = 0.02;
  double max_sphere_radius_h = 0.035;
  bool IsValid(std::string* error) const;
  /// Names, units and one-line docs of the fields, for setting them by name.
  std::vector<common::OptionField> Fields();
};

enum class ShoulderPointKind { kAcromial, kAxillary };

/// One shoulder hypothesis.
struct ShoulderCandidate {
  ShoulderPointKind kind = ShoulderPointKind::kAcromial;
  /// -1: left of the face in the image (a user facing the camera: their right shoulder), +1 right.
  int image_side = -1;
  int outline_index = 0;  ///< into Silhouette::points_px
  Eigen::Vector2d point_px = Eigen::Vector2d::Zero();   ///< the outline point
  Eigen::Vector2d area_centre_px = Eigen::Vector2d::Zero();
  double curvature = 0.0;
  SphereFit sphere;       ///< camera frame, metres
  int area_points = 0;
  /// The area's 3D points: [first_point, first_point + area_points) of the detection's
  /// area_points_m.
  int first_point = 0;
};

/// What the detection found on one silhouette (for the estimate's detail and for tests).
struct ShoulderDetection {
  bool neck_found[2] = {false, false};  ///< per image side, 0 = left, 1 = right
  int neck_index[2] = {-1, -1};
  std::vector<ShoulderCandidate> candidates;  ///< those with a usable sphere
  std::vector<Eigen::Vector3d> area_points_m;  ///< every candidate's area points, camera frame
  int points_tested = 0;  ///< outline points within the shoulder search bounds
};

/// The scale the bounds use: pixels per metre at the face's depth, and the user's height H.
struct UserScale {
  double px_per_m = 1.0;
  double height_m = 1.7;
  double Px(double fraction_of_h) const { return fraction_of_h * height_m * px_per_m; }
};

/// Steps 1 to 3 on one silhouette; `depth_m` and `rays` give each area pixel's 3D point in the
/// camera frame.
class ShoulderDetector {
 public:
  explicit ShoulderDetector(const ShoulderDetectionOptions& options) : options_(options) {}
  const ShoulderDetection& Detect(const Silhouette& silhouette, const FaceArea& face, const UserScale& scale,
                                  const cv::Mat& depth_m, const CameraRays& rays);

 private:
  void AddCandidate(const Silhouette& silhouette, const FaceArea& face, const UserScale& scale,
                    const cv::Mat& depth_m, const CameraRays& rays, ShoulderPointKind kind, int side,
                    int index);
  ShoulderDetectionOptions options_;
  ShoulderDetection result_;
  std::vector<Eigen::Vector3d> area_points_;
  std::vector<int> stack_, touched_;
  cv::Mat visited_;
};

struct PairScoringOptions {
  /// The anthropometric criteria, fractions of H, and how far from them a pair may be
  /// (Gaussian sigmas, fractions of H). The paper sets "approximately 0.25" and
  /// "approximately 0.18" of the estimated height; the face ratio here is from a `posebench
  /// sweep` over the avatar presets (the paper's face centroid and shoulder points differ from
  /// the skin blob's centroid and the joint centres), which users repeat for their people.
  double torso_width_h = 0.25;
  double face_to_shoulders_h = 0.08;
  double width_sigma_h = 0.04;
  double face_distance_sigma_h = 0.04;
  /// A pair scoring below this (product of the two Gaussians, 1 = exact) is no pair.
  double min_score = 0.05;
  /// Not in the paper: a pair whose shoulder line is tilted more than this from the horizontal
  /// is no pair. Side on, a candidate on the head's outline (the hidden shoulder's place) and
  /// one on the near arm can match the width and the face distance, one shoulder a head too
  /// high and the other as far too low (test case 1 at 80 deg: 60 deg of tilt, 18 cm above and
  /// 19 cm below the true joints), and the torso fitted from them turns 30-40 deg too far. A
  /// person's shoulder line leans by about as much as the torso bends sideways, 30-40 deg at
  /// most, and the sphere centres' depth noise tilts a pair seen side on further. Degrees.
  double max_roll_deg = 50.0;
  bool IsValid(std::string* error) const;
  /// Names, units and one-line docs of the fields, for setting them by name.
  std::vector<common::OptionField> Fields();
};

struct ShoulderPair {
  bool found = false;
  int right = -1, left = -1;  ///< the user's own right and left: indices into candidates
  double score = 0.0;
  double width_m = 0.0, face_distance_m = 0.0;
};

/// Step 4: the best pair of one image-left (the user's right) and one image-right candidate.
/// face_m: the face centroid in the camera frame; up_m: the world's up in the camera frame
/// (unit). `allowed` (optional, one flag per candidate) restricts the pairs to candidates it
/// marks: the tracked user's shoulder filters admit those within their gates.
ShoulderPair ChoosePair(const std::vector<ShoulderCandidate>& candidates, const Eigen::Vector3d& face_m,
                        const Eigen::Vector3d& up_m, double height_m, const PairScoringOptions& options,
                        const std::vector<bool>* allowed = nullptr);

}  // namespace posebench::torso_rgbd
