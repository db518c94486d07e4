// World's bottles: the object-id image and ObjectTruth (box and count of the visible pixels,
// people and props in front honoured), props put out after the empty scene, and a bottle that
// lift_bottle carries rigidly in the hand and puts back.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "sim/avatar/avatar.h"
#include "sim/avatar/avatar_preset.h"
#include "sim/scenario/scenario.h"
#include "sim/world.h"

namespace posebench::sim {
namespace {

// A bar-like table before a person at the origin facing +Z (and the camera, which looks at her
// over the table); props[1] on the table, put out after the empty scene and, optionally,
// lifted by her right hand; props[2] behind her, partly hidden by her.
std::string Scene(bool person, bool lift, const std::string& frames = "60") {
  std::string yaml = R"(
name: objects_test
fps: 10
frames: )" + frames + R"(
seed: 3
light: {shadows: false}
)";
  if (person) {
    yaml += R"(people:
  - preset: default
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    motion:
      - {clip: stand, duration_s: 0.5}
)";
    if (lift) yaml += "      - {clip: lift_bottle, side: right, prop: 1, hold_s: 1}\n";
  }
  yaml += R"(props:
  - {kind: table, position_m: [0, 0, 1.0], params: {height_m: 1.0, size_x_m: 2.0, size_z_m: 0.5}}
  - {kind: bottle, position_m: [-0.12, 1.0, 0.78], params: {height_m: 0.30}, color_rgb: [0.1, 0.5, 0.2], in_empty_scene: false}
  - {kind: bottle, position_m: [0.0, 1.0, -0.6], params: {height_m: 0.30}, color_rgb: [0.2, 0.3, 0.8]}
cameras:
  - name: cam
    model: pinhole
    width_px: 320
    height_px: 240
    hfov_deg: 70
    position_m: [0.0, 1.4, 2.6]
    look_at_m: [0.0, 1.1, 0.0]
    background_frames: 1
    sensor: {rgb_noise: false, depth_noise: false}
)";
  return yaml;
}

std::unique_ptr<World> MakeWorld(const std::string& yaml, Scenario* scenario = nullptr) {
  Scenario s;
  std::string error;
  EXPECT_TRUE(ParseScenario(yaml, "objects_test.yaml", &s, &error)) << error;
  auto world = World::Create(s, WorldOptions{}, &error);
  EXPECT_TRUE(world) << error;
  if (scenario) *scenario = s;
  return world;
}

int CountLabel(const cv::Mat& labels, int id) {
  return cv::countNonZero(labels == id);
}

TEST(WorldObjectsTest, BottlesHaveIdsBoxesAndCountsOfTheirVisiblePixels) {
  auto world = MakeWorld(Scene(false, false, "1"));
  ASSERT_TRUE(world);
  WorldFrame f;
  world->RenderFrame(0, &f);
  ASSERT_EQ(f.objects.size(), 2u);
  EXPECT_EQ(f.objects[0].object_id, 1);
  EXPECT_EQ(f.objects[0].prop_index, 1);
  EXPECT_FALSE(f.objects[0].in_empty_scene);
  EXPECT_EQ(f.objects[1].object_id, 2);
  EXPECT_TRUE(f.objects[1].in_empty_scene);
  const CameraFrame& cam = f.cameras[0];
  ASSERT_EQ(cam.exact.object_id.type(), CV_8U);
  // The table is no object; the bottles' pixels carry their ids.
  for (const ObjectTruth& o : f.objects) {
    EXPECT_EQ(o.held_by, 0);
    const ObjectView& v = o.views[0];
    EXPECT_EQ(v.visible_pixels, CountLabel(cam.exact.object_id, o.object_id));
    EXPECT_GT(v.visible_pixels, 50);
    // The box against the bottle's projected geometry: the extent of points on its surface
    // (body radius, base to cap), to within a pixel and a half.
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    const Eigen::Isometry3d T_camera_world = cam.T_world_camera.inverse();
    for (int k = 0; k < 64; ++k) {
      const double a = 2.0 * 3.141592653589793 * k / 64.0;
      for (const double y : {0.0, 0.3}) {
        const double r = y == 0.0 ? 0.035 : 0.46 * 0.035;  // the base, and the cap's top
        const Eigen::Vector3d p_world = o.T_world_object * Eigen::Vector3d(r * std::cos(a), y, r * std::sin(a));
        const auto px = common::Project(cam.model, T_camera_world * p_world);
        ASSERT_TRUE(px);
        x0 = std::min(x0, px->x());
        x1 = std::max(x1, px->x());
        y0 = std::min(y0, px->y());
        y1 = std::max(y1, px->y());
      }
    }
    // The widest part of the body (radius 0.035 from 4 % to 60 % of the height) for x.
    for (int k = 0; k < 64; ++k) {
      const double a = 2.0 * 3.141592653589793 * k / 64.0;
      for (const double y : {0.02, 0.18}) {
        const Eigen::Vector3d p_world = o.T_world_object * Eigen::Vector3d(0.035 * std::cos(a), y, 0.035 * std::sin(a));
        const auto px = common::Project(cam.model, T_camera_world * p_world);
        ASSERT_TRUE(px);
        x0 = std::min(x0, px->x());
        x1 = std::max(x1, px->x());
      }
    }
    EXPECT_NEAR(v.box.x, x0, 1.5) << o.object_id;
    EXPECT_NEAR(v.box.x + v.box.width - 1, x1, 1.5) << o.object_id;
    EXPECT_NEAR(v.box.y, y0, 1.5) << o.object_id;
    // The base's front edge may sit just below the table top's edge: the bottom only bounds.
    EXPECT_LE(v.box.y + v.box.height - 1, y1 + 1.5) << o.object_id;
  }
}

TEST(WorldObjectsTest, APersonInFrontHidesPartOfABottle) {
  auto empty = MakeWorld(Scene(false, false, "1"));
  auto with_person = MakeWorld(Scene(true, false, "1"));
  ASSERT_TRUE(empty && with_person);
  WorldFrame a, b;
  empty->RenderFrame(0, &a);
  with_person->RenderFrame(0, &b);
  // props[2] stands behind the person: fewer of its pixels show, and only where nobody is.
  const ObjectView& alone = a.objects[1].views[0];
  const ObjectView& behind = b.objects[1].views[0];
  EXPECT_LT(behind.visible_pixels, alone.visible_pixels);
  const cv::Mat& ids = b.cameras[0].exact.object_id;
  const cv::Mat& person = b.cameras[0].exact.person_id;
  EXPECT_EQ(cv::countNonZero((ids == 2) & (person != 0)), 0);
  EXPECT_EQ(behind.visible_pixels, CountLabel(ids, 2));
}

TEST(WorldObjectsTest, ABottlePutOutAfterTheEmptySceneIsNotInIt) {
  auto world = MakeWorld(Scene(true, false, "1"));
  ASSERT_TRUE(world);
  CameraFrame bg;
  world->RenderBackground(0, 0, &bg);
  EXPECT_EQ(CountLabel(bg.exact.object_id, 1), 0);  // in_empty_scene: false
  EXPECT_GT(CountLabel(bg.exact.object_id, 2), 50);
  WorldFrame f;
  world->RenderFrame(0, &f);
  EXPECT_GT(CountLabel(f.cameras[0].exact.object_id, 1), 100);
}

TEST(WorldObjectsTest, ALiftedBottleFollowsTheHandRigidlyAndComesBack) {
  auto world = MakeWorld(Scene(true, true));
  ASSERT_TRUE(world);
  Avatar avatar;
  AvatarBuildSummary summary;
  std::string error;
  ASSERT_TRUE(BuildAvatar(*FindAvatarPreset("default"), AvatarMeshOptions{}, &avatar, &summary, &error)) << error;
  WorldFrame f;
  world->RenderFrame(0, &f);
  const Eigen::Isometry3d rest = f.objects[0].T_world_object;
  EXPECT_TRUE(rest.translation().isApprox(Eigen::Vector3d(-0.12, 1.0, 0.78), 1e-9));
  bool held_seen = false, back_after = false;
  std::optional<Eigen::Isometry3d> offset;  // T_wrist_bottle while held
  for (int i = 0; i < world->NumFrames(); ++i) {
    world->RenderExact(i, &f);
    const ObjectTruth& o = f.objects[0];
    EXPECT_TRUE(f.objects[1].T_world_object.translation().isApprox(Eigen::Vector3d(0.0, 1.0, -0.6), 1e-12));
    EXPECT_EQ(f.objects[1].held_by, 0);
    if (o.held_by == 0) {
      // At rest: exactly where it stood, before and after.
      EXPECT_TRUE(o.T_world_object.isApprox(rest, 1e-12)) << "frame " << i;
      if (held_seen) back_after = true;
      continue;
    }
    EXPECT_EQ(o.held_by, 1);
    held_seen = true;
    const common::SkeletonState s = common::ForwardKinematics(avatar.skeleton, f.people[0].pose);
    const Eigen::Isometry3d wrist = s.T_world_joint[common::Index(common::Joint::kRWrist)];
    const Eigen::Isometry3d now = wrist.inverse() * o.T_world_object;
    if (!offset) offset = now;
    // The held pose is the hand's pose times one grasp offset, the whole time.
    EXPECT_TRUE(now.isApprox(*offset, 1e-9)) << "frame " << i;
    EXPECT_LT((o.T_world_object.translation() - rest.translation()).norm(), 1.0);
  }
  EXPECT_TRUE(held_seen);
  EXPECT_TRUE(back_after);
  ASSERT_TRUE(offset);
  // The offset is the one at the grasp: the hand holds the bottle where it stood (the palm
  // within a hand's length of the bottle).
  EXPECT_LT(offset->translation().norm(), 0.3);
}

TEST(WorldObjectsTest, ABottleOutOfReachOrHeldTwiceIsAnError) {
  std::string yaml = Scene(true, true);
  // The bottle 1.5 m further away.
  const std::string far = [&] {
    std::string y = yaml;
    y.replace(y.find("[-0.12, 1.0, 0.78]"), 18, "[-0.12, 1.0, 2.28]");
    return y;
  }();
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario(far, "objects_test.yaml", &s, &error)) << error;
  EXPECT_FALSE(World::Create(s, WorldOptions{}, &error));
  EXPECT_NE(error.find("objects_test.yaml:"), std::string::npos) << error;
  EXPECT_NE(error.find("people[0].motion[1]: clip 'lift_bottle': prop: the bottle is out of reach"), std::string::npos) << error;
  EXPECT_NE(error.find("props[1] stands at"), std::string::npos) << error;
  // Two people grabbing the same bottle at once.
  std::string twice = yaml;
  twice.replace(twice.find("props:"), 0,
                "  - preset: default\n    start: {x_m: -0.25, z_m: 0.0, yaw_deg: 0}\n    motion:\n"
                "      - {clip: stand, duration_s: 0.6}\n      - {clip: lift_bottle, side: left, prop: 1}\n");
  ASSERT_TRUE(ParseScenario(twice, "objects_test.yaml", &s, &error)) << error;
  EXPECT_FALSE(World::Create(s, WorldOptions{}, &error));
  EXPECT_NE(error.find(".prop: props[1] is still held"), std::string::npos) << error;
}

}  // namespace
}  // namespace posebench::sim
