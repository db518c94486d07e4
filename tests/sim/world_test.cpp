#include "sim/world.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "sim/avatar/avatar.h"
#include "sim/avatar/avatar_io.h"
#include "sim/avatar/avatar_preset.h"
#include "sim/sequence/ground_truth_json.h"
#include "sim/sequence/sha256.h"
#include "sim/skinning.h"
#include "tests/testing/temp_dir.h"

namespace posebench::sim {
namespace {

using common::Index;
using common::Joint;

constexpr const char* kScenario = R"(
name: world_test
fps: 15
frames: 4
seed: 5
room: {floor: true, walls: false, clutter: false}
people:
  - preset: default
    motion: [{clip: wave, side: right, duration_s: 2}]
cameras:
  - name: cam
    model: pinhole
    width_px: 320
    height_px: 240
    hfov_deg: 55
    position_m: [0.3, 1.2, 2.6]
    look_at_m: [0.0, 1.0, 0.0]
    sensor: {depth_noise: false, rgb_noise: false}
)";

std::unique_ptr<World> MakeWorld(const std::string& yaml, GlBackend backend, std::string* error) {
  Scenario s;
  if (!ParseScenario(yaml, "world_test.yaml", &s, error)) return nullptr;
  WorldOptions o;
  o.renderer.backend = backend;
  return World::Create(s, o, error);
}

std::string HashFrames(World* world) {
  Sha256 sha;
  WorldFrame f;
  for (int i = 0; i < world->NumFrames(); ++i) {
    world->RenderFrame(i, &f);
    for (const auto& c : f.cameras) {
      for (const cv::Mat* m : {&c.bgr, &c.depth_m, &c.exact.part_id, &c.exact.person_id}) {
        if (!m->empty()) sha.Update(m->data, m->total() * m->elemSize());
      }
    }
    sha.Update(FrameTruthToJson(f).dump());
  }
  return sha.HexDigest();
}

// Möller-Trumbore: the nearest hit along a ray, or infinity.
double RayMesh(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const std::vector<Eigen::Vector3f>& p,
               const std::vector<std::uint32_t>& idx) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
    const Eigen::Vector3d a = p[idx[t]].cast<double>(), b = p[idx[t + 1]].cast<double>(),
                          c = p[idx[t + 2]].cast<double>();
    const Eigen::Vector3d e1 = b - a, e2 = c - a, h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double dist = e2.dot(q) / det;
    if (dist > 1e-6 && dist < best) best = dist;
  }
  return best;
}

TEST(WorldTest, SameScenarioTwiceGivesIdenticalFramesAndTruth) {
  std::string error;
  auto a = MakeWorld(kScenario, GlBackend::kAuto, &error);
  ASSERT_TRUE(a) << error;
  auto b = MakeWorld(kScenario, GlBackend::kAuto, &error);
  ASSERT_TRUE(b) << error;
  EXPECT_EQ(HashFrames(a.get()), HashFrames(b.get()));
}

// posebench run renders frame i + 1 while another thread applies frame i's sensor noise: the
// two halves give RenderFrame's bytes, whatever order the frames' noise is applied in.
TEST(WorldTest, RenderExactThenApplySensorsEqualsRenderFrameInAnyOrder) {
  std::string noisy = kScenario;
  const std::string quiet = "sensor: {depth_noise: false, rgb_noise: false}";
  noisy.replace(noisy.find(quiet), quiet.size(), "sensor: {depth_noise: true, rgb_noise: true}");
  std::string error;
  auto whole = MakeWorld(noisy, GlBackend::kAuto, &error);
  ASSERT_TRUE(whole) << error;
  auto split = MakeWorld(noisy, GlBackend::kAuto, &error);
  ASSERT_TRUE(split) << error;
  WorldFrame reference[2], halves[2];
  for (int i = 0; i < 2; ++i) whole->RenderFrame(i, &reference[i]);
  split->RenderExact(0, &halves[0]);
  split->RenderExact(1, &halves[1]);
  EXPECT_TRUE(halves[1].cameras[0].bgr.empty());  // no sensor images before ApplySensors
  split->ApplySensors(&halves[1]);
  split->ApplySensors(&halves[0]);
  for (int i = 0; i < 2; ++i) {
    const CameraFrame& a = reference[i].cameras[0];
    const CameraFrame& b = halves[i].cameras[0];
    ASSERT_EQ(a.bgr.size(), b.bgr.size());
    EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0) << "frame " << i;
    ASSERT_EQ(a.depth_m.size(), b.depth_m.size());
    EXPECT_EQ(std::memcmp(a.depth_m.data, b.depth_m.data, a.depth_m.total() * sizeof(float)), 0)
        << "frame " << i;
    EXPECT_EQ(FrameTruthToJson(reference[i]).dump(), FrameTruthToJson(halves[i]).dump());
    // The noise really is on: the sensor images differ from the exact ones.
    EXPECT_GT(cv::norm(b.bgr, b.exact.bgr, cv::NORM_INF), 0);
  }
}

TEST(WorldTest, EglAndOsMesaGiveByteIdenticalFrames) {
  std::string error;
  auto egl = MakeWorld(kScenario, GlBackend::kEgl, &error);
  if (!egl) GTEST_SKIP() << "EGL unavailable: " << error;
  auto osmesa = MakeWorld(kScenario, GlBackend::kOsMesa, &error);
  if (!osmesa) GTEST_SKIP() << "OSMesa unavailable: " << error;
  EXPECT_EQ(HashFrames(egl.get()), HashFrames(osmesa.get()));
}

TEST(WorldTest, RenderedDepthAtJointPixelsEqualsRayCastSurfaceDepth) {
  std::string error;
  auto world = MakeWorld(kScenario, GlBackend::kAuto, &error);
  ASSERT_TRUE(world) << error;
  WorldFrame f;
  world->RenderFrame(2, &f);
  ASSERT_EQ(f.people.size(), 1u);
  const CameraFrame& cam = f.cameras[0];
  const auto& pinhole = std::get<common::PinholeCamera>(cam.model);

  // Independent surface: the same avatar skinned on the CPU and ray-cast.
  const AvatarPreset* preset = FindAvatarPreset("default");
  ASSERT_NE(preset, nullptr);
  Avatar avatar;
  AvatarBuildSummary summary;
  ASSERT_TRUE(BuildAvatar(*preset, AvatarMeshOptions{}, &avatar, &summary, &error)) << error;
  const common::SkeletonState state = common::ForwardKinematics(avatar.skeleton, f.people[0].pose);
  const SkinningMatrices m = ComputeSkinningMatrices(avatar.skeleton, avatar.rest_root_height_m, state);
  std::vector<Eigen::Vector3f> positions, normals;
  SkinMesh(avatar.mesh, m, &positions, &normals);

  int checked = 0;
  for (Joint j : {Joint::kHumanoidRoot, Joint::kVl5, Joint::kVc7, Joint::kSkullbase, Joint::kLHip,
                  Joint::kRHip, Joint::kLKnee, Joint::kRKnee, Joint::kLShoulder}) {
    const PersonView& v = f.people[0].views[0];
    if (!v.visible[Index(j)]) continue;
    const int u = static_cast<int>(std::lround(v.joints_px[Index(j)].x()));
    const int r = static_cast<int>(std::lround(v.joints_px[Index(j)].y()));
    // Only pixels well inside the person: at a silhouette edge one pixel can belong to either side.
    bool interior = true;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) interior &= cam.exact.person_id.at<std::uint8_t>(r + dy, u + dx) == 1;
    if (!interior) continue;
    const Eigen::Vector3d ray_cam = pinhole.Unproject(Eigen::Vector2d(u, r));
    const Eigen::Vector3d o = cam.T_world_camera.translation();
    const Eigen::Vector3d d = (cam.T_world_camera.linear() * ray_cam).normalized();
    const double dist = RayMesh(o, d, positions, avatar.mesh.indices);
    ASSERT_TRUE(std::isfinite(dist)) << common::JointName(j);
    const double expected_z = dist * d.dot(cam.T_world_camera.linear().col(2));
    // 1 mm, as the issue asks; float32 depth and vertex positions are good to ~0.05 mm here.
    EXPECT_NEAR(cam.exact.depth_m.at<float>(r, u), expected_z, 1e-3) << common::JointName(j);
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(WorldTest, LabelMasksAgreeWithProjectedJoints) {
  std::string error;
  auto world = MakeWorld(kScenario, GlBackend::kAuto, &error);
  ASSERT_TRUE(world) << error;
  WorldFrame f;
  world->RenderFrame(0, &f);
  const CameraFrame& cam = f.cameras[0];
  const PersonTruth& p = f.people[0];
  const PersonView& v = p.views[0];
  int visible = 0;
  for (int j = 0; j < common::kNumJoints; ++j) {
    if (!v.visible[j]) continue;
    ++visible;
    const int u = static_cast<int>(std::lround(v.joints_px[j].x()));
    const int r = static_cast<int>(std::lround(v.joints_px[j].y()));
    // Within a pixel of a visible joint the person's own label must appear.
    bool found = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) found |= cam.exact.person_id.at<std::uint8_t>(r + dy, u + dx) == 1;
    EXPECT_TRUE(found) << common::JointName(static_cast<Joint>(j));
  }
  EXPECT_GE(visible, 12);  // standing, facing the camera
  // Mid-shank and mid-thigh pixels carry their segment's part id.
  const auto mid_label = [&](Joint a, Joint b) {
    const Eigen::Vector3d mid = 0.5 * (p.joints_world_m[Index(a)] + p.joints_world_m[Index(b)]);
    const auto uv = common::Project(cam.model, cam.T_world_camera.inverse() * mid);
    return cam.exact.part_id.at<std::uint8_t>(static_cast<int>(std::lround(uv->y())),
                                              static_cast<int>(std::lround(uv->x())));
  };
  EXPECT_EQ(mid_label(Joint::kLKnee, Joint::kLAnkle), Index(common::Segment::kLLowerLeg));
  EXPECT_EQ(mid_label(Joint::kRHip, Joint::kRKnee), Index(common::Segment::kRUpperLeg));
  EXPECT_GT(v.mask_pixels, 1000);
  EXPECT_GT(v.face_box.area(), 0);  // facing the camera
  EXPECT_EQ(p.posture, Posture::kStanding);
  EXPECT_NEAR(v.torso_yaw_rad, 0.0, 0.2);  // facing a camera 0.3 m to the side at 2.6 m
}

TEST(WorldTest, UnknownPresetClipAndPropAreNamedWithTheirLine) {
  std::string error;
  EXPECT_FALSE(MakeWorld("people:\n  - preset: giant\n", GlBackend::kAuto, &error));
  EXPECT_NE(error.find("world_test.yaml:2"), std::string::npos) << error;
  EXPECT_NE(error.find("'giant'"), std::string::npos) << error;
  EXPECT_FALSE(MakeWorld("people:\n  - motion:\n      - {clip: moonwalk}\n", GlBackend::kAuto, &error));
  EXPECT_NE(error.find("world_test.yaml:3"), std::string::npos) << error;
  EXPECT_NE(error.find("moonwalk"), std::string::npos) << error;
  EXPECT_FALSE(MakeWorld("props:\n  - {kind: piano}\n", GlBackend::kAuto, &error));
  EXPECT_NE(error.find("piano"), std::string::npos) << error;
}

}  // namespace
}  // namespace posebench::sim

namespace posebench::sim {
namespace {

TEST(WorldTest, PersonFromAnExportedGltfRendersLikeThePreset) {
  const AvatarPreset* preset = FindAvatarPreset("female_p50");
  ASSERT_NE(preset, nullptr);
  Avatar avatar;
  AvatarBuildSummary summary;
  std::string error;
  ASSERT_TRUE(BuildAvatar(*preset, AvatarMeshOptions{}, &avatar, &summary, &error)) << error;
  const testing::TempDir dir;
  const std::string path = (dir / "female_p50.glb").string();
  ASSERT_TRUE(SaveAvatarGltf(avatar, path, &error)) << error;
  const std::string base = std::string(kScenario).replace(std::string(kScenario).find("preset: default"),
                                                          15, "preset: female_p50");
  std::string with_file = base;
  with_file.replace(with_file.find("preset: female_p50"), 18, "preset: female_p50\n    mesh_file: " + path);
  auto from_preset = MakeWorld(base, GlBackend::kAuto, &error);
  ASSERT_TRUE(from_preset) << error;
  auto from_file = MakeWorld(with_file, GlBackend::kAuto, &error);
  ASSERT_TRUE(from_file) << error;
  WorldFrame a, b;
  from_preset->RenderFrame(1, &a);
  from_file->RenderFrame(1, &b);
  // The glTF round trip keeps positions exactly, so the person's pixels are the same.
  EXPECT_EQ(cv::countNonZero(a.cameras[0].exact.person_id != b.cameras[0].exact.person_id), 0);
  EXPECT_GT(b.people[0].views[0].mask_pixels, 1000);
}

// look: skin_rgb recolours the face and nothing else: same silhouette, same trousers.
TEST(WorldTest, ALookSkinColourChangesTheFacePixelsOnly) {
  const std::string base = kScenario;
  std::string dark = base;
  dark.replace(dark.find("preset: default"), 15, "preset: default\n    look: {skin_rgb: [0.36, 0.23, 0.15]}");
  std::string error;
  auto preset = MakeWorld(base, GlBackend::kAuto, &error);
  ASSERT_TRUE(preset) << error;
  auto looked = MakeWorld(dark, GlBackend::kAuto, &error);
  ASSERT_TRUE(looked) << error;
  WorldFrame a, b;
  preset->RenderFrame(0, &a);
  looked->RenderFrame(0, &b);
  const CameraFrame& ca = a.cameras[0];
  const CameraFrame& cb = b.cameras[0];
  EXPECT_EQ(cv::countNonZero(ca.exact.person_id != cb.exact.person_id), 0);
  const cv::Rect face = a.people[0].views[0].face_box & cv::Rect(0, 0, ca.bgr.cols, ca.bgr.rows);
  ASSERT_GT(face.area(), 0);
  EXPECT_EQ(face, b.people[0].views[0].face_box);
  // Mean colour of the head's pixels inside the true face box, and of the trousers' pixels.
  const auto mean_where = [](const CameraFrame& c, const cv::Rect& box, common::Segment part) {
    const cv::Mat mask = (c.exact.part_id(box) == Index(part)) & (c.exact.person_id(box) == 1);
    return std::make_pair(cv::mean(c.bgr(box), mask), cv::countNonZero(mask));
  };
  const auto [face_a, face_n] = mean_where(ca, face, common::Segment::kHead);
  const auto [face_b, face_nb] = mean_where(cb, face, common::Segment::kHead);
  ASSERT_GT(face_n, 20);
  EXPECT_EQ(face_n, face_nb);
  // BGR: every channel darker, red most (0.87 -> 0.36 in sRGB is ~130 levels before shading).
  for (int ch = 0; ch < 3; ++ch) EXPECT_LT(face_b[ch], face_a[ch] - 15.0) << "channel " << ch;
  EXPECT_LT(face_b[2], face_a[2] - 50.0);
  const cv::Rect all(0, 0, ca.bgr.cols, ca.bgr.rows);
  const auto [legs_a, legs_n] = mean_where(ca, all, common::Segment::kPelvis);
  const auto [legs_b, legs_nb] = mean_where(cb, all, common::Segment::kPelvis);
  ASSERT_GT(legs_n, 100);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(legs_b[ch], legs_a[ch], 0.5) << "channel " << ch;
}

// A Scenario built in code is checked like a parsed one.
TEST(WorldTest, ALookOnAMeshFilePersonIsAnErrorInCodeToo) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario(kScenario, "world_test.yaml", &s, &error)) << error;
  s.people[0].mesh_file = "avatar.glb";
  s.people[0].look.hair = AvatarAppearance::Hair::kNone;
  EXPECT_FALSE(World::Create(s, WorldOptions{}, &error));
  EXPECT_NE(error.find("world_test.yaml:8: people[0].look:"), std::string::npos) << error;
  s.people[0].mesh_file.clear();
  s.people[0].look.skin_rgb = Eigen::Vector3f(0.5f, 2.0f, 0.5f);
  EXPECT_FALSE(World::Create(s, WorldOptions{}, &error));
  EXPECT_NE(error.find("people[0].look.skin_rgb: expected sRGB components in [0, 1]"), std::string::npos)
      << error;
}

}  // namespace
}  // namespace posebench::sim
