// The world's detectors (CameraSpec::detectors): World::RenderExact fills
// CameraFrame::detections for the cameras that declare them, ObservationOf passes them on.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/sequence/sequence_writer.h"
#include "sim/sequence/sha256.h"
#include "sim/world.h"

namespace posebench::sim {
namespace {

// A waving person and a coat-stand-sized prop; camera 'kin' has both detectors (NiTE set to
// register at once), 'plain' none, 'fish' OpenPose on a fish-eye (where the person is
// about 30 px tall).
constexpr const char* kScene = R"(
name: detectors_world
fps: 10
frames: 4
seed: 5
room: {floor: true, walls: false, clutter: false}
people:
  - preset: default
    motion: [{clip: wave, side: right, duration_s: 2}]
props:
  - {kind: table, position_m: [1.0, 0, -0.6]}
cameras:
  - name: kin
    model: pinhole
    width_px: 160
    height_px: 120
    hfov_deg: 60
    position_m: [0, 1.2, 3]
    look_at_m: [0, 1, 0]
    detectors:
      - {name: kinect_skeleton, acquisition_s: 0, registration_success_probability: 1, unregistrable_probability: 0}
      - openpose_body25
  - {name: plain, model: pinhole, width_px: 160, height_px: 120, hfov_deg: 60,
     position_m: [0.5, 1.2, 3], look_at_m: [0, 1, 0]}
  - {name: fish, model: fisheye, width_px: 160, height_px: 160, fov_deg: 185,
     position_m: [-0.5, 1.3, 2.5], look_at_m: [0, 1, 0],
     detectors: [{name: openpose_body25, min_person_size_px: 24}]}
)";

std::unique_ptr<World> MakeWorld() {
  Scenario s;
  std::string error;
  EXPECT_TRUE(ParseScenario(kScene, "detectors_world.yaml", &s, &error)) << error;
  auto world = World::Create(s, WorldOptions{}, &error);
  EXPECT_TRUE(world) << error;
  return world;
}

std::string DetectionsHash(const common::Detections& d) {
  Sha256 sha;
  HashDetections(d, &sha);
  return sha.HexDigest();
}

TEST(WorldDetectorsTest, OnlyDeclaredCamerasDetect) {
  auto world = MakeWorld();
  ASSERT_TRUE(world);
  WorldFrame frame;
  for (int i = 0; i < world->NumFrames(); ++i) {
    world->RenderFrame(i, &frame);
    ASSERT_EQ(frame.cameras.size(), 3u);
    const common::Detections& kin = frame.cameras[0].detections;
    ASSERT_TRUE(kin.kinect_skeleton && kin.openpose_body25) << "frame " << i;
    EXPECT_FALSE(frame.cameras[1].detections.kinect_skeleton);
    EXPECT_FALSE(frame.cameras[1].detections.openpose_body25);
    EXPECT_FALSE(frame.cameras[2].detections.kinect_skeleton);
    ASSERT_TRUE(frame.cameras[2].detections.openpose_body25);
    // The person stands 3 m in front of 'kin': NiTE registers at once, OpenPose sees them.
    ASSERT_EQ(kin.kinect_skeleton->size(), 1u) << "frame " << i;
    EXPECT_EQ(kin.kinect_skeleton->front().user_id, 1);
    const Eigen::Vector3d torso = kin.kinect_skeleton->front().joints_camera_m[common::Index(common::NiteJoint::kTorso)];
    EXPECT_NEAR(torso.z(), 3.0, 0.4) << "frame " << i;
    EXPECT_GE(kin.openpose_body25->size(), 1u) << "frame " << i;
    EXPECT_GE(frame.cameras[2].detections.openpose_body25->size(), 1u) << "frame " << i;

    common::Observation o;
    ObservationOf(frame, &o);
    for (std::size_t c = 0; c < frame.cameras.size(); ++c) {
      EXPECT_EQ(DetectionsHash(o.cameras[c].detections), DetectionsHash(frame.cameras[c].detections));
    }
  }
}

TEST(WorldDetectorsTest, AFrameAloneDetectsAsInTheSequence) {
  auto sequence = MakeWorld();
  ASSERT_TRUE(sequence);
  WorldFrame frame;
  std::vector<std::vector<std::string>> hashes;
  for (int i = 0; i < sequence->NumFrames(); ++i) {
    sequence->RenderFrame(i, &frame);
    hashes.emplace_back();
    for (const CameraFrame& c : frame.cameras) hashes.back().push_back(DetectionsHash(c.detections));
  }
  // Each frame on a fresh world, and backwards on one world (the Kinect model's memo must not
  // let the order of calls matter); RenderExact alone detects too.
  auto backwards = MakeWorld();
  for (int i = sequence->NumFrames() - 1; i >= 0; --i) {
    auto alone = MakeWorld();
    WorldFrame a, b;
    alone->RenderFrame(i, &a);
    backwards->RenderExact(i, &b);
    for (std::size_t c = 0; c < a.cameras.size(); ++c) {
      EXPECT_EQ(DetectionsHash(a.cameras[c].detections), hashes[i][c]) << "frame " << i << " camera " << c;
      EXPECT_EQ(DetectionsHash(b.cameras[c].detections), hashes[i][c]) << "frame " << i << " camera " << c;
    }
  }
}

TEST(WorldDetectorsTest, WithoutDetectorsTheObservationHashIsTheImagesAlone) {
  auto world = MakeWorld();
  ASSERT_TRUE(world);
  WorldFrame frame;
  world->RenderFrame(0, &frame);
  for (CameraFrame& c : frame.cameras) c.detections = common::Detections{};
  Sha256 a, b;
  HashFrameObservation(frame, &a);
  for (const CameraFrame& c : frame.cameras) HashCameraObservation(c.bgr, c.depth_m, &b);
  EXPECT_EQ(a.HexDigest(), b.HexDigest());
}

}  // namespace
}  // namespace posebench::sim
