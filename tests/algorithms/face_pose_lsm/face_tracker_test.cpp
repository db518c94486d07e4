// The face tracker on a rendered textured sphere (no sim/: the test draws it), where the
// spherical head model is exact: the accumulated yaw follows a known turn, re-seeding on the
// way, and its failures are reported rather than thrown.
#include "algorithms/face_pose_lsm/face_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "algorithms/common/rotation.h"

namespace posebench::face_pose_lsm {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr int kWidth = 320, kHeight = 240;

struct Scene {
  common::PinholeCamera camera = common::PinholeCamera::FromFov(kWidth, kHeight, 57.0 * kDeg);
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  Eigen::Vector3d head_m = Eigen::Vector3d(0.05, -0.02, 1.0);  // camera frame
  double radius_m = 0.09;
  Scene() { T_world_camera.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal(); }
};

// Grey level of the head's surface at head longitude lon (0 = its face, + = towards its own
// left) and latitude lat: a few dark features and a fine pattern, so that every patch has
// texture.
double Albedo(double lon, double lat) {
  double v = 150.0 + 35.0 * std::sin(9.0 * lon) * std::cos(7.0 * lat) + 25.0 * std::sin(13.0 * lon + 5.0 * lat);
  for (const auto& [flon, flat, w] : {std::tuple{-0.35, 0.25, 0.08}, std::tuple{0.35, 0.25, 0.08}, std::tuple{0.0, -0.1, 0.1},
                                      std::tuple{0.0, -0.45, 0.12}, std::tuple{0.9, 0.1, 0.15}, std::tuple{-0.9, 0.0, 0.15}}) {
    const double d2 = (lon - flon) * (lon - flon) + (lat - flat) * (lat - flat);
    v -= 90.0 * std::exp(-d2 / (2.0 * w * w));
  }
  return std::clamp(v, 0.0, 255.0);
}

// A face that is its own mirror image about longitude 0, as a face seen face-on is.
double SymmetricAlbedo(double lon, double lat) { return Albedo(std::abs(lon), lat); }

// The head turned by yaw_rad (posebench's sign: + to its own left, which moves its face to the
// camera's +x), in front of a plain wall, with its foreground mask.
void Render(const Scene& s, double yaw_rad, cv::Mat* bgr, cv::Mat* mask, double (*albedo)(double, double) = Albedo) {
  bgr->create(kHeight, kWidth, CV_8UC3);
  mask->create(kHeight, kWidth, CV_8U);
  bgr->setTo(cv::Scalar(200, 205, 210));
  mask->setTo(cv::Scalar(0));
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Eigen::Vector3d d = s.camera.Unproject(Eigen::Vector2d(x, y)).normalized();
      const double dc = d.dot(s.head_m);
      const double disc = dc * dc - (s.head_m.squaredNorm() - s.radius_m * s.radius_m);
      if (disc < 0.0) continue;
      const Eigen::Vector3d n = (d * (dc - std::sqrt(disc)) - s.head_m) / s.radius_m;
      // Head frame: x to the camera's right, y up (world up is camera -y), z towards the camera.
      const double hx = n.x(), hy = -n.y(), hz = -n.z();
      const double lon = std::atan2(hx, hz) - yaw_rad, lat = std::asin(std::clamp(hy, -1.0, 1.0));
      const auto v = static_cast<std::uint8_t>(std::lround(albedo(lon, lat)));
      bgr->at<cv::Vec3b>(y, x) = cv::Vec3b(v, v, v);
      mask->at<std::uint8_t>(y, x) = 255;
    }
  }
  // The neck below, part of the foreground.
  const Eigen::Vector2d c = *s.camera.Project(s.head_m);
  const double r = s.camera.fx_px * s.radius_m / s.head_m.z();
  const cv::Rect neck(static_cast<int>(c.x() - 0.45 * r), static_cast<int>(c.y() + 0.8 * r), static_cast<int>(0.9 * r),
                      static_cast<int>(r));
  cv::rectangle(*mask, neck, cv::Scalar(255), cv::FILLED);
  cv::Mat neck_pixels = (*bgr)(neck & cv::Rect(0, 0, kWidth, kHeight));
  for (int y = 0; y < neck_pixels.rows; ++y) {
    for (int x = 0; x < neck_pixels.cols; ++x) {
      if ((*bgr).at<cv::Vec3b>(neck.y + y, neck.x + x) == cv::Vec3b(200, 205, 210)) {
        neck_pixels.at<cv::Vec3b>(y, x) = cv::Vec3b(120, 120, 120);
      }
    }
  }
}

// The skin tracker's face blob of that head: below the head's centre, face-sized.
FaceObservation Face(const Scene& s) {
  const Eigen::Vector2d c = *s.camera.Project(s.head_m);
  const double r = s.camera.fx_px * s.radius_m / s.head_m.z();
  FaceObservation f;
  f.track_id = 3;
  f.centre_px = c + Eigen::Vector2d(0.0, 0.4 * r);
  f.shape_cov_px2 = Eigen::Vector2d(std::pow(0.45 * r, 2), std::pow(0.7 * r, 2)).asDiagonal();
  return f;
}

Options SphereOptions() {
  Options o;
  // The drawn texture is not mirror symmetric: the paper's start (face-on at yaw 0).
  o.start_face_on = false;
  o.frontal_anchoring = false;
  o.breadth_weight = 0.0;  // a sphere: its silhouette is its radius whichever way it turns
  return o;
}

TEST(FaceTrackerTest, TheAccumulatedYawFollowsATurningSphere) {
  const Scene s;
  FaceTracker tracker(SphereOptions());
  cv::Mat bgr, mask;
  int reseeds = 0;
  double yaw_deg = 0.0;
  // 0 -> 80 deg in 2.5 deg steps, one frame each: past the re-seed angle twice.
  for (int i = 0; i <= 32; ++i) {
    yaw_deg = 2.5 * i;
    Render(s, yaw_deg * kDeg, &bgr, &mask);
    const auto& results = tracker.Update(i / 15.0, bgr, mask, s.camera, s.T_world_camera, {Face(s)});
    ASSERT_EQ(results.size(), 1u);
    const FaceResult& r = results[0];
    EXPECT_EQ(r.track_id, 3);
    EXPECT_EQ(r.started, i == 0);
    ASSERT_TRUE(r.has_yaw) << "frame " << i << ": " << common::FailureName(r.failure) << " " << r.detail;
    reseeds += r.reseeded && i > 0;
    // Within 7 % of the turn and half a degree. LSM's planar patch on a curved surface measures
    // a little less than its centre's motion (the affine fit's centre moves as the patch's
    // mean, and the patch's rows away from the equator move less): about 5 % here.
    const double error = common::RadToDeg(r.yaw_rad) - yaw_deg;
    EXPECT_LT(std::abs(error), 0.07 * yaw_deg + 0.5) << "at " << yaw_deg << " deg";
  }
  EXPECT_GE(reseeds, 1);
}

TEST(FaceTrackerTest, TheFirstTemplateIsAtTheFaceBlobsCentreWhenSeedingThere) {
  const Scene s;
  Options o = SphereOptions();
  o.seed_at_texture = false;
  FaceTracker tracker(o);
  cv::Mat bgr, mask;
  Render(s, 0.0, &bgr, &mask);
  const FaceObservation face = Face(s);
  const auto& results = tracker.Update(0.0, bgr, mask, s.camera, s.T_world_camera, {face});
  ASSERT_EQ(results.size(), 1u);
  ASSERT_TRUE(results[0].has_yaw);
  EXPECT_EQ(results[0].yaw_rad, 0.0);
  EXPECT_TRUE(results[0].reseeded);
  EXPECT_LT((results[0].patch.Centre() - face.centre_px).norm(), 1e-9);
}

TEST(FaceTrackerTest, FailuresAreReportedAndTheTrackGoesOn) {
  const Scene s;
  FaceTracker tracker(SphereOptions());
  cv::Mat bgr, mask;
  Render(s, 0.0, &bgr, &mask);
  ASSERT_TRUE(tracker.Update(0.0, bgr, mask, s.camera, s.T_world_camera, {Face(s)})[0].has_yaw);
  // The next frame is a plain wall where the face was (the head hidden, the blob coasting):
  // no head outline there, a failure with its reason, no exception.
  cv::Mat wall(kHeight, kWidth, CV_8UC3, cv::Scalar(200, 205, 210)), nothing(kHeight, kWidth, CV_8U, cv::Scalar(0));
  const FaceResult lost = tracker.Update(1 / 15.0, wall, nothing, s.camera, s.T_world_camera, {Face(s)})[0];
  EXPECT_FALSE(lost.has_yaw);
  EXPECT_NE(lost.failure, common::Failure::kUnspecified);
  EXPECT_FALSE(lost.detail.empty());
  // The head comes back turned by 4 deg: the yaw held through the failure, and goes on.
  Render(s, 4.0 * kDeg, &bgr, &mask);
  const FaceResult back = tracker.Update(2 / 15.0, bgr, mask, s.camera, s.T_world_camera, {Face(s)})[0];
  EXPECT_TRUE(back.has_yaw) << back.detail;
  EXPECT_FALSE(back.started);
  // A face missing for more than max_missed_frames starts again (at 0: the paper's assumption).
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(tracker.Update((3 + k) / 15.0, bgr, mask, s.camera, s.T_world_camera, {}).empty());
  const FaceResult again = tracker.Update(7 / 15.0, bgr, mask, s.camera, s.T_world_camera, {Face(s)})[0];
  EXPECT_TRUE(again.started);
  EXPECT_EQ(again.yaw_rad, 0.0);
  // A blob classified otherwise starts nothing.
  FaceObservation hand = Face(s);
  hand.track_id = 9;
  hand.is_face = false;
  EXPECT_EQ(tracker.Update(8 / 15.0, bgr, mask, s.camera, s.T_world_camera, {hand}).size(), 0u);
}

// A face first seen turned 70 deg, for longer than start_timeout_s, starts at a guess (its
// best symmetry axis, near the head's centre, so within about 20 deg of face-on). It then
// turns to the camera: the accumulation follows the 70 deg turn from the guess and ends
// about 70 deg off face-on, beyond the 60 deg the anchoring corrects for a yaw that was seen.
// A guessed yaw is anchored whatever the correction: face-on, the yaw is the symmetry's.
TEST(FaceTrackerTest, AGuessedStartIsAnchoredAtTheFirstFaceOnView) {
  const Scene s;
  Options o = SphereOptions();
  o.start_face_on = true;
  o.frontal_anchoring = true;
  o.start_timeout_s = 0.2;
  FaceTracker tracker(o);
  cv::Mat bgr, mask;
  double time_s = 0.0;
  bool started = false;
  double started_yaw_deg = 0.0;
  for (int i = 0; i < 6; ++i, time_s += 1 / 15.0) {
    Render(s, 70.0 * kDeg, &bgr, &mask, SymmetricAlbedo);
    const FaceResult r = tracker.Update(time_s, bgr, mask, s.camera, s.T_world_camera, {Face(s)})[0];
    if (r.started) started = true, started_yaw_deg = common::RadToDeg(r.yaw_rad);
  }
  ASSERT_TRUE(started);
  EXPECT_LT(std::abs(started_yaw_deg), 40.0);  // a guess, far from the 70 deg it has
  bool anchored = false;
  FaceResult last;
  for (int i = 1; i <= 28 + 3; ++i, time_s += 1 / 15.0) {
    const double yaw_deg = std::max(0.0, 70.0 - 2.5 * i);
    Render(s, yaw_deg * kDeg, &bgr, &mask, SymmetricAlbedo);
    last = tracker.Update(time_s, bgr, mask, s.camera, s.T_world_camera, {Face(s)})[0];
    anchored = anchored || last.anchored;
  }
  EXPECT_TRUE(anchored);
  ASSERT_TRUE(last.has_yaw) << last.detail;
  EXPECT_LT(std::abs(common::RadToDeg(last.yaw_rad)), 5.0);
}

TEST(FaceTrackerTest, OptionsAreCheckedAndNamed) {
  Options o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.lsm.pyramid_levels = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error.rfind("lsm.", 0), 0u) << error;
  Options p;
  bool skin = false, lsm = false, head = false;
  for (const common::OptionField& f : p.Fields()) {
    skin = skin || f.name.rfind("skin.", 0) == 0;
    lsm = lsm || f.name.rfind("lsm.", 0) == 0;
    head = head || f.name.rfind("head.", 0) == 0;
    EXPECT_FALSE(f.doc.empty()) << f.name;
  }
  EXPECT_TRUE(skin && lsm && head);
}

}  // namespace
}  // namespace posebench::face_pose_lsm
