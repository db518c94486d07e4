#include "sim/sensors/kinect_skeleton.h"

#include <cmath>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "algorithms/common/rotation.h"
#include "tests/sim/sensors/synthetic_bodies.h"
#include "tests/testing/synthetic_depth.h"

namespace posebench::sim {
namespace {

using common::BodyPose;
using common::DegToRad;
using common::Dof;
using common::Index;
using common::NiteJoint;
using common::PinholeCamera;
using common::RadToDeg;
using common::SkeletonDetection;
using synthetic::MakeFrame;
using synthetic::StandingPose;
using synthetic::SyntheticBodies;

constexpr double kFps = 30.0;

// The Kinect at 1.2 m on the world's +Z axis, looking at (0, 1, 0): a person at the origin
// with world yaw 0 faces it from `distance_m`.
Eigen::Isometry3d KinectPose(double distance_m) {
  return posebench::testing::LookAt(Eigen::Vector3d(0, 1.2, distance_m), Eigen::Vector3d(0, 1.0, 0));
}

// Every error source off, acquisition immediate and certain.
KinectSkeletonOptions Exact() {
  KinectSkeletonOptions o;
  o.acquisition_s = 0.0;
  o.registration_success_probability = 1.0;
  o.unregistrable_probability = 0.0;
  o.lag_frames = 0;
  o.surface_bias_m = 0.0;
  o.correlated_sigma_m = 0.0;
  o.white_sigma_m = 0.0;
  return o;
}

// One person standing at (0, z) facing world yaw `yaw_world_rad`; the camera at `distance`.
struct Scene {
  Scene(std::vector<synthetic::PoseAt> people, double distance_m)
      : T_world_camera(KinectPose(distance_m)), bodies(std::move(people), T_world_camera) {}
  DetectorFrame Frame(int f, std::uint64_t seed = 7) const {
    return MakeFrame(bodies, camera, T_world_camera, f, seed, kFps);
  }
  PinholeCamera camera = PinholeCamera::KinectV1();
  Eigen::Isometry3d T_world_camera;
  SyntheticBodies bodies;
};

synthetic::PoseAt Still(double x, double z, double yaw) {
  return [=](int) { return StandingPose(x, z, yaw); };
}

bool Same(const std::vector<SkeletonDetection>& a, const std::vector<SkeletonDetection>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].user_id != b[i].user_id) return false;
    for (int j = 0; j < common::kNumNiteJoints; ++j) {
      if (a[i].confidence[j] != b[i].confidence[j]) return false;
      if (a[i].joints_camera_m[j] != b[i].joints_camera_m[j]) return false;
    }
  }
  return true;
}

// A busy person: walks towards and away from the camera (in and out of range), turns, raises
// the arms and bends.
BodyPose Busy(int f) {
  const double t = f / kFps;
  BodyPose p = StandingPose(0.4 * std::sin(0.3 * t), -1.5 + 1.8 * std::sin(0.21 * t),
                            DegToRad(70) * std::sin(0.5 * t));
  p[Dof::kLShoulderFlexion] = DegToRad(60) * (1 + std::sin(1.1 * t));
  p[Dof::kRShoulderAbduction] = DegToRad(45) * (1 + std::sin(0.7 * t));
  p[Dof::kVl5Flexion] = DegToRad(15) * (1 + std::sin(0.4 * t));
  return p;
}

TEST(KinectSkeletonOptionsTest, DefaultsAreValidAndBadValuesAreRejected) {
  std::string error;
  EXPECT_TRUE(KinectSkeletonOptions{}.IsValid(&error)) << error;
  const auto rejects = [](auto change) {
    KinectSkeletonOptions o;
    change(o);
    std::string e;
    const bool valid = o.IsValid(&e);
    return !valid && !e.empty();
  };
  EXPECT_TRUE(rejects([](auto& o) { o.min_range_m = 4.5; }));
  EXPECT_TRUE(rejects([](auto& o) { o.registration_success_probability = 1.5; }));
  EXPECT_TRUE(rejects([](auto& o) { o.unregistrable_probability = -0.1; }));
  EXPECT_TRUE(rejects([](auto& o) { o.registration_interval_s = 0.0; }));
  EXPECT_TRUE(rejects([](auto& o) { o.lag_frames = -1; }));
  EXPECT_TRUE(rejects([](auto& o) { o.white_sigma_m = -0.01; }));
  EXPECT_TRUE(rejects([](auto& o) { o.correlated_sigma_m = std::nan(""); }));
  EXPECT_TRUE(rejects([](auto& o) { o.inferred_error_scale = 0.5; }));
  EXPECT_TRUE(rejects([](auto& o) { o.correlated_time_s = 0.0; }));
  EXPECT_TRUE(rejects([](auto& o) { o.far_arm_lost_yaw_deg = 50.0; }));
  EXPECT_TRUE(rejects([](auto& o) { o.back_facing_yaw_deg = 190.0; }));
  EXPECT_TRUE(rejects([](auto& o) { o.hand_fraction = 1.2; }));
}

TEST(KinectSkeletonOptionsTest, EveryFieldIsNamedOnceAndSettable) {
  KinectSkeletonOptions o;
  const auto fields = o.Fields();
  std::set<std::string> names;
  for (const auto& f : fields) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_FALSE(f.doc.empty()) << f.name;
  }
  EXPECT_EQ(names.size(), 19u);
  std::string error;
  ASSERT_TRUE(common::SetOptionField(fields, "lag_frames", "3", &error)) << error;
  ASSERT_TRUE(common::SetOptionField(fields, "max_range_m", "3.5", &error)) << error;
  EXPECT_EQ(o.lag_frames, 3);
  EXPECT_EQ(o.max_range_m, 3.5);
}

TEST(KinectSkeletonTest, NoiseFreeSkeletonIsTheBodysNiteJoints) {
  const Scene scene({Still(0, 0, 0)}, 2.5);
  KinectSkeletonModel model(Exact());
  const auto d = model.Detect(scene.Frame(0));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].user_id, 1);
  const auto truth = NiteJointsFromBody(scene.bodies.Sample(0, 0), Exact());
  for (int j = 0; j < common::kNumNiteJoints; ++j) {
    EXPECT_LT((d[0].joints_camera_m[j] - truth[j]).norm(), 1e-12) << j;
    EXPECT_EQ(d[0].confidence[j], 1.0) << j;
  }
  // NiTE's frame is posebench's camera frame: the head is above (smaller y) the torso, the
  // person's left shoulder on the camera's right (larger x) when they face the camera.
  EXPECT_LT(truth[Index(NiteJoint::kHead)].y(), truth[Index(NiteJoint::kTorso)].y());
  EXPECT_GT(truth[Index(NiteJoint::kLeftShoulder)].x(), truth[Index(NiteJoint::kRightShoulder)].x());
  EXPECT_NEAR(truth[Index(NiteJoint::kTorso)].z(), 2.5, 0.1);
}

TEST(KinectSkeletonTest, NiteTorsoYawFollowsTheGroundTruthConvention) {
  for (const double yaw_deg : {-100.0, -60.0, -25.0, 0.0, 30.0, 60.0, 100.0}) {
    const Scene scene({Still(0.3, 0.2, DegToRad(yaw_deg))}, 2.5);
    KinectSkeletonOptions o = Exact();
    o.side_on_yaw_deg = o.far_arm_lost_yaw_deg = o.back_facing_yaw_deg = 180.0;
    KinectSkeletonModel model(o);
    const auto d = model.Detect(scene.Frame(0));
    ASSERT_EQ(d.size(), 1u);
    const auto yaw = common::NiteTorsoYawRad(d[0]);
    ASSERT_TRUE(yaw.has_value());
    const double truth = scene.bodies.Sample(0, 0).torso_yaw_rad;
    // The camera looks 4 degrees down and the person stands off its axis: the camera-frame
    // estimate differs from the world-frame truth by a fraction of a degree.
    EXPECT_NEAR(RadToDeg(*yaw), RadToDeg(truth), 1.0) << yaw_deg;
  }
  SkeletonDetection no_shoulder;
  no_shoulder.confidence.fill(1.0);
  no_shoulder.joints_camera_m[Index(NiteJoint::kLeftShoulder)] = {0.2, 0, 2};
  no_shoulder.joints_camera_m[Index(NiteJoint::kRightShoulder)] = {-0.2, 0, 2};
  EXPECT_NEAR(*common::NiteTorsoYawRad(no_shoulder), 0.0, 1e-12);
  no_shoulder.confidence[Index(NiteJoint::kRightShoulder)] = 0.0;
  EXPECT_FALSE(common::NiteTorsoYawRad(no_shoulder).has_value());
}

TEST(KinectSkeletonTest, OutputDependsOnlyOnTheFrameNotOnTheCallOrder) {
  const Scene scene({Busy, Still(1.0, -0.5, 0.3)}, 2.5);
  // Registration made quick and sure, so that most frames have skeletons to compare (the
  // defaults, tuned to paper 000, leave a 30 s sequence unregistered a third of the time).
  KinectSkeletonOptions quick;
  quick.registration_success_probability = 0.5;
  quick.unregistrable_probability = 0.0;
  KinectSkeletonModel in_order(quick);
  std::vector<std::vector<SkeletonDetection>> sequence;
  int with_skeleton = 0;
  for (int f = 0; f < 900; ++f) {
    sequence.push_back(in_order.Detect(scene.Frame(f)));
    with_skeleton += !sequence.back().empty();
  }
  ASSERT_GT(with_skeleton, 100);  // the test means something only if people are tracked
  for (const int f : {0, 1, 45, 300, 611, 899}) {
    KinectSkeletonModel alone(quick);
    EXPECT_TRUE(Same(alone.Detect(scene.Frame(f)), sequence[f])) << f;
  }
  KinectSkeletonModel backwards(quick);
  for (int f = 899; f >= 0; f -= 7) EXPECT_TRUE(Same(backwards.Detect(scene.Frame(f)), sequence[f])) << f;
  // A second model in the same order gives the same bytes; another seed does not.
  KinectSkeletonModel again(quick);
  KinectSkeletonModel other_seed(quick);
  bool all_same = true, seed_differs = false;
  for (int f = 0; f < 900; ++f) {
    all_same &= Same(again.Detect(scene.Frame(f)), sequence[f]);
    seed_differs |= !Same(other_seed.Detect(scene.Frame(f, 8)), sequence[f]);
  }
  EXPECT_TRUE(all_same);
  EXPECT_TRUE(seed_differs);
}

TEST(KinectSkeletonTest, ConsecutiveFramesCostAConstantNumberOfBodySamples) {
  const Scene scene({Busy}, 2.5);
  KinectSkeletonModel model(KinectSkeletonOptions{});
  for (int f = 0; f < 600; ++f) model.Detect(scene.Frame(f));
  // One sample per frame for trackability, two (now and lagged) per reported skeleton.
  EXPECT_LE(scene.bodies.samples, 3 * 600);
}

TEST(KinectSkeletonTest, NoSkeletonOutsideTheRangeOrWithTheTorsoOutOfTheImage) {
  const auto count = [](double distance, double x) {
    const Scene scene({Still(x, 0, 0)}, distance);
    KinectSkeletonModel model(Exact());
    return model.Detect(scene.Frame(0)).size();
  };
  EXPECT_EQ(count(0.7, 0.0), 0u);  // nearer than 0.8 m
  EXPECT_EQ(count(1.0, 0.0), 1u);
  EXPECT_EQ(count(3.9, 0.0), 1u);
  EXPECT_EQ(count(4.3, 0.0), 0u);  // farther than 4 m
  EXPECT_EQ(count(2.5, 1.0), 1u);  // 22 degrees off-axis: inside the 28.5-degree half-FOV
  EXPECT_EQ(count(2.5, 2.0), 0u);  // 39 degrees: outside the image
}

TEST(KinectSkeletonTest, JointsOutOfTheImageHaveConfidenceZero) {
  // 1.3 m from the camera the feet are below the image; the torso and neck are in it.
  const Scene scene({Still(0, 0, 0)}, 1.3);
  KinectSkeletonModel model(Exact());
  const auto d = model.Detect(scene.Frame(0));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].confidence[Index(NiteJoint::kLeftFoot)], 0.0);
  EXPECT_EQ(d[0].confidence[Index(NiteJoint::kRightFoot)], 0.0);
  EXPECT_EQ(d[0].confidence[Index(NiteJoint::kTorso)], 1.0);
  EXPECT_EQ(d[0].confidence[Index(NiteJoint::kNeck)], 1.0);
}

TEST(KinectSkeletonTest, AcquisitionDelayAndReacquisitionWithANewUserId) {
  // In range for 3 s, out (5 m) for 0.2 s, in for 3 s, out for 1 s, in again.
  const auto z_at = [](int f) {
    const bool out = (f >= 90 && f < 96) || (f >= 186 && f < 216);
    return out ? -5.0 + 2.5 : 0.0;  // the camera is at z = 2.5: -2.5 is 5 m away
  };
  const Scene scene({[&](int f) { return StandingPose(0, z_at(f), 0); }}, 2.5);
  KinectSkeletonOptions o = Exact();
  o.acquisition_s = 1.0;
  o.lost_after_s = 0.5;
  KinectSkeletonModel model(o);
  std::vector<int> user(300, 0);
  for (int f = 0; f < 300; ++f) {
    const auto d = model.Detect(scene.Frame(f));
    ASSERT_LE(d.size(), 1u);
    if (!d.empty()) user[f] = d[0].user_id;
  }
  for (int f = 0; f < 30; ++f) EXPECT_EQ(user[f], 0) << f;  // acquiring for 1 s
  for (int f = 30; f < 90; ++f) EXPECT_EQ(user[f], 1) << f;
  for (int f = 90; f < 96; ++f) EXPECT_EQ(user[f], 0) << f;  // out of range: no skeleton
  for (int f = 96; f < 186; ++f) EXPECT_EQ(user[f], 1) << f;  // short gap: same user, no delay
  for (int f = 216; f < 246; ++f) EXPECT_EQ(user[f], 0) << f;  // long gap: acquiring again
  for (int f = 246; f < 300; ++f) EXPECT_EQ(user[f], 2) << f;  // a new user id
}

TEST(KinectSkeletonTest, UserIdsCountRegistrationsInOrder) {
  const Scene scene({Still(-0.6, 0, 0), Still(0.6, -0.5, 0)}, 2.5);
  KinectSkeletonModel model(Exact());
  const auto d = model.Detect(scene.Frame(0));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].user_id, 1);
  EXPECT_EQ(d[1].user_id, 2);
}

TEST(KinectSkeletonTest, RegistrationSucceedsWithTheConfiguredProbabilities) {
  // Over many seeds: the share of 20-s sequences never registered is near
  // unregistrable_probability (plus the small chance that all 19 tries fail), and the delay
  // of the others is near acquisition + interval (1 - p) / p.
  const Scene scene({Still(0, 0, 0)}, 2.5);
  const KinectSkeletonOptions o;
  int never = 0, registered = 0;
  double delay_sum_s = 0;
  const int kSeeds = 300;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    KinectSkeletonModel model(o);
    int first = -1;
    for (int f = 0; f < 600 && first < 0; f += 1) {
      if (!model.Detect(scene.Frame(f, seed)).empty()) first = f;
    }
    if (first < 0) {
      ++never;
    } else {
      ++registered;
      delay_sum_s += first / kFps;
    }
  }
  const double never_expected =
      o.unregistrable_probability +
      (1 - o.unregistrable_probability) * std::pow(1 - o.registration_success_probability, 19);
  // Binomial standard error with 300 seeds is 0.027; 3.5 of them.
  EXPECT_NEAR(static_cast<double>(never) / kSeeds, never_expected, 0.095);
  // The mean delay of the sequences that registered within the 19 tries: try k (k = 1..19,
  // at acquisition + (k - 1) interval) succeeds with probability p (1 - p)^(k - 1).
  const double p = o.registration_success_probability;
  double weight = 0, weighted_delay = 0;
  for (int k = 1; k <= 19; ++k) {
    const double w = p * std::pow(1 - p, k - 1);
    weight += w;
    weighted_delay += w * (o.acquisition_s + (k - 1) * o.registration_interval_s);
  }
  const double delay_expected = weighted_delay / weight;
  // The delay's spread is about 5 s at p = 0.11; over ~130 registered seeds its mean's
  // standard error is about 0.45 s: 0.9 is two of them plus a frame's rounding.
  EXPECT_NEAR(delay_sum_s / registered, delay_expected, 0.9);
}

TEST(KinectSkeletonTest, JointsHiddenByAPropAreInferredWithALargerError) {
  const double distance = 2.5;
  const Scene scene({Still(0, 0, 0)}, distance);
  // A 0.7 m high box from 0.2 to 0.6 m in front of the person hides the knees and feet.
  const std::vector<posebench::testing::Box> table = {
      {0.0, 0.4, 0.0, Eigen::Vector3d(1.2, 0.7, 0.4), 0.0}};
  const cv::Mat depth = posebench::testing::RenderDepth(scene.camera, scene.T_world_camera, table);
  const cv::Mat ids(depth.size(), CV_8UC1, cv::Scalar(0));
  KinectSkeletonOptions o;  // the default error model
  o.acquisition_s = 0.0;
  o.unregistrable_probability = 0.0;
  o.registration_success_probability = 1.0;
  KinectSkeletonModel model(o);
  double hidden_error = 0, visible_error = 0;
  int frames = 0;
  for (int f = 0; f < 300; ++f) {
    DetectorFrame frame = scene.Frame(f);
    frame.depth_m = depth;
    frame.person_id = ids;
    const auto d = model.Detect(frame);
    ASSERT_EQ(d.size(), 1u);
    const auto truth = NiteJointsFromBody(scene.bodies.Sample(0, f), o);
    for (const NiteJoint j : {NiteJoint::kLeftKnee, NiteJoint::kRightKnee, NiteJoint::kLeftFoot,
                              NiteJoint::kRightFoot}) {
      ASSERT_EQ(d[0].confidence[Index(j)], 0.5) << f;
      hidden_error += (d[0].joints_camera_m[Index(j)] - truth[Index(j)]).norm();
    }
    for (const NiteJoint j : {NiteJoint::kHead, NiteJoint::kNeck, NiteJoint::kLeftShoulder,
                              NiteJoint::kRightShoulder}) {
      ASSERT_EQ(d[0].confidence[Index(j)], 1.0) << f;
      visible_error += (d[0].joints_camera_m[Index(j)] - truth[Index(j)]).norm();
    }
    ++frames;
  }
  // inferred_error_scale = 3 on the jitter (the surface bias is not scaled): well over twice.
  EXPECT_GT(hidden_error, 2.0 * visible_error);
}

TEST(KinectSkeletonTest, SideOnPeopleLoseTheirFarArm) {
  const auto confidences = [](double yaw_deg) {
    const Scene scene({Still(0, 0, DegToRad(yaw_deg))}, 2.5);
    KinectSkeletonModel model(Exact());
    const auto d = model.Detect(scene.Frame(0));
    EXPECT_EQ(d.size(), 1u);
    return d.empty() ? std::array<double, common::kNumNiteJoints>{} : d[0].confidence;
  };
  // Turned 72 degrees to their own left: the right side faces the camera, the left arm is far.
  auto c = confidences(72);
  EXPECT_EQ(c[Index(NiteJoint::kLeftElbow)], 0.5);
  EXPECT_EQ(c[Index(NiteJoint::kLeftHand)], 0.5);
  EXPECT_EQ(c[Index(NiteJoint::kLeftShoulder)], 1.0);
  EXPECT_EQ(c[Index(NiteJoint::kRightElbow)], 1.0);
  c = confidences(-88);
  EXPECT_EQ(c[Index(NiteJoint::kRightElbow)], 0.0);
  EXPECT_EQ(c[Index(NiteJoint::kRightHand)], 0.0);
  EXPECT_EQ(c[Index(NiteJoint::kRightShoulder)], 0.5);
  EXPECT_EQ(c[Index(NiteJoint::kLeftHand)], 1.0);
  c = confidences(30);
  for (int j = 0; j < common::kNumNiteJoints; ++j) EXPECT_EQ(c[j], 1.0) << j;
}

TEST(KinectSkeletonTest, BackFacingPeopleAreReportedAsIfTheyFacedTheCamera) {
  const Scene scene({Still(0, 0, DegToRad(170))}, 2.5);
  KinectSkeletonModel model(Exact());
  const auto d = model.Detect(scene.Frame(0));
  ASSERT_EQ(d.size(), 1u);
  const auto truth = NiteJointsFromBody(scene.bodies.Sample(0, 0), Exact());
  const auto at = [&](NiteJoint j) { return d[0].joints_camera_m[Index(j)]; };
  EXPECT_LT((at(NiteJoint::kLeftShoulder) - truth[Index(NiteJoint::kRightShoulder)]).norm(), 1e-12);
  EXPECT_LT((at(NiteJoint::kRightHand) - truth[Index(NiteJoint::kLeftHand)]).norm(), 1e-12);
  EXPECT_LT((at(NiteJoint::kLeftFoot) - truth[Index(NiteJoint::kRightFoot)]).norm(), 1e-12);
  // The reported left shoulder is on the camera's right, as for a frontal person, and the
  // skeleton's yaw is the true one minus 180 degrees.
  EXPECT_GT(at(NiteJoint::kLeftShoulder).x(), at(NiteJoint::kRightShoulder).x());
  const double truth_yaw = scene.bodies.Sample(0, 0).torso_yaw_rad;
  EXPECT_NEAR(std::abs(RadToDeg(common::WrapAngle(*common::NiteTorsoYawRad(d[0]) - truth_yaw))), 180.0, 1.0);
  EXPECT_LT(std::abs(RadToDeg(*common::NiteTorsoYawRad(d[0]))), 15.0);
}

TEST(KinectSkeletonTest, LagReportsAnEarlierBody) {
  const Scene scene({[](int f) { return StandingPose(0.01 * f, 0, 0); }}, 2.5);
  KinectSkeletonOptions o = Exact();
  o.lag_frames = 4;
  KinectSkeletonModel model(o);
  const auto d = model.Detect(scene.Frame(20));
  ASSERT_EQ(d.size(), 1u);
  const auto then = NiteJointsFromBody(scene.bodies.Sample(0, 16), o);
  for (int j = 0; j < common::kNumNiteJoints; ++j) EXPECT_LT((d[0].joints_camera_m[j] - then[j]).norm(), 1e-12);
}

TEST(KinectSkeletonTest, SurfaceBiasPullsJointsTowardsTheCamera) {
  const Scene scene({Still(0, 0, 0)}, 2.5);
  KinectSkeletonOptions o = Exact();
  o.surface_bias_m = 0.03;
  KinectSkeletonModel model(o);
  const auto d = model.Detect(scene.Frame(0));
  ASSERT_EQ(d.size(), 1u);
  const auto truth = NiteJointsFromBody(scene.bodies.Sample(0, 0), o);
  for (int j = 0; j < common::kNumNiteJoints; ++j) {
    EXPECT_NEAR(truth[j].norm() - d[0].joints_camera_m[j].norm(), 0.03, 1e-9);
  }
}

// Paper 000's quantitative scenes: one user 1.5-3.5 m from a Kinect at 1.2 m, roughly facing
// it, raising one or both arms, rotating up to about +-60 degrees, bending and stretching.
BodyPose Paper000User(int f, double distance_m, double phase) {
  const double t = f / kFps + phase;
  BodyPose p = StandingPose(0.2 * std::sin(0.13 * t), 2.5 - distance_m,
                            DegToRad(60) * std::sin(2 * common::kPi * t / 12.0));
  p[Dof::kLShoulderFlexion] = DegToRad(80) * (1 + std::sin(0.9 * t));
  p[Dof::kRShoulderFlexion] = DegToRad(80) * (1 + std::sin(0.6 * t + 1.0));
  p[Dof::kLElbowFlexion] = DegToRad(30) * (1 + std::sin(1.3 * t));
  p[Dof::kVl5Flexion] = DegToRad(15) * (1 + std::sin(0.35 * t + 2.0));
  return p;
}

TEST(KinectSkeletonTest, TorsoYawErrorIsNearOpenNiInPaper000Table1) {
  // Default options; 12 seeds x 20 s at distances 1.5-3.5 m. The yaw error is measured on the
  // frames with a skeleton (as Table 1 does), against the ground truth's torso yaw.
  double sum = 0, sum2 = 0;
  int n = 0, frames = 0;
  for (int s = 0; s < 12; ++s) {
    const double distance = 1.5 + 2.0 * s / 11.0;
    const Scene scene({[=](int f) { return Paper000User(f, distance, 7.0 * s); }}, 2.5);
    KinectSkeletonOptions o;
    // Registration is tested above; here every sequence is registered, as in the four
    // sequences of Table 1 whose errors were measured.
    o.unregistrable_probability = 0.0;
    KinectSkeletonModel model(o);
    for (int f = 0; f < 600; ++f) {
      ++frames;
      const auto d = model.Detect(scene.Frame(f, 100 + s));
      if (d.empty()) continue;
      const auto yaw = common::NiteTorsoYawRad(d[0]);
      if (!yaw) continue;
      const double e = std::abs(RadToDeg(common::WrapAngle(*yaw - scene.bodies.Sample(0, f).torso_yaw_rad)));
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  ASSERT_GT(n, frames / 2);
  const double mean = sum / n, stddev = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  std::printf("kinect_skeleton torso yaw error on paper-000-like scenes: mean %.2f deg, std %.2f deg, "
              "%d of %d frames (DP %.1f %%)\n", mean, stddev, n, frames, 100.0 * n / frames);
  // Table 1 (OpenNI): mean 10.15, std 7.48 deg, averaged over 4 sequences whose own means
  // range 7.9-12.3 and stds 6.1-8.4. The final tuning runs on rendered scenes in the harness;
  // on these synthetic bodies the figures must land within that per-sequence spread widened
  // by 1.5 deg for the sampling error of 12 correlated 20-s sequences.
  EXPECT_GT(mean, 7.9 - 1.5);
  EXPECT_LT(mean, 12.3 + 1.5);
  EXPECT_GT(stddev, 6.1 - 1.5);
  EXPECT_LT(stddev, 8.4 + 1.5);
}

}  // namespace
}  // namespace posebench::sim
