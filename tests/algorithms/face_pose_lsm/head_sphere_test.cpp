// The spherical head model: the vertical perspective mapping against Snyder's closed form, the
// yaw of a known image offset, and the head's circle from a foreground mask.
#include "algorithms/face_pose_lsm/head_sphere.h"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace posebench::face_pose_lsm {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// An upright camera looking along world -Z (camera y = -world Y): world up is camera -y.
Eigen::Isometry3d Upright() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return T;
}

// A head of radius R at distance D on the optical axis of the Kinect: its outline's circle.
HeadCircle OnAxisCircle(const common::PinholeCamera& k, double D, double R) {
  HeadCircle c;
  c.centre_px = Eigen::Vector2d(k.cx_px, k.cy_px);
  c.radius_px = k.fx_px * std::tan(std::asin(R / D));
  return c;
}

TEST(HeadSphereTest, TheMappingIsTheVerticalPerspectiveProjection) {
  const common::PinholeCamera k = common::PinholeCamera::KinectV1();
  const double D = 1.5, R = 0.09;
  const auto sphere = HeadSphere::FromCircle(k, Upright(), OnAxisCircle(k, D, R));
  ASSERT_TRUE(sphere);
  EXPECT_NEAR(sphere->distance_radii(), D / R, 1e-9);
  // Snyder (1987), vertical perspective, centre of projection at (lat 0, lon 0), P = D / R:
  // x = R k cos(phi) sin(lambda), y = R k sin(phi), k = (P - 1) / (P - cos(phi) cos(lambda)),
  // on the plane tangent at the sub-camera point, D - R from the camera: pixels f / (D - R).
  const double P = D / R;
  for (const double lon_deg : {-70.0, -30.0, 0.0, 10.0, 45.0, 80.0}) {
    for (const double lat_deg : {-40.0, 0.0, 25.0}) {
      const double lon = lon_deg * kDeg, lat = lat_deg * kDeg;
      const double kk = (P - 1.0) / (P - std::cos(lat) * std::cos(lon));
      const Eigen::Vector2d snyder(k.cx_px + k.fx_px / (D - R) * R * kk * std::cos(lat) * std::sin(lon),
                                   k.cy_px - k.fy_px / (D - R) * R * kk * std::sin(lat));
      const auto px = sphere->Project(lon, lat);
      ASSERT_TRUE(px) << lon_deg << ", " << lat_deg;
      EXPECT_LT((*px - snyder).norm(), 1e-6) << lon_deg << ", " << lat_deg;
      // And back: the pixel's point is where it came from.
      const auto p = sphere->Unproject(*px);
      ASSERT_TRUE(p);
      EXPECT_NEAR(p->longitude_rad, lon, 1e-7);
      EXPECT_NEAR(p->latitude_rad, lat, 1e-7);
    }
  }
  // Outside the outline no ray meets the head; on the far side nothing projects.
  EXPECT_FALSE(sphere->Unproject(Eigen::Vector2d(k.cx_px + 1.2 * OnAxisCircle(k, D, R).radius_px, k.cy_px)));
  EXPECT_FALSE(sphere->Project(100.0 * kDeg, 0.0));
}

TEST(HeadSphereTest, AKnownOffsetRoundTripsToItsYaw) {
  // An off-axis head, as a Kinect sees a person beside its axis, and a patch that moves by a
  // known turn of the head: the longitudes' difference is the turn.
  const common::PinholeCamera k = common::PinholeCamera::KinectV1();
  HeadCircle c;
  c.centre_px = Eigen::Vector2d(402.0, 170.0);
  c.radius_px = 33.0;
  const auto sphere = HeadSphere::FromCircle(k, Upright(), c);
  ASSERT_TRUE(sphere);
  for (const double start_deg : {-40.0, -10.0, 0.0, 20.0}) {
    for (const double turn_deg : {5.0, 10.0, -15.0}) {
      const auto a = sphere->Project(start_deg * kDeg, 5.0 * kDeg);
      const auto b = sphere->Project((start_deg + turn_deg) * kDeg, 5.0 * kDeg);
      ASSERT_TRUE(a && b);
      const auto pa = sphere->Unproject(*a), pb = sphere->Unproject(*b);
      ASSERT_TRUE(pa && pb);
      EXPECT_NEAR((pb->longitude_rad - pa->longitude_rad) / kDeg, turn_deg, 1e-6);
      // + longitude is the camera's +x side: a head turning to its own left moves its face there.
      if (turn_deg > 0) EXPECT_GT(b->x(), a->x());
    }
  }
  // Face-on at the centre: longitude 0, viewing angle about 0 (the centre's ray is the axis).
  const auto centre = sphere->Unproject(c.centre_px);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->longitude_rad, 0.0, 1e-9);
  EXPECT_NEAR(centre->viewing_angle_rad, 0.0, 0.02);
  // The offset of a point on the equator row: about asin(dx / r) for a distant head.
  const auto right = sphere->Unproject(c.centre_px + Eigen::Vector2d(16.5, 0.0));
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->longitude_rad / kDeg, std::asin(0.5) / kDeg, 2.0);
}

TEST(HeadSphereTest, TheSphereStandsUprightInAWorldSeenFromATiltedCamera) {
  // Tilted down by 20 deg: longitudes are still about world up.
  const common::PinholeCamera k = common::PinholeCamera::KinectV1();
  Eigen::Isometry3d T = Upright();
  T.linear() = T.linear() * Eigen::AngleAxisd(20.0 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto sphere = HeadSphere::FromCircle(k, T, OnAxisCircle(k, 1.5, 0.09));
  ASSERT_TRUE(sphere);
  const auto a = sphere->Project(0.0, 0.0), b = sphere->Project(30.0 * kDeg, 0.0);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(sphere->Unproject(*b)->longitude_rad - sphere->Unproject(*a)->longitude_rad, 30.0 * kDeg, 1e-7);
}

// A mask of a head (a disc), its neck and shoulders below, a hole in the face (skin the colour of
// the wall behind it) and a blob beside it that is not the head.
cv::Mat HeadMask(const cv::Point& centre, int radius) {
  cv::Mat m(240, 320, CV_8U, cv::Scalar(0));
  cv::circle(m, centre, radius, cv::Scalar(255), cv::FILLED);
  cv::rectangle(m, cv::Rect(centre.x - radius / 2, centre.y + radius / 2, radius, radius), cv::Scalar(255), cv::FILLED);
  cv::rectangle(m, cv::Rect(centre.x - 3 * radius, centre.y + 3 * radius / 2, 6 * radius, 40), cv::Scalar(255), cv::FILLED);
  cv::ellipse(m, centre + cv::Point(radius / 3, radius / 3), cv::Size(radius / 2, radius / 4), 0, 0, 360, cv::Scalar(0),
              cv::FILLED);
  cv::circle(m, centre + cv::Point(-2 * radius, -radius), radius / 3, cv::Scalar(255), cv::FILLED);
  return m;
}

TEST(HeadSphereTest, TheHeadsCircleComesFromItsSilhouette) {
  const cv::Point centre(150, 90);
  constexpr int kRadius = 30;
  const cv::Mat mask = HeadMask(centre, kRadius);
  HeadCircleOptions o;
  std::string why;
  // The face blob: lower in the head than its centre, as a face with its neck is.
  const auto c = FindHeadCircle(mask, Eigen::Vector2d(centre.x + 2, centre.y + 20), 13.0, o, &why);
  ASSERT_TRUE(c) << why;
  EXPECT_NEAR(c->centre_px.x(), centre.x, 1.0);
  EXPECT_NEAR(c->centre_px.y(), centre.y, 1.5);
  EXPECT_NEAR(c->radius_px, kRadius + 0.5, 1.5);

  // No foreground at the face: no head, and a reason.
  const cv::Mat empty(240, 320, CV_8U, cv::Scalar(0));
  EXPECT_FALSE(FindHeadCircle(empty, Eigen::Vector2d(150, 110), 13.0, o, &why));
  EXPECT_FALSE(why.empty());
  // A head far larger than its face's blob says is no head.
  EXPECT_FALSE(FindHeadCircle(mask, Eigen::Vector2d(centre.x, centre.y + 20), 3.0, o, &why));
}

TEST(HeadSphereTest, OptionsAreChecked) {
  HeadCircleOptions o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.smoothing = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("smoothing"), std::string::npos);
}

}  // namespace
}  // namespace posebench::face_pose_lsm
