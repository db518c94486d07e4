// The reference estimators on real rendered frames (sim::World: the avatar, the furnished room,
// Kinect noise). Ground truth is read here, in the test only; the estimators see observations.
// The bounds are loose on purpose: they hold what the method measurably does (numbers in the
// comments, from this renderer) with room for renderer and noise changes, and catch a broken
// sign, frame or segmentation, which show as tens of degrees or metres.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "algorithms/common/rotation.h"
#include "algorithms/floor_centroid/floor_centroid.h"
#include "algorithms/torso_pca/torso_pca.h"
#include "sim/world.h"

namespace posebench::bench {
namespace {

using common::RadToDeg;

std::unique_ptr<sim::World> MakeWorld(const std::string& yaml, const std::string& path) {
  sim::Scenario scenario;
  std::string error;
  const bool parsed = yaml.empty() ? sim::LoadScenario(path, &scenario, &error)
                                   : sim::ParseScenario(yaml, path, &scenario, &error);
  EXPECT_TRUE(parsed) << error;
  if (!parsed) return nullptr;
  auto world = sim::World::Create(scenario, sim::WorldOptions{}, &error);
  EXPECT_TRUE(world) << error;
  return world;
}

struct Figures {
  int frames = 0;
  int torso_valid = 0, floor_valid = 0, posture_right = 0;
  double torso_error_sum_deg = 0.0, torso_error_max_deg = 0.0;  // over |truth| <= kTorsoRangeDeg
  int torso_scored = 0;
  double floor_error_sum_m = 0.0, floor_error_max_m = 0.0;
  // NaN when nothing was scored (and then every bound fails).
  double TorsoMeanDeg() const { return torso_scored ? torso_error_sum_deg / torso_scored : kNaN; }
  double FloorMeanM() const { return floor_valid ? floor_error_sum_m / floor_valid : kNaN; }
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
};

// Near +-90 degrees a side view cannot tell which way the person faces (the estimator reports
// the hemisphere facing the camera), so torso errors are scored within +-80 degrees.
constexpr double kTorsoRangeDeg = 80.0;

// Runs both estimators over every `step`-th frame and scores them against the first person.
Figures RunEstimators(sim::World* world, int step) {
  torso_pca::TorsoPcaEstimator torso{torso_pca::TorsoPcaEstimator::Options{}};
  floor_centroid::FloorCentroidEstimator floor{floor_centroid::FloorCentroidEstimator::Options{}};
  Figures f;
  sim::WorldFrame frame;
  common::Observation observation;
  for (int i = 0; i < world->NumFrames(); i += step) {
    world->RenderFrame(i, &frame);
    sim::ObservationOf(frame, &observation);
    const sim::PersonTruth& truth = frame.people.front();
    ++f.frames;
    const common::Estimate t = torso.Process(observation);
    if (t.valid) {
      ++f.torso_valid;
      const double truth_rad = truth.views[t.people.at(0).camera_index].torso_yaw_rad;
      if (std::abs(RadToDeg(truth_rad)) <= kTorsoRangeDeg) {
        const double e = RadToDeg(std::abs(common::WrapAngle(*t.people.at(0).torso_yaw_rad - truth_rad)));
        f.torso_error_sum_deg += e;
        f.torso_error_max_deg = std::max(f.torso_error_max_deg, e);
        ++f.torso_scored;
      }
    }
    const common::Estimate p = floor.Process(observation);
    if (p.valid) {
      ++f.floor_valid;
      const Eigen::Vector2d xz(p.people.at(0).floor_position_world_m->x(), p.people.at(0).floor_position_world_m->z());
      const double e = (xz - truth.floor_xz_m).norm();
      f.floor_error_sum_m += e;
      f.floor_error_max_m = std::max(f.floor_error_max_m, e);
      f.posture_right += *p.people.at(0).posture == truth.posture;
    }
  }
  return f;
}

// The figures, in the test's XML output (--gtest_output=xml), for comparing runs.
void Record(const Figures& f) {
  ::testing::Test::RecordProperty("frames", f.frames);
  ::testing::Test::RecordProperty("torso_valid", f.torso_valid);
  ::testing::Test::RecordProperty("torso_mean_error_deg", std::to_string(f.TorsoMeanDeg()));
  ::testing::Test::RecordProperty("torso_max_error_deg", std::to_string(f.torso_error_max_deg));
  ::testing::Test::RecordProperty("floor_valid", f.floor_valid);
  ::testing::Test::RecordProperty("floor_mean_error_m", std::to_string(f.FloorMeanM()));
  ::testing::Test::RecordProperty("floor_max_error_m", std::to_string(f.floor_error_max_m));
  ::testing::Test::RecordProperty("posture_right", f.posture_right);
}

TEST(ReferenceAccuracyTest, PersonTurningThroughPlusMinus90FacingTheCamera) {
  // The shortest avatar, a little off the camera's axis, turns from -90 to +90 degrees in
  // 45-degree steps (the turn_in_place clip), stepping as it turns.
  const auto world = MakeWorld(R"(
name: reference_turn
fps: 15
frames: 110
seed: 7
people:
  - preset: female_p05
    start: {x_m: 0.3, z_m: -0.5, yaw_deg: -90}
    motion:
      - {clip: turn_in_place, side: left}
cameras:
  - {name: kinect, model: kinect_v1, position_m: [0.0, 1.1, 2.6], look_at_m: [0.0, 1.0, 0.0]}
)",
                               "reference_turn.yaml");
  ASSERT_TRUE(world);
  const Figures f = RunEstimators(world.get(), 1);
  Record(f);
  // Found in every frame: one person in an empty room.
  EXPECT_EQ(f.torso_valid, f.frames);
  EXPECT_EQ(f.floor_valid, f.frames);
  EXPECT_GE(f.torso_scored, 80);  // 86 of the 110 frames are within +-80 degrees
  // Measured: mean 2.0 degrees; worst 15 degrees, at 70 to 80 degrees, where the torso's side
  // shows and pulls the principal axis towards the line of sight (TorsoPcaTest's thick box).
  EXPECT_LT(f.TorsoMeanDeg(), 5.0);
  EXPECT_LT(f.torso_error_max_deg, 25.0);
  // Measured: mean 0.07 m, worst 0.13 m, side-on (the visible surface's centroid lies in
  // front of the body's axis, towards the camera).
  EXPECT_LT(f.FloorMeanM(), 0.15);
  EXPECT_LT(f.floor_error_max_m, 0.25);
  EXPECT_EQ(f.posture_right, f.frames);
}

TEST(ReferenceAccuracyTest, LivingRoomWithTwoPeopleFurnitureAndACupboard) {
  // scenarios/living_room.yaml: the first person (scored) sits down on a chair near the
  // camera; a second walks past a cupboard further back; a table with bottles and a cup.
  const auto world =
      MakeWorld("", std::string(POSEBENCH_SOURCE_DIR) + "/scenarios/living_room.yaml");
  ASSERT_TRUE(world);
  const Figures f = RunEstimators(world.get(), 2);
  Record(f);
  EXPECT_EQ(f.floor_valid, f.frames);
  // Measured: mean 1.0 degree (she faces the camera throughout).
  EXPECT_LT(f.TorsoMeanDeg(), 5.0);
  // Measured: mean 0.17 m, worst 0.32 m while sitting down: the truth is the pelvis, which
  // goes back over the seat, while the visible surface is the thighs and knees in front.
  EXPECT_LT(f.FloorMeanM(), 0.25);
  EXPECT_LT(f.floor_error_max_m, 0.45);
  // Measured: 43 of 45 frames; the two misses are in the middle of sitting down, where the
  // truth (the pelvis below 0.8 of its standing height) and the top height cross their
  // thresholds at different moments.
  EXPECT_GE(f.posture_right, f.frames - 5);
}

TEST(ReferenceAccuracyTest, LyingPerson) {
  // The tallest avatar lying on the floor with an arm out, a robot camera pitched down.
  const auto world = MakeWorld(R"(
name: reference_lie
fps: 15
frames: 10
seed: 8
people:
  - preset: male_p95
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 90}
    motion: [{clip: lie_arm_out}]
props:
  - {kind: table, position_m: [1.8, 0, -1.6], yaw_deg: 20}
cameras:
  - {name: kinect, model: kinect_v1, rig: robot, robot_xz_m: [0.0, 2.8], robot_yaw_deg: 180,
     height_m: 1.1, pitch_deg: 20}
)",
                               "reference_lie.yaml");
  ASSERT_TRUE(world);
  const Figures f = RunEstimators(world.get(), 1);
  Record(f);
  EXPECT_EQ(f.floor_valid, f.frames);
  EXPECT_EQ(f.posture_right, f.frames);
  // Measured: 0.16 m (the body's upper surface seen from above is centred on it; the arm out
  // pulls the centroid sideways).
  EXPECT_LT(f.FloorMeanM(), 0.25);
}

}  // namespace
}  // namespace posebench::bench
