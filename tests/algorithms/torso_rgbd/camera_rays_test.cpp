// The back-projection table of the depth pixels: against the pinhole's closed form, against
// OpenCV's projectPoints for a lens with distortion, and rebuilt when the camera changes.
#include "algorithms/torso_rgbd/camera_rays.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <vector>

namespace posebench::torso_rgbd {
namespace {

const std::vector<cv::Point> kPixels = {{0, 0}, {639, 0}, {0, 479}, {639, 479}, {320, 240}, {17, 301}, {455, 88}};

TEST(CameraRaysTest, AnIdealPinholesPointsAreTheClosedForm) {
  const common::PinholeCamera k = common::PinholeCamera::KinectV1();
  CameraRays rays;
  rays.Update(k);
  for (const cv::Point& px : kPixels) {
    for (const double z : {0.5, 2.0, 4.5}) {
      const Eigen::Vector3d p = rays.Point(px.x, px.y, z);
      // The table holds floats: 1e-7 of the ray, a micrometre at these depths.
      EXPECT_NEAR(p.x(), (px.x - k.cx_px) / k.fx_px * z, 1e-6);
      EXPECT_NEAR(p.y(), (px.y - k.cy_px) / k.fy_px * z, 1e-6);
      EXPECT_EQ(p.z(), z);  // z-depth, not the distance along the ray
    }
  }
}

TEST(CameraRaysTest, ADistortedLensPointsProjectBackToTheirPixelsThroughOpenCv) {
  common::PinholeCamera k = common::PinholeCamera::KinectV1();
  k.fx_px = 580.0;
  k.fy_px = 575.0;
  k.cx_px = 322.0;
  k.cy_px = 236.5;
  k.distortion = {-0.2, 0.05, 0.001, -0.0005, 0.0};
  CameraRays rays;
  rays.Update(k);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  const cv::Mat D =
      (cv::Mat_<double>(1, 5) << k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3], k.distortion[4]);
  std::vector<cv::Point3d> points;
  for (const cv::Point& px : kPixels) {
    const Eigen::Vector3d p = rays.Point(px.x, px.y, 2.0);
    EXPECT_EQ(p.z(), 2.0);
    points.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<cv::Point2d> projected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, projected);
  for (std::size_t i = 0; i < kPixels.size(); ++i) {
    // The undistortion's fixed-point iteration and the float table: well under a hundredth of
    // a pixel, also in the corners where the distortion is largest.
    EXPECT_NEAR(projected[i].x, kPixels[i].x, 0.01) << i;
    EXPECT_NEAR(projected[i].y, kPixels[i].y, 0.01) << i;
  }
  // And the distortion matters there: the ideal pinhole's corner ray is centimetres off.
  const Eigen::Vector3d corner = rays.Point(0, 0, 2.0);
  EXPECT_GT(std::abs(corner.x() - (0 - k.cx_px) / k.fx_px * 2.0), 0.02);
}

TEST(CameraRaysTest, TheTableFollowsTheCamera) {
  CameraRays rays;
  const common::PinholeCamera kinect = common::PinholeCamera::KinectV1();
  rays.Update(kinect);
  const Eigen::Vector3d before = rays.Point(600, 400, 2.0);
  // Another focal length, then another principal point, then a distortion: each rebuilds.
  common::PinholeCamera other = kinect;
  other.fx_px = 400.0;
  rays.Update(other);
  EXPECT_EQ(rays.camera().fx_px, 400.0);
  EXPECT_NEAR(rays.Point(600, 400, 2.0).x(), (600 - other.cx_px) / 400.0 * 2.0, 1e-6);
  other.cy_px = 200.0;
  rays.Update(other);
  EXPECT_NEAR(rays.Point(600, 400, 2.0).y(), (400 - 200.0) / other.fy_px * 2.0, 1e-6);
  other.distortion[0] = -0.3;
  rays.Update(other);
  EXPECT_GT(std::abs(rays.Point(600, 400, 2.0).x() - (600 - other.cx_px) / 400.0 * 2.0), 0.01);
  // A smaller image: its last pixel is in the table.
  const common::PinholeCamera small = kinect.Scaled(320, 240);
  rays.Update(small);
  EXPECT_NEAR(rays.Point(319, 239, 1.0).x(), (319 - small.cx_px) / small.fx_px, 1e-6);
  EXPECT_NEAR(rays.Point(319, 239, 1.0).y(), (239 - small.cy_px) / small.fy_px, 1e-6);
  // Back to the first: the same points as before.
  rays.Update(kinect);
  EXPECT_LT((rays.Point(600, 400, 2.0) - before).norm(), 1e-12);
}

}  // namespace
}  // namespace posebench::torso_rgbd
