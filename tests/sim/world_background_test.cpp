// World::RenderBackground: the scene without its people, through the cameras' noise models.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "sim/scenario/scenario.h"
#include "sim/sequence/sha256.h"
#include "sim/world.h"

namespace posebench::sim {
namespace {

// A person in front of a table, both in view; noise on, shadows off (so that, away from the
// person, the empty scene's exact colour is the frame's).
std::string Scene(const std::string& camera_extra) {
  return R"(
name: background_test
fps: 10
frames: 3
seed: 4
room: {floor: true, walls: true, clutter: true, size_m: [6, 3, 6]}
light: {shadows: false}
people:
  - preset: default
    motion: [{clip: wave, side: right, duration_s: 2}]
props:
  - {kind: table, position_m: [0.9, 0, -0.6]}
cameras:
  - name: cam
    model: pinhole
    width_px: 160
    height_px: 120
    hfov_deg: 70
    position_m: [0.3, 1.3, 2.6]
    look_at_m: [0.2, 0.9, 0]
)" + camera_extra;
}

std::unique_ptr<World> MakeWorld(const std::string& yaml) {
  Scenario s;
  std::string error;
  EXPECT_TRUE(ParseScenario(yaml, "background_test.yaml", &s, &error)) << error;
  auto world = World::Create(s, WorldOptions{}, &error);
  EXPECT_TRUE(world) << error;
  return world;
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  return a.empty() || cv::norm(a, b, cv::NORM_INF) == 0.0;
}

std::string HashFrames(World* world) {
  Sha256 sha;
  WorldFrame f;
  for (int i = 0; i < world->NumFrames(); ++i) {
    world->RenderFrame(i, &f);
    for (const auto& c : f.cameras) {
      for (const cv::Mat* m : {&c.bgr, &c.depth_m, &c.exact.depth_m, &c.exact.part_id, &c.exact.person_id}) {
        if (!m->empty()) sha.Update(m->data, m->total() * m->elemSize());
      }
    }
  }
  return sha.HexDigest();
}

// Share of the pixels where mask is set whose values are equal in a and b.
double EqualShare(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  if (diff.channels() > 1) cv::transform(diff, diff, cv::Matx<float, 1, 3>(1, 1, 1));
  cv::Mat equal = (diff == 0) & mask;
  return static_cast<double>(cv::countNonZero(equal)) / std::max(1, cv::countNonZero(mask));
}

TEST(WorldBackgroundTest, TheEmptySceneHasThePropsButNoPeople) {
  auto world = MakeWorld(Scene("    background_frames: 2\n"));
  ASSERT_TRUE(world);
  ASSERT_EQ(world->NumBackgroundFrames(0), 2);
  EXPECT_EQ(world->NumBackgroundFrames(1), 0);
  CameraFrame bg;
  world->RenderBackground(0, 0, &bg);
  WorldFrame frame0;
  world->RenderFrame(0, &frame0);
  const CameraFrame& f = frame0.cameras[0];

  EXPECT_EQ(bg.name, "cam");
  EXPECT_TRUE(bg.T_world_camera.matrix() == f.T_world_camera.matrix());
  EXPECT_EQ(cv::countNonZero(bg.exact.person_id), 0);
  EXPECT_EQ(cv::countNonZero(bg.exact.part_id), 0);
  const cv::Mat person = f.exact.person_id != 0, room = f.exact.person_id == 0;
  ASSERT_GT(cv::countNonZero(person), 100);  // the person is in view in frame 0
  // Away from the person, the empty scene is frame 0's: the same props, room and light.
  EXPECT_EQ(EqualShare(bg.exact.depth_m, f.exact.depth_m, room), 1.0);
  EXPECT_EQ(EqualShare(bg.exact.bgr, f.exact.bgr, room), 1.0);
  // Where the person stood, the room behind is seen: farther, never nearer.
  cv::Mat nearer = (bg.exact.depth_m < f.exact.depth_m) & person;
  EXPECT_EQ(cv::countNonZero(nearer), 0);
  EXPECT_EQ(EqualShare(bg.exact.depth_m, f.exact.depth_m, person), 0.0);
  // The observation went through the sensor: noise on colour and depth.
  ASSERT_FALSE(bg.depth_m.empty());
  EXPECT_FALSE(SameBytes(bg.bgr, bg.exact.bgr));
  EXPECT_FALSE(SameBytes(bg.depth_m, bg.exact.depth_m));
}

TEST(WorldBackgroundTest, EveryBackgroundFrameHasItsOwnNoise) {
  auto world = MakeWorld(Scene("    background_frames: 3\n"));
  ASSERT_TRUE(world);
  CameraFrame b0, b1;
  world->RenderBackground(0, 0, &b0);
  world->RenderBackground(0, 1, &b1);
  WorldFrame frame0;
  world->RenderFrame(0, &frame0);
  const CameraFrame& f = frame0.cameras[0];
  const cv::Mat all(b0.bgr.size(), CV_8U, cv::Scalar(255));
  const cv::Mat room = f.exact.person_id == 0;
  const cv::Mat measured = (b0.depth_m > 0) & (b1.depth_m > 0);
  // The same exact image, different noise. One stream would make every pixel equal; two leave
  // most colour pixels apart, and the quantised depth about half (disparity steps are coarse).
  ASSERT_TRUE(SameBytes(b0.exact.bgr, b1.exact.bgr));
  EXPECT_LT(EqualShare(b0.bgr, b1.bgr, all), 0.5);
  EXPECT_LT(EqualShare(b0.depth_m, b1.depth_m, measured), 0.8);
  // Nor is it frame 0's stream: where frame 0 sees the same exact room, its noise differs.
  EXPECT_LT(EqualShare(b0.bgr, f.bgr, room), 0.5);
  const cv::Mat room_measured = room & (b0.depth_m > 0) & (f.depth_m > 0);
  EXPECT_LT(EqualShare(b0.depth_m, f.depth_m, room_measured), 0.8);
}

TEST(WorldBackgroundTest, RendersAreByteIdenticalRunToRunAndInAnyOrder) {
  auto a = MakeWorld(Scene("    background_frames: 3\n"));
  auto b = MakeWorld(Scene("    background_frames: 3\n"));
  ASSERT_TRUE(a && b);
  CameraFrame fa, fb;
  WorldFrame scratch;
  b->RenderFrame(2, &scratch);  // b renders a frame first and the frames backwards
  for (int k = 0; k < 3; ++k) {
    a->RenderBackground(0, k, &fa);
    b->RenderBackground(0, 2 - k, &fb);
    CameraFrame again;
    b->RenderBackground(0, k, &again);
    EXPECT_TRUE(SameBytes(fa.bgr, again.bgr)) << k;
    EXPECT_TRUE(SameBytes(fa.depth_m, again.depth_m)) << k;
    EXPECT_TRUE(SameBytes(fa.exact.bgr, again.exact.bgr)) << k;
  }
  common::Background ba, bb;
  BackgroundOf(a.get(), &ba);
  BackgroundOf(b.get(), &bb);
  ASSERT_EQ(ba.cameras.size(), 1u);
  ASSERT_EQ(ba.cameras[0].size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(SameBytes(ba.cameras[0][k].bgr, bb.cameras[0][k].bgr)) << k;
    EXPECT_TRUE(SameBytes(ba.cameras[0][k].depth_m, bb.cameras[0][k].depth_m)) << k;
  }
  // Each frame owns its images.
  EXPECT_NE(ba.cameras[0][0].bgr.data, ba.cameras[0][1].bgr.data);
}

TEST(WorldBackgroundTest, TheSequenceFramesDoNotChange) {
  auto absent = MakeWorld(Scene(""));
  auto zero = MakeWorld(Scene("    background_frames: 0\n"));
  auto three = MakeWorld(Scene("    background_frames: 3\n"));
  ASSERT_TRUE(absent && zero && three);
  common::Background none;
  BackgroundOf(zero.get(), &none);
  EXPECT_TRUE(none.cameras.empty());
  common::Background background;
  BackgroundOf(three.get(), &background);  // rendered before the sequence, as the runner does
  ASSERT_EQ(background.cameras.size(), 1u);
  const std::string expected = HashFrames(absent.get());
  EXPECT_EQ(HashFrames(zero.get()), expected);
  EXPECT_EQ(HashFrames(three.get()), expected);
}

}  // namespace
}  // namespace posebench::sim
