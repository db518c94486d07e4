#include "algorithms/common/camera.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "algorithms/common/random.h"
#include "algorithms/common/rotation.h"

namespace posebench::common {
namespace {

std::vector<cv::Point3d> RandomPoints(Random* rng, int n, double max_off_axis) {
  std::vector<cv::Point3d> pts;
  for (int i = 0; i < n; ++i) {
    const double z = rng->Uniform(0.5, 5.0);
    pts.emplace_back(rng->Uniform(-max_off_axis, max_off_axis) * z,
                     rng->Uniform(-max_off_axis, max_off_axis) * z, z);
  }
  return pts;
}

TEST(PinholeCameraTest, EqualsOpenCvProjectPointsWithDistortion) {
  PinholeCamera cam = PinholeCamera::KinectV1();
  cam.distortion = {0.12, -0.25, 0.001, -0.0015, 0.05};
  Random rng(7);
  const auto pts = RandomPoints(&rng, 200, 0.5);
  cv::Mat K(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K.at<double>(r, c) = cam.K()(r, c);
  std::vector<double> dist(cam.distortion.begin(), cam.distortion.end());
  std::vector<cv::Point2d> expected;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, dist, expected);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto uv = cam.Project({pts[i].x, pts[i].y, pts[i].z});
    ASSERT_TRUE(uv.has_value());
    // Both evaluate the same polynomial in double precision.
    EXPECT_NEAR(uv->x(), expected[i].x, 1e-9);
    EXPECT_NEAR(uv->y(), expected[i].y, 1e-9);
  }
}

TEST(PinholeCameraTest, UnprojectInvertsProject) {
  PinholeCamera cam = PinholeCamera::KinectV1();
  cam.distortion = {0.05, -0.1, 0.0005, 0.0005, 0.0};
  Random rng(8);
  for (const auto& p : RandomPoints(&rng, 100, 0.4)) {
    const Eigen::Vector3d pc(p.x, p.y, p.z);
    const Eigen::Vector3d ray = cam.Unproject(*cam.Project(pc));
    EXPECT_NEAR(ray.x(), p.x / p.z, 1e-7);
    EXPECT_NEAR(ray.y(), p.y / p.z, 1e-7);
  }
}

TEST(PinholeCameraTest, KinectFieldOfViewIsAbout57By43Degrees) {
  const PinholeCamera cam = PinholeCamera::KinectV1();
  EXPECT_NEAR(cam.HorizontalFovRad() * 180 / 3.14159265358979, 57.3, 1.0);
  EXPECT_NEAR(cam.VerticalFovRad() * 180 / 3.14159265358979, 44.5, 1.5);
  EXPECT_FALSE(cam.Project({0, 0, -1}).has_value());
}

TEST(FisheyeCameraTest, EqualsOpenCvFisheyeBelow180Degrees) {
  FisheyeCamera cam = FisheyeCamera::Equidistant(640, 480, DegToRad(185));
  cam.distortion = {0.02, -0.01, 0.003, -0.0005};
  Random rng(9);
  const auto pts = RandomPoints(&rng, 300, 3.0);  // up to ~72 degrees off axis per axis
  cv::Matx33d K(cam.fx_px, 0, cam.cx_px, 0, cam.fy_px, cam.cy_px, 0, 0, 1);
  cv::Vec4d D(cam.distortion[0], cam.distortion[1], cam.distortion[2], cam.distortion[3]);
  std::vector<cv::Point2d> expected;
  cv::fisheye::projectPoints(pts, expected, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto uv = cam.Project({pts[i].x, pts[i].y, pts[i].z});
    ASSERT_TRUE(uv.has_value());
    EXPECT_NEAR(uv->x(), expected[i].x, 1e-8);
    EXPECT_NEAR(uv->y(), expected[i].y, 1e-8);
  }
}

TEST(FisheyeCameraTest, ProjectsAtAndBeyondNinetyDegrees) {
  const FisheyeCamera cam = FisheyeCamera::Equidistant(640, 480, DegToRad(200));
  // A point beside the camera (theta = 90 degrees) lands on the 90-degree circle.
  const auto side = cam.Project({1.0, 0.0, 0.0});
  ASSERT_TRUE(side.has_value());
  EXPECT_NEAR(side->x() - cam.cx_px, cam.fx_px * kPi / 2, 1e-9);
  // Slightly behind (theta = 95 degrees) still projects; far behind does not.
  EXPECT_TRUE(cam.Project(Eigen::Vector3d(1.0, 0.0, -std::tan(DegToRad(5)))).has_value());
  EXPECT_FALSE(cam.Project({0.1, 0.0, -1.0}).has_value());
}

TEST(FisheyeCameraTest, UnprojectInvertsProjectOverTheWholeCircle) {
  FisheyeCamera cam = FisheyeCamera::Equidistant(800, 800, DegToRad(190));
  cam.distortion = {0.01, -0.002, 0.0, 0.0};
  Random rng(10);
  for (int i = 0; i < 200; ++i) {
    const double theta = rng.Uniform(0.01, cam.max_theta_rad);
    const double phi = rng.Uniform(-kPi, kPi);
    const Eigen::Vector3d dir(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
    const auto uv = cam.Project(2.0 * dir);
    ASSERT_TRUE(uv.has_value());
    const auto back = cam.Unproject(*uv);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - dir).norm(), 1e-9);
  }
}

TEST(CameraTest, RejectsInvalidIntrinsics) {
  PinholeCamera cam;
  cam.fx_px = 0;
  std::string error;
  EXPECT_FALSE(cam.IsValid(&error));
  EXPECT_NE(error.find("focal"), std::string::npos);
}

}  // namespace
}  // namespace posebench::common
