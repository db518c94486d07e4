// The spherical head model of paper 002, section II-F ("under the assumption that the head
// approximates a spherical body and using the mapping equations of the vertical perspective
// projection"): where the head is in the image, and the longitude and latitude on the head of
// an image point.
//
// The head's outline in the image (HeadCircle) comes from the foreground mask: the silhouette of
// the head above the face, its widest rows giving the centre and radius, and the sphere touching
// the top of the head (FindHeadCircle). HeadSphere is then the sphere, of radius 1 (lengths are
// in head radii), that a camera sees with that outline: its centre on the ray through the
// circle's centre, at the distance P where its angular radius asin(1 / P) is the circle's. A
// pixel maps to the point where its ray first meets the sphere, which is the inverse of the
// vertical perspective projection of that sphere from a viewpoint at distance P (Snyder, "Map
// Projections: A Working Manual", 1987, p. 169), seen through the camera's own model. The camera
// distance thus follows from the face's size and the intrinsics alone, without the head's size
// in metres; no depth is needed.
//
// Longitude and latitude are in the head's view frame: latitude from the plane through the
// centre perpendicular to world up (world +Y, from T_world_camera), longitude about world up
// from the meridian facing the camera, positive towards the camera's +x side. A head yawing by
// d (posebench's sign: + = turned to the person's own left, counter-clockwise seen from above)
// moves every point of it by d in longitude: paper 002's differential rotation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "algorithms/common/camera.h"
#include "algorithms/common/option_fields.h"

namespace posebench::face_pose_lsm {

/// The head's outline in the image, pixels (OpenCV convention).
struct HeadCircle {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  double radius_px = 0.0;
};

struct HeadCircleOptions {
  /// The head's top is the first run of this many foreground pixels down a column (specks of
  /// noise are shorter). Pixels.
  int gap_px = 3;
  /// The mask around the head is closed by a disc of this radius before it is read (its edge
  /// is ragged). Pixels; 0 = no closing.
  int close_radius_px = 2;
  /// The equator: the rows whose silhouette is within this of the widest one's width. Pixels.
  double equator_tolerance_px = 2.0;
  /// Below the widest row, the silhouette narrowing under this fraction of the widest is the
  /// chin or neck: the head ends there (the shoulders below it are no part of it).
  double neck_fraction = 0.85;
  /// A radius outside [min, max] times the face blob's horizontal standard deviation is not a
  /// head (the frontal face blob's is about 16 px for a head of radius 36 px). Dimensionless.
  double min_radius_face_sd = 1.2;
  double max_radius_face_sd = 4.0;
  /// The face blob's centre lies on its head: within the head's radius of its centre across,
  /// and from the crown to this many radii below the centre (a face blob with its neck, seen
  /// from behind, has its centre 1.1 radii below, a bald one down to 1.9). Head radii.
  double max_face_below_radii = 2.0;
  /// Weight of this frame's circle in the running one, in (0, 1] (1 = no smoothing): the
  /// foreground's edge noise moves a frame's circle by a pixel or so.
  double smoothing = 0.5;
  /// A frame's circle whose centre is farther than this from the running one's, or whose radius
  /// differs by more, as a fraction of the running radius, is an outlier (a hand's skin joining
  /// the head, a hole in the mask) and left out, unless it persists for max_outlier_frames
  /// frames: then the head has moved, and the running circle restarts from it. A frame without
  /// a circle keeps the running one for as many frames, then the head is lost.
  double max_jump_fraction = 0.25;
  int max_outlier_frames = 5;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// The head's circle in `foreground` (CV_8U, non-zero = foreground) around a face whose blob is
/// centred at `face_centre_px` with horizontal standard deviation `face_sd_px`; nullopt with
/// *why when there is no head silhouette there. In the mask of the head's region, closed: the
/// top of the head is where the columns over the face's centre first meet the foreground from
/// above; the head is the connected part of the mask there (so holes in the face, where its
/// colour is the wall's, do not narrow it); its widest rows, down to where it narrows into the
/// neck, give the centre's column and the radius; the circle touches the top. `scratch` (two
/// Mats, may be null) holds the region's mask and labels, so that a caller allocates once.
std::optional<HeadCircle> FindHeadCircle(const cv::Mat& foreground, const Eigen::Vector2d& face_centre_px,
                                         double face_sd_px, const HeadCircleOptions& options, std::string* why,
                                         cv::Mat* scratch = nullptr);

class HeadSphere {
 public:
  /// A point on the sphere, in the head's view frame (file comment).
  struct Point {
    double longitude_rad = 0.0;
    double latitude_rad = 0.0;
    /// Between the surface normal and the direction to the camera: 0 facing it, pi/2 at the
    /// visible limb.
    double viewing_angle_rad = 0.0;
  };

  /// The sphere seen with outline `circle` through `camera` (pose T_world_camera for world up);
  /// nullopt when the circle is degenerate or spans 180 degrees or more.
  static std::optional<HeadSphere> FromCircle(const common::CameraModel& camera,
                                              const Eigen::Isometry3d& T_world_camera, const HeadCircle& circle);

  /// The camera's distance from the head's centre, in head radii (P of the vertical perspective).
  double distance_radii() const { return centre_.norm(); }
  /// Where pixel `pixel_px`'s ray first meets the sphere; nullopt when it misses it (outside
  /// the outline) or the camera cannot unproject it.
  std::optional<Point> Unproject(const Eigen::Vector2d& pixel_px) const;
  /// The pixel of a point of the sphere; nullopt on the hidden side or outside the camera's view.
  std::optional<Eigen::Vector2d> Project(double longitude_rad, double latitude_rad) const;

 private:
  common::CameraModel camera_;
  Eigen::Vector3d centre_ = Eigen::Vector3d::UnitZ();  ///< camera frame, head radii
  Eigen::Matrix3d head_from_camera_ = Eigen::Matrix3d::Identity();  ///< rows: x_h, y_h, z_h
};

/// The unit ray (camera frame) through a pixel, for either camera model; nullopt where the
/// model has none (outside a fish-eye's image circle).
std::optional<Eigen::Vector3d> PixelRay(const common::CameraModel& camera, const Eigen::Vector2d& pixel_px);

}  // namespace posebench::face_pose_lsm
