// A hand-made RGB-D upper body for the torso_rgbd tests, ray-cast analytically so that every
// answer is known: a person facing a Kinect v1 with its body plane 2.0 m away in front of a wall
// at 4.0 m. In the camera's OpenCV frame (x right, y down, z forward), metres:
//
//   head      sphere, centre (0, -0.40, 2.0), radius 0.10 (the face centre's pixel is its centre's)
//   neck      rectangle in the plane z = 2.0, |x| <= 0.06, -0.32 <= y <= -0.20
//   torso     rectangle in the plane, |x| <= 0.19, y >= -0.20 (its top edge the shoulder line)
//   arms      rectangle in the plane, |x| <= 0.24, y >= -0.15 (the arms hang against the torso)
//   shoulders spheres, centres (+-0.19, -0.15, 2.0), radius 0.05: they round the corners where
//             the shoulder line turns down into the arm, and in front of the plane they are the
//             surface the shoulder areas see
//
// Outline, down the image-right side: the head's circle, the neck's side (x = 0.06) down to the
// concave neck corner at (0.06, -0.20), the shoulder line out to x = 0.19, the shoulder sphere's
// convex quarter circle to (0.24, -0.15), the arm down. The image-left side mirrors it.
//
// Each pixel's depth is the z of the nearest surface its ray (camera.Unproject: what
// CameraRays uses) meets, so the 3D points CameraRays gives back lie on these surfaces.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "algorithms/common/camera.h"
#include "algorithms/torso_rgbd/shoulders.h"

namespace posebench::torso_rgbd::synthetic {

struct Sphere {
  Eigen::Vector3d centre_m;
  double radius_m;
};

/// A rectangle facing the camera in the plane z = z_m.
struct PlaneRect {
  double x0, x1, y0, y1, z_m;
};

/// z of the nearest intersection of the ray (r.x, r.y, 1) t with the sphere, if any.
inline std::optional<double> RaySphereZ(const Eigen::Vector3d& ray, const Sphere& s) {
  // |t ray - c|^2 = r^2:  t^2 |ray|^2 - 2 t ray.c + |c|^2 - r^2 = 0; z = t because ray.z = 1.
  const double a = ray.squaredNorm(), b = ray.dot(s.centre_m), c = s.centre_m.squaredNorm() - s.radius_m * s.radius_m;
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  const double t = (b - std::sqrt(disc)) / a;
  if (!(t > 0.0)) return std::nullopt;
  return t;
}

struct PersonScene {
  common::PinholeCamera camera = common::PinholeCamera::KinectV1();
  double wall_z_m = 4.0;
  double body_z_m = 2.0;
  Sphere head{{0.0, -0.40, 2.0}, 0.10};
  /// 0: image-left (the user's right shoulder), 1: image-right.
  Sphere shoulder[2] = {{{-0.19, -0.15, 2.0}, 0.05}, {{0.19, -0.15, 2.0}, 0.05}};
  std::vector<PlaneRect> rects = {
      {-0.06, 0.06, -0.32, -0.20, 2.0},  // neck
      {-0.19, 0.19, -0.20, 0.70, 2.0},   // torso
      {-0.24, 0.24, -0.15, 0.70, 2.0},   // arms
  };
  /// The face blob the skin tracker would give: a uniform ellipse of these semi-axes (metres at
  /// the head's distance) around the head's centre, covariance a^2 / 4 along each.
  double face_semi_axis_x_m = 0.075, face_semi_axis_y_m = 0.095;

  double Fx() const { return camera.fx_px; }
  Eigen::Vector2d Pixel(const Eigen::Vector3d& p) const { return *camera.Project(p); }

  /// The z of the body surface at pixel (u, v), or nullopt where the ray meets only the wall.
  std::optional<double> BodyZ(int u, int v) const {
    const Eigen::Vector3d ray = camera.Unproject(Eigen::Vector2d(u, v));
    double z = std::numeric_limits<double>::infinity();
    for (const Sphere* s : {&head, &shoulder[0], &shoulder[1]}) {
      if (const std::optional<double> t = RaySphereZ(ray, *s)) z = std::min(z, *t);
    }
    for (const PlaneRect& r : rects) {
      const double x = ray.x() * r.z_m, y = ray.y() * r.z_m;
      if (x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1) z = std::min(z, r.z_m);
    }
    if (!std::isfinite(z)) return std::nullopt;
    return z;
  }

  /// CV_32F z-depth: the body where its rays meet it, the wall elsewhere.
  cv::Mat Depth() const {
    cv::Mat depth(camera.height_px, camera.width_px, CV_32F);
    for (int v = 0; v < depth.rows; ++v) {
      for (int u = 0; u < depth.cols; ++u) {
        const std::optional<double> z = BodyZ(u, v);
        depth.at<float>(v, u) = static_cast<float>(z ? *z : wall_z_m);
      }
    }
    return depth;
  }

  /// 255 where the ray meets the body.
  cv::Mat BodyMask(const cv::Mat& depth) const {
    cv::Mat mask = depth < static_cast<float>(0.5 * (body_z_m + wall_z_m));
    cv::Mat positive = depth > 0.0f;
    return mask & positive;
  }

  Eigen::Vector2d FacePx() const { return Pixel(head.centre_m); }
  /// The depth the estimator would seed with: the head's front, on the ray through its centre.
  double FaceDepthM() const { return *RaySphereZ(camera.Unproject(FacePx()), head); }

  FaceArea Face() const {
    FaceArea f;
    f.centre_px = FacePx();
    const double ax = face_semi_axis_x_m * Fx() / head.centre_m.z(), ay = face_semi_axis_y_m * Fx() / head.centre_m.z();
    f.cov_px2 = Eigen::Vector2d(ax * ax / 4.0, ay * ay / 4.0).asDiagonal();
    return f;
  }

  /// The scale ProcessUser gives the detector: pixels per metre at the face's depth, H.
  UserScale Scale(double height_m = 1.7) const { return UserScale{Fx() / FaceDepthM(), height_m}; }

  /// The silhouette window ProcessUser searches, with Options' defaults (0.6 H to each side,
  /// 0.5 H above and below the face centre).
  cv::Rect Window(double height_m = 1.7) const {
    const UserScale s = Scale(height_m);
    const Eigen::Vector2d f = FacePx();
    return cv::Rect(static_cast<int>(f.x() - s.Px(0.6)), static_cast<int>(f.y() - s.Px(0.5)),
                    static_cast<int>(2.0 * s.Px(0.6)) + 1, static_cast<int>(2.0 * s.Px(0.5)) + 1);
  }

  /// Pixel of a point in the body plane (z = body_z_m).
  Eigen::Vector2d PlanePixel(double x_m, double y_m) const { return Pixel(Eigen::Vector3d(x_m, y_m, body_z_m)); }
  /// The middle of shoulder `side`'s rounded corner (45 degrees up and out from its centre).
  Eigen::Vector2d ShoulderCornerPx(int side) const {
    const double s = side == 0 ? -1.0 : 1.0, k = shoulder[side].radius_m * std::sqrt(0.5);
    return PlanePixel(shoulder[side].centre_m.x() + s * k, shoulder[side].centre_m.y() - k);
  }
  /// The concave corner where the neck meets the shoulder line.
  Eigen::Vector2d NeckCornerPx(int side) const { return PlanePixel(side == 0 ? -0.06 : 0.06, -0.20); }
};

/// Index of the outline point nearest to `p`.
inline int NearestIndex(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p) {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const double d2 = (points[static_cast<std::size_t>(i)] - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

}  // namespace posebench::torso_rgbd::synthetic
