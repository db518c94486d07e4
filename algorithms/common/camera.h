// Camera models in OpenCV's conventions.
//
// Camera frame: x right, y down, z forward (OpenCV). Pixel (0, 0) is the centre of the top-left
// pixel, as in cv::projectPoints. Lengths in metres, angles in radians.
//
// PinholeCamera equals cv::projectPoints with K and the 5-coefficient (k1, k2, p1, p2, k3)
// distortion. FisheyeCamera is Kannala-Brandt with theta = atan2(r, z), so that points at and
// behind 90 degrees off-axis still project (fields of view of 180 degrees and more); below 90
// degrees off-axis it equals cv::fisheye::projectPoints.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <variant>

#include <Eigen/Core>

namespace posebench::common {

struct PinholeCamera {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 525.0;  ///< focal length in pixels along x
  double fy_px = 525.0;  ///< focal length in pixels along y
  double cx_px = 319.5;  ///< principal point, pixels
  double cy_px = 239.5;
  /// OpenCV's (k1, k2, p1, p2, k3); all zero for an ideal pinhole.
  std::array<double, 5> distortion = {0, 0, 0, 0, 0};

  /// Horizontal and vertical fields of view (undistorted), radians.
  double HorizontalFovRad() const;
  double VerticalFovRad() const;

  /// Builds an ideal pinhole of the given size and horizontal field of view; square pixels,
  /// principal point at the image centre.
  static PinholeCamera FromFov(int width_px, int height_px, double horizontal_fov_rad);
  /// The Kinect v1 (RGB and depth registered): 640x480, about 57 x 43 degrees.
  static PinholeCamera KinectV1();

  /// Projects a point in the camera frame to pixels. nullopt when z <= 0.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_camera) const;
  /// Unit-free ray (x/z, y/z, 1) through a pixel, undistorting iteratively.
  Eigen::Vector3d Unproject(const Eigen::Vector2d& pixel) const;
  /// The 3x3 OpenCV camera matrix.
  Eigen::Matrix3d K() const;
  /// A copy scaled to another resolution (K scaled, distortion unchanged).
  PinholeCamera Scaled(int new_width_px, int new_height_px) const;

  bool IsValid(std::string* error) const;
};

struct FisheyeCamera {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 203.7;  ///< pixels per radian of theta_d along x
  double fy_px = 203.7;
  double cx_px = 319.5;
  double cy_px = 239.5;
  /// Kannala-Brandt (k1..k4): theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8).
  std::array<double, 4> distortion = {0, 0, 0, 0};
  /// Rays further than this off the optical axis are not imaged (half the field of view).
  double max_theta_rad = 1.5707963267948966;

  /// Equidistant fish-eye whose image circle of the given field of view fits the shorter side.
  static FisheyeCamera Equidistant(int width_px, int height_px, double fov_rad);

  /// nullopt when the point is at the centre or more than max_theta_rad off-axis.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_camera) const;
  /// Unit ray through a pixel; nullopt outside the image circle (theta > max_theta_rad).
  std::optional<Eigen::Vector3d> Unproject(const Eigen::Vector2d& pixel) const;
  /// theta_d(theta) and its inverse (Newton).
  double DistortTheta(double theta_rad) const;
  double UndistortTheta(double theta_d) const;

  bool IsValid(std::string* error) const;
};

/// Either model; the renderer, sensors and ground truth take this.
using CameraModel = std::variant<PinholeCamera, FisheyeCamera>;

int Width(const CameraModel& camera);
int Height(const CameraModel& camera);
std::optional<Eigen::Vector2d> Project(const CameraModel& camera, const Eigen::Vector3d& p_camera);
bool IsValid(const CameraModel& camera, std::string* error);

}  // namespace posebench::common
