#include "sim/sensors/openpose_body25.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "algorithms/common/rotation.h"
#include "tests/sim/sensors/synthetic_bodies.h"
#include "tests/testing/synthetic_depth.h"

namespace posebench::sim {
namespace {

using common::Body25;
using common::DegToRad;
using common::FisheyeCamera;
using common::Index;
using common::KeypointDetection;
using common::PinholeCamera;
using synthetic::MakeFrame;
using synthetic::StandingPose;
using synthetic::SyntheticBodies;

constexpr double kFps = 30.0;

Eigen::Isometry3d CameraPose(double distance_m) {
  return posebench::testing::LookAt(Eigen::Vector3d(0, 1.2, distance_m), Eigen::Vector3d(0, 1.0, 0));
}

synthetic::PoseAt Still(double x, double z, double yaw) {
  return [=](int) { return StandingPose(x, z, yaw); };
}

struct Scene {
  Scene(std::vector<synthetic::PoseAt> people, double distance_m,
        common::CameraModel model = PinholeCamera::KinectV1())
      : camera(std::move(model)), T_world_camera(CameraPose(distance_m)),
        bodies(std::move(people), T_world_camera) {}
  DetectorFrame Frame(int f, std::uint64_t seed = 7) const {
    return MakeFrame(bodies, camera, T_world_camera, f, seed, kFps);
  }
  common::CameraModel camera;
  Eigen::Isometry3d T_world_camera;
  SyntheticBodies bodies;
};

// No noise, no swaps, no false people, a fixed confidence.
OpenPoseBody25Options Exact() {
  OpenPoseBody25Options o;
  o.noise_floor_px = 0.0;
  o.noise_fraction_of_size = 0.0;
  o.min_confidence = o.max_confidence = 0.8;
  o.swap_probability_frontal = o.swap_probability_side_on = o.swap_probability_back_facing = 0.0;
  o.false_person_probability = 0.0;
  return o;
}

bool Same(const std::vector<KeypointDetection>& a, const std::vector<KeypointDetection>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].confidence != b[i].confidence) return false;
    for (int k = 0; k < common::kNumBody25; ++k) {
      if (a[i].keypoints_px[k] != b[i].keypoints_px[k]) return false;
    }
  }
  return true;
}

std::vector<cv::Point3d> ToCv(const std::array<Eigen::Vector3d, common::kNumBody25>& points) {
  std::vector<cv::Point3d> out;
  for (const auto& p : points) out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

TEST(OpenPoseBody25OptionsTest, DefaultsAreValidAndBadValuesAreRejected) {
  std::string error;
  EXPECT_TRUE(OpenPoseBody25Options{}.IsValid(&error)) << error;
  const auto rejects = [](auto change) {
    OpenPoseBody25Options o;
    change(o);
    std::string e;
    const bool valid = o.IsValid(&e);
    return !valid && !e.empty();
  };
  EXPECT_TRUE(rejects([](auto& o) { o.min_person_size_px = -1; }));
  EXPECT_TRUE(rejects([](auto& o) { o.min_keypoints = 0; }));
  EXPECT_TRUE(rejects([](auto& o) { o.noise_fraction_of_size = -0.1; }));
  EXPECT_TRUE(rejects([](auto& o) { o.min_confidence = 0.95; }));
  EXPECT_TRUE(rejects([](auto& o) { o.max_confidence = 1.5; }));
  EXPECT_TRUE(rejects([](auto& o) { o.swap_probability_side_on = 2.0; }));
  EXPECT_TRUE(rejects([](auto& o) { o.back_facing_yaw_deg = 30.0; }));
  EXPECT_TRUE(rejects([](auto& o) { o.clutter_max_height_m = 0.5; }));
  EXPECT_TRUE(rejects([](auto& o) { o.false_person_time_s = 0.0; }));
  EXPECT_TRUE(rejects([](auto& o) { o.false_min_confidence = 0.0; }));
  EXPECT_TRUE(rejects([](auto& o) { o.self_hidden_confidence_scale = std::nan(""); }));
}

TEST(OpenPoseBody25OptionsTest, EveryFieldIsNamedOnceAndSettable) {
  OpenPoseBody25Options o;
  const auto fields = o.Fields();
  std::set<std::string> names;
  for (const auto& f : fields) EXPECT_TRUE(names.insert(f.name).second) << f.name;
  EXPECT_EQ(names.size(), 23u);
  std::string error;
  ASSERT_TRUE(common::SetOptionField(fields, "noise_floor_px", "2.5", &error)) << error;
  EXPECT_EQ(o.noise_floor_px, 2.5);
}

TEST(OpenPoseBody25Test, KeypointsSitOnTheBody) {
  const Scene scene({Still(0, 0, 0)}, 2.5);
  const auto k = Body25FromBody(scene.bodies.Sample(0, 0));
  const auto at = [&](Body25 b) { return k[Index(b)]; };
  // Facing the camera: the nose is nearer than the ears, the left eye on the camera's right,
  // the neck between the shoulders, the toes in front of the heels.
  EXPECT_LT(at(Body25::kNose).z(), at(Body25::kLEar).z() - 0.05);
  EXPECT_GT(at(Body25::kLEye).x(), at(Body25::kREye).x());
  EXPECT_NEAR((at(Body25::kLEye) - at(Body25::kREye)).norm(), 0.063, 0.005);
  EXPECT_LT((at(Body25::kNeck) - 0.5 * (at(Body25::kLShoulder) + at(Body25::kRShoulder))).norm(), 1e-12);
  EXPECT_LT(at(Body25::kLBigToe).z(), at(Body25::kLHeel).z());
  // The small toe is lateral: on the person's outer side of the big toe.
  EXPECT_GT(at(Body25::kLSmallToe).x(), at(Body25::kLBigToe).x());
  EXPECT_LT(at(Body25::kRSmallToe).x(), at(Body25::kRBigToe).x());
  EXPECT_LT(at(Body25::kNose).y(), at(Body25::kNeck).y());
}

TEST(OpenPoseBody25Test, PinholeKeypointsEqualOpenCvProjectPoints) {
  PinholeCamera cam = PinholeCamera::KinectV1();
  cam.distortion = {0.12, -0.25, 0.001, -0.002, 0.08};
  const Scene scene({Still(0.2, 0, DegToRad(20))}, 3.0, cam);
  OpenPoseBody25Model model(Exact());
  const auto d = model.Detect(scene.Frame(0));
  ASSERT_EQ(d.size(), 1u);
  const auto points = ToCv(Body25FromBody(scene.bodies.Sample(0, 0)));
  const cv::Matx33d K(cam.fx_px, 0, cam.cx_px, 0, cam.fy_px, cam.cy_px, 0, 0, 1);
  std::vector<double> dist(cam.distortion.begin(), cam.distortion.end());
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, dist, expected);
  int compared = 0;
  for (int k = 0; k < common::kNumBody25; ++k) {
    if (d[0].confidence[k] == 0.0) continue;
    EXPECT_NEAR(d[0].keypoints_px[k].x(), expected[k].x, 1e-6) << k;
    EXPECT_NEAR(d[0].keypoints_px[k].y(), expected[k].y, 1e-6) << k;
    ++compared;
  }
  EXPECT_GE(compared, 22);  // the far ear may be turned away
}

TEST(OpenPoseBody25Test, FisheyeKeypointsEqualOpenCvFisheyeProjectPoints) {
  FisheyeCamera cam = FisheyeCamera::Equidistant(640, 480, DegToRad(185));
  cam.distortion = {0.02, -0.01, 0.003, -0.0005};
  // The person 1.5 m from the fish-eye and 1 m to the side: up to about 50 degrees off-axis.
  const Scene scene({Still(1.0, 0, DegToRad(-30))}, 1.5, cam);
  OpenPoseBody25Model model(Exact());
  const auto d = model.Detect(scene.Frame(0));
  ASSERT_EQ(d.size(), 1u);
  const auto points = ToCv(Body25FromBody(scene.bodies.Sample(0, 0)));
  const cv::Matx33d K(cam.fx_px, 0, cam.cx_px, 0, cam.fy_px, cam.cy_px, 0, 0, 1);
  const cv::Vec4d D(cam.distortion[0], cam.distortion[1], cam.distortion[2], cam.distortion[3]);
  std::vector<cv::Point2d> expected;
  cv::fisheye::projectPoints(points, expected, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D);
  int compared = 0;
  for (int k = 0; k < common::kNumBody25; ++k) {
    if (d[0].confidence[k] == 0.0) continue;
    EXPECT_NEAR(d[0].keypoints_px[k].x(), expected[k].x, 1e-6) << k;
    EXPECT_NEAR(d[0].keypoints_px[k].y(), expected[k].y, 1e-6) << k;
    ++compared;
  }
  EXPECT_GE(compared, 22);
}

TEST(OpenPoseBody25Test, OccludedAndOutOfImageKeypointsAreMissing) {
  const Scene scene({Still(0, 0, 0)}, 2.5);
  // A 0.7 m high box 0.2-0.6 m in front of the person hides the knees, ankles and feet.
  const std::vector<posebench::testing::Box> table = {
      {0.0, 0.4, 0.0, Eigen::Vector3d(1.2, 0.7, 0.4), 0.0}};
  DetectorFrame frame = scene.Frame(0);
  frame.depth_m = posebench::testing::RenderDepth(std::get<PinholeCamera>(scene.camera),
                                                  scene.T_world_camera, table);
  frame.person_id = cv::Mat(frame.depth_m.size(), CV_8UC1, cv::Scalar(0));
  OpenPoseBody25Model model(OpenPoseBody25Options{});
  const auto d = model.Detect(frame);
  ASSERT_EQ(d.size(), 1u);
  for (const Body25 k : {Body25::kLKnee, Body25::kRKnee, Body25::kLAnkle, Body25::kRAnkle,
                         Body25::kLHeel, Body25::kRBigToe}) {
    EXPECT_EQ(d[0].confidence[Index(k)], 0.0) << common::Body25Name(k);
    EXPECT_EQ(d[0].keypoints_px[Index(k)], Eigen::Vector2d::Zero()) << common::Body25Name(k);
  }
  for (const Body25 k : {Body25::kNose, Body25::kNeck, Body25::kLShoulder, Body25::kMidHip}) {
    EXPECT_GE(d[0].confidence[Index(k)], 0.6) << common::Body25Name(k);
    EXPECT_LE(d[0].confidence[Index(k)], 0.9) << common::Body25Name(k);
  }
  // The same person's own surface in front of a keypoint does not hide it: it is guessed
  // with a lower confidence.
  frame.person_id.setTo(cv::Scalar(1));
  const auto self = model.Detect(frame);
  ASSERT_EQ(self.size(), 1u);
  EXPECT_GT(self[0].confidence[Index(Body25::kLKnee)], 0.0);
  EXPECT_LE(self[0].confidence[Index(Body25::kLKnee)], 0.9 * 0.5);
  // 1.3 m from the camera the feet are below the image.
  const Scene near({Still(0, 0, 0)}, 1.3);
  const auto close = model.Detect(near.Frame(0));
  ASSERT_EQ(close.size(), 1u);
  EXPECT_EQ(close[0].confidence[Index(Body25::kLAnkle)], 0.0);
  EXPECT_GT(close[0].confidence[Index(Body25::kNeck)], 0.0);
}

TEST(OpenPoseBody25Test, BackFacingPeopleHaveNoFace) {
  OpenPoseBody25Model model(Exact());
  const auto front = model.Detect(Scene({Still(0, 0, 0)}, 2.5).Frame(0));
  const auto back = model.Detect(Scene({Still(0, 0, DegToRad(180))}, 2.5).Frame(0));
  ASSERT_EQ(front.size(), 1u);
  ASSERT_EQ(back.size(), 1u);
  for (const Body25 k : {Body25::kNose, Body25::kLEye, Body25::kREye, Body25::kLEar, Body25::kREar}) {
    EXPECT_GT(front[0].confidence[Index(k)], 0.0) << common::Body25Name(k);
  }
  for (const Body25 k : {Body25::kNose, Body25::kLEye, Body25::kREye}) {
    EXPECT_EQ(back[0].confidence[Index(k)], 0.0) << common::Body25Name(k);
  }
}

TEST(OpenPoseBody25Test, SmallPeopleAreMissed) {
  // A 160x120 camera (the Kinect scaled, f = 146 px): the keypoints of a 1.75 m person (eyes
  // to toes, 1.64 m) span 80 px at 3 m and 40 px at 6 m; the default minimum is 48 px.
  const common::CameraModel small = PinholeCamera::KinectV1().Scaled(160, 120);
  OpenPoseBody25Model model(OpenPoseBody25Options{});
  EXPECT_EQ(model.Detect(Scene({Still(0, 0, 0)}, 3.0, small).Frame(0)).size(), 1u);
  EXPECT_EQ(model.Detect(Scene({Still(0, 0, 0)}, 6.0, small).Frame(0)).size(), 0u);
}

TEST(OpenPoseBody25Test, PixelNoiseGrowsRelativeToThePersonAsThePersonShrinks) {
  // Swaps off (they are not pixel noise); a 2 px floor so that the floor's share is visible.
  OpenPoseBody25Options o;
  o.swap_probability_frontal = 0.0;
  o.noise_floor_px = 2.0;
  OpenPoseBody25Model model(o);
  struct Noise {
    double absolute_px, relative, size_px;
  };
  const auto measure = [&](double distance) {
    const Scene scene({Still(0, 0, 0)}, distance);
    const auto truth = Body25FromBody(scene.bodies.Sample(0, 0));
    double lo = 1e9, hi = -1e9;
    for (const auto& p : truth) {
      const double v = common::Project(scene.camera, p)->y();
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    double sum2 = 0;
    int n = 0;
    for (int f = 0; f < 400; ++f) {
      const auto d = model.Detect(scene.Frame(f));
      if (d.size() != 1u) continue;
      for (const Body25 k : {Body25::kNeck, Body25::kMidHip, Body25::kLShoulder, Body25::kRHip}) {
        if (d[0].confidence[Index(k)] == 0.0) continue;
        const Eigen::Vector2d e = d[0].keypoints_px[Index(k)] - *common::Project(scene.camera, truth[Index(k)]);
        sum2 += e.squaredNorm() / 2;  // per axis
        ++n;
      }
    }
    const double sigma = std::sqrt(sum2 / n);
    return Noise{sigma, sigma / (hi - lo), hi - lo};
  };
  const Noise near = measure(2.0), far = measure(6.0);
  EXPECT_GT(far.relative, 1.3 * near.relative);
  EXPECT_LT(far.absolute_px, near.absolute_px);
  // And it follows sigma = floor + fraction * size within the sampling error (1600 samples: 2 %).
  for (const Noise& n : {near, far}) {
    EXPECT_NEAR(n.absolute_px, o.noise_floor_px + o.noise_fraction_of_size * n.size_px,
                0.08 * n.absolute_px);
  }
}

TEST(OpenPoseBody25Test, LeftRightSwapsAreCommonerForBackFacingPeople) {
  const auto swap_rate = [](double yaw_deg, const OpenPoseBody25Options& o) {
    const Scene scene({Still(0, 0, DegToRad(yaw_deg))}, 2.5);
    OpenPoseBody25Model model(o);
    int swapped = 0, n = 0;
    for (int f = 0; f < 3000; ++f) {
      const auto d = model.Detect(scene.Frame(f));
      if (d.size() != 1u) continue;
      // Swapped: the reported left shoulder is nearer the true right one than the left one.
      const auto& joints = scene.bodies.Sample(0, f).joints_camera_m;
      const Eigen::Vector2d l = *common::Project(scene.camera, joints[Index(common::Joint::kLShoulder)]);
      const Eigen::Vector2d r = *common::Project(scene.camera, joints[Index(common::Joint::kRShoulder)]);
      const Eigen::Vector2d reported = d[0].keypoints_px[Index(Body25::kLShoulder)];
      swapped += (reported - r).norm() < (reported - l).norm();
      ++n;
    }
    return static_cast<double>(swapped) / n;
  };
  OpenPoseBody25Options always = Exact();
  always.swap_probability_back_facing = 1.0;
  EXPECT_EQ(swap_rate(170, always), 1.0);
  EXPECT_EQ(swap_rate(0, always), 0.0);
  const OpenPoseBody25Options o;
  const double frontal = swap_rate(0, o), back = swap_rate(170, o);
  // 3000 frames: standard errors 0.002 and 0.0065.
  EXPECT_NEAR(frontal, o.swap_probability_frontal, 0.008);
  EXPECT_NEAR(back, o.swap_probability_back_facing, 0.025);
  EXPECT_GT(back, 4 * frontal);
}

TEST(OpenPoseBody25Test, PersonSizedClutterBecomesAFalsePersonSometimes) {
  // Nobody in the scene but a coat stand (0.4 x 1.8 x 0.4 m) 3 m in front of the camera and a
  // shoe box that is not person-sized.
  const Scene scene({}, 3.0);
  OpenPoseBody25Model model(OpenPoseBody25Options{});
  const OpenPoseBody25Options& o = model.options();
  ClutterBox coat_stand{Eigen::Vector3d(-0.2, 0, -0.2), Eigen::Vector3d(0.2, 1.8, 0.2), 0};
  ClutterBox shoe_box{Eigen::Vector3d(0.5, 0, 0.5), Eigen::Vector3d(0.8, 0.2, 0.7), 1};
  const int kFrames = 6000;  // 200 s: 200 knots of the false-person process
  int present = 0, stays = 0;
  bool previous = false;
  for (int f = 0; f < kFrames; ++f) {
    DetectorFrame frame = scene.Frame(f);
    frame.clutter = {coat_stand, shoe_box};
    const auto d = model.Detect(frame);
    ASSERT_LE(d.size(), 1u);
    const bool now = d.size() == 1u;
    present += now;
    stays += now && previous;
    previous = now;
    if (!now) continue;
    int given = 0;
    for (int k = 0; k < common::kNumBody25; ++k) {
      if (d[0].confidence[k] == 0.0) continue;
      ++given;
      EXPECT_LE(d[0].confidence[k], o.false_max_confidence);
      // Inside the stand's projection (about 75 px wide around the image centre).
      EXPECT_GT(d[0].keypoints_px[k].x(), 200.0);
      EXPECT_LT(d[0].keypoints_px[k].x(), 440.0);
    }
    EXPECT_GE(given, o.min_keypoints);
    EXPECT_LT(given, common::kNumBody25);  // partial
  }
  const double rate = static_cast<double>(present) / kFrames;
  // The process is correlated over ~1 s, so 200 s give about 100 independent looks:
  // standard error 0.03.
  EXPECT_GT(rate, 0.03);
  EXPECT_LT(rate, 0.2);
  // Temporally correlated: a false person present now is very likely there next frame.
  EXPECT_GT(static_cast<double>(stays) / present, 0.85);
}

TEST(OpenPoseBody25Test, OutputDependsOnlyOnTheFrame) {
  const Scene scene({[](int f) { return StandingPose(0.01 * f - 1.0, 0, 0.02 * f); },
                     Still(0.5, -1.0, 0.4)},
                    3.0);
  const OpenPoseBody25Model model(OpenPoseBody25Options{});
  ClutterBox coat_stand{Eigen::Vector3d(-1.2, 0, -0.2), Eigen::Vector3d(-0.8, 1.8, 0.2), 3};
  const auto at = [&](int f, std::uint64_t seed) {
    DetectorFrame frame = scene.Frame(f, seed);
    frame.clutter = {coat_stand};
    return model.Detect(frame);
  };
  std::vector<std::vector<KeypointDetection>> forward;
  for (int f = 0; f < 200; ++f) forward.push_back(at(f, 7));
  bool seed_differs = false;
  for (int f = 199; f >= 0; --f) {
    EXPECT_TRUE(Same(at(f, 7), forward[f])) << f;
    seed_differs |= !Same(at(f, 8), forward[f]);
  }
  EXPECT_TRUE(seed_differs);
}

}  // namespace
}  // namespace posebench::sim
