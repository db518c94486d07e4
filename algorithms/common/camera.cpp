#include "algorithms/common/camera.h"

#include <cmath>

namespace posebench::common {

double PinholeCamera::HorizontalFovRad() const {
  return std::atan2(cx_px + 0.5, fx_px) + std::atan2(width_px - 0.5 - cx_px, fx_px);
}

double PinholeCamera::VerticalFovRad() const {
  return std::atan2(cy_px + 0.5, fy_px) + std::atan2(height_px - 0.5 - cy_px, fy_px);
}

PinholeCamera PinholeCamera::FromFov(int width_px, int height_px, double horizontal_fov_rad) {
  PinholeCamera c;
  c.width_px = width_px;
  c.height_px = height_px;
  c.fx_px = c.fy_px = 0.5 * width_px / std::tan(0.5 * horizontal_fov_rad);
  c.cx_px = 0.5 * width_px - 0.5;
  c.cy_px = 0.5 * height_px - 0.5;
  return c;
}

PinholeCamera PinholeCamera::KinectV1() {
  // Registered depth/RGB of the Kinect v1: f = 585 px over 640 px gives 57.3 x 44.6 degrees.
  PinholeCamera c;
  c.width_px = 640;
  c.height_px = 480;
  c.fx_px = c.fy_px = 585.0;
  c.cx_px = 319.5;
  c.cy_px = 239.5;
  return c;
}

std::optional<Eigen::Vector2d> PinholeCamera::Project(const Eigen::Vector3d& p) const {
  if (!(p.z() > 0.0)) return std::nullopt;
  const double x = p.x() / p.z();
  const double y = p.y() / p.z();
  const double r2 = x * x + y * y;
  const auto& d = distortion;
  const double radial = 1.0 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  const double xd = x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y;
  return Eigen::Vector2d(fx_px * xd + cx_px, fy_px * yd + cy_px);
}

Eigen::Vector3d PinholeCamera::Unproject(const Eigen::Vector2d& pixel) const {
  const double xd = (pixel.x() - cx_px) / fx_px;
  const double yd = (pixel.y() - cy_px) / fy_px;
  double x = xd, y = yd;
  const auto& d = distortion;
  if (d[0] != 0 || d[1] != 0 || d[2] != 0 || d[3] != 0 || d[4] != 0) {
    // Fixed-point iteration as in cv::undistortPoints; converges for moderate distortion.
    for (int i = 0; i < 20; ++i) {
      const double r2 = x * x + y * y;
      const double radial = 1.0 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
      const double dx = 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x);
      const double dy = d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y;
      x = (xd - dx) / radial;
      y = (yd - dy) / radial;
    }
  }
  return Eigen::Vector3d(x, y, 1.0);
}

Eigen::Matrix3d PinholeCamera::K() const {
  Eigen::Matrix3d k;
  k << fx_px, 0, cx_px, 0, fy_px, cy_px, 0, 0, 1;
  return k;
}

PinholeCamera PinholeCamera::Scaled(int new_width_px, int new_height_px) const {
  PinholeCamera c = *this;
  const double sx = static_cast<double>(new_width_px) / width_px;
  const double sy = static_cast<double>(new_height_px) / height_px;
  c.width_px = new_width_px;
  c.height_px = new_height_px;
  c.fx_px *= sx;
  c.fy_px *= sy;
  c.cx_px = (cx_px + 0.5) * sx - 0.5;
  c.cy_px = (cy_px + 0.5) * sy - 0.5;
  return c;
}

bool PinholeCamera::IsValid(std::string* error) const {
  if (width_px <= 0 || height_px <= 0 || width_px > 8192 || height_px > 8192) {
    if (error) *error = "image size must be between 1 and 8192 pixels";
    return false;
  }
  if (!(fx_px > 0) || !(fy_px > 0)) {
    if (error) *error = "focal lengths fx, fy must be positive";
    return false;
  }
  return true;
}

FisheyeCamera FisheyeCamera::Equidistant(int width_px, int height_px, double fov_rad) {
  FisheyeCamera c;
  c.width_px = width_px;
  c.height_px = height_px;
  c.max_theta_rad = 0.5 * fov_rad;
  c.fx_px = c.fy_px = 0.5 * std::min(width_px, height_px) / c.max_theta_rad;
  c.cx_px = 0.5 * width_px - 0.5;
  c.cy_px = 0.5 * height_px - 0.5;
  return c;
}

double FisheyeCamera::DistortTheta(double t) const {
  const double t2 = t * t;
  const auto& k = distortion;
  return t * (1.0 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
}

double FisheyeCamera::UndistortTheta(double theta_d) const {
  const auto& k = distortion;
  if (k[0] == 0 && k[1] == 0 && k[2] == 0 && k[3] == 0) return theta_d;
  double t = theta_d;
  for (int i = 0; i < 20; ++i) {
    const double t2 = t * t;
    const double f = DistortTheta(t) - theta_d;
    const double df = 1.0 + t2 * (3 * k[0] + t2 * (5 * k[1] + t2 * (7 * k[2] + t2 * 9 * k[3])));
    const double step = f / df;
    t -= step;
    if (std::abs(step) < 1e-14) break;
  }
  return t;
}

std::optional<Eigen::Vector2d> FisheyeCamera::Project(const Eigen::Vector3d& p) const {
  const double r = std::hypot(p.x(), p.y());
  const double theta = std::atan2(r, p.z());
  if (theta > max_theta_rad) return std::nullopt;
  if (r == 0.0) {
    if (p.z() > 0) return Eigen::Vector2d(cx_px, cy_px);
    return std::nullopt;
  }
  const double scale = DistortTheta(theta) / r;
  return Eigen::Vector2d(fx_px * p.x() * scale + cx_px, fy_px * p.y() * scale + cy_px);
}

std::optional<Eigen::Vector3d> FisheyeCamera::Unproject(const Eigen::Vector2d& pixel) const {
  const double xd = (pixel.x() - cx_px) / fx_px;
  const double yd = (pixel.y() - cy_px) / fy_px;
  const double theta_d = std::hypot(xd, yd);
  if (theta_d == 0.0) return Eigen::Vector3d(0, 0, 1);
  const double theta = UndistortTheta(theta_d);
  if (theta > max_theta_rad) return std::nullopt;
  const double s = std::sin(theta) / theta_d;
  return Eigen::Vector3d(xd * s, yd * s, std::cos(theta));
}

bool FisheyeCamera::IsValid(std::string* error) const {
  if (width_px <= 0 || height_px <= 0 || width_px > 8192 || height_px > 8192) {
    if (error) *error = "image size must be between 1 and 8192 pixels";
    return false;
  }
  if (!(fx_px > 0) || !(fy_px > 0)) {
    if (error) *error = "focal lengths fx, fy must be positive";
    return false;
  }
  if (!(max_theta_rad > 0) || max_theta_rad > 3.14159) {
    if (error) *error = "max_theta_rad (half the field of view) must be in (0, pi)";
    return false;
  }
  return true;
}

int Width(const CameraModel& camera) {
  return std::visit([](const auto& c) { return c.width_px; }, camera);
}

int Height(const CameraModel& camera) {
  return std::visit([](const auto& c) { return c.height_px; }, camera);
}

std::optional<Eigen::Vector2d> Project(const CameraModel& camera, const Eigen::Vector3d& p) {
  return std::visit([&](const auto& c) { return c.Project(p); }, camera);
}

bool IsValid(const CameraModel& camera, std::string* error) {
  return std::visit([&](const auto& c) { return c.IsValid(error); }, camera);
}

}  // namespace posebench::common
