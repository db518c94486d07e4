#include "sim/avatar/avatar.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "algorithms/common/anthropometry.h"
#include "sim/skinning.h"

namespace posebench::sim {
namespace {

using common::Dof;
using common::Joint;

const Avatar& DefaultAvatar() {
  static const Avatar a = [] {
    Avatar out;
    std::string err;
    AvatarBuildSummary summary;
    EXPECT_TRUE(BuildAvatar(*FindAvatarPreset("default"), {}, &out, &summary, &err)) << err;
    return out;
  }();
  return a;
}

Avatar Build(const AvatarPreset& p) {
  Avatar a;
  std::string err;
  EXPECT_TRUE(BuildAvatar(p, {}, &a, nullptr, &err)) << err;
  return a;
}

double Length(const common::SkeletonModel& m, Joint j) {
  return m.offset_in_parent_m[common::Index(j)].norm();
}

TEST(AvatarPresetTest, DefaultIsMaleP50AndUnknownIsNull) {
  ASSERT_NE(FindAvatarPreset("default"), nullptr);
  EXPECT_EQ(FindAvatarPreset("default"), FindAvatarPreset("male_p50"));
  EXPECT_DOUBLE_EQ(FindAvatarPreset("default")->body.height_m, 1.75);
  EXPECT_EQ(FindAvatarPreset("no_such_body"), nullptr);
  EXPECT_NE(AvatarPresetNames().find("female_p05"), std::string::npos);
}

TEST(AvatarPresetTest, SkinTonesSpanLightToDark) {
  std::set<std::array<float, 3>> tones;
  float lightest = 0, darkest = 1;
  for (const auto& p : AvatarPresets()) {
    const auto& c = p.look.skin_rgb;
    tones.insert({c.x(), c.y(), c.z()});
    const float luma = 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z();
    lightest = std::max(lightest, luma);
    darkest = std::min(darkest, luma);
  }
  EXPECT_GE(tones.size(), 5u);
  EXPECT_GT(lightest, 0.75f);
  EXPECT_LT(darkest, 0.3f);
}

TEST(AvatarTest, SkeletonIsTheDrillisContiniTableTimesHeight) {
  const Avatar& a = DefaultAvatar();
  const double H = 1.75;
  using DC = common::DrillisContini;
  EXPECT_NEAR(Length(a.skeleton, Joint::kLKnee), DC::kThigh * H, 1e-12);
  EXPECT_NEAR(Length(a.skeleton, Joint::kRAnkle), DC::kShank * H, 1e-12);
  EXPECT_NEAR(Length(a.skeleton, Joint::kLElbow), DC::kUpperArm * H, 1e-12);
  EXPECT_NEAR(Length(a.skeleton, Joint::kRWrist), DC::kForearm * H, 1e-12);
  EXPECT_NEAR(2 * Length(a.skeleton, Joint::kLShoulder), DC::kShoulderWidth * H, 1e-12);
  EXPECT_NEAR(a.rest_root_height_m, (DC::kAnkleHeight + DC::kShank + DC::kThigh) * H, 1e-12);
  EXPECT_NEAR(a.lengths.thigh_m, DC::kThigh * H, 1e-12);

  // g scales everything, overrides replace a table entry before g.
  AvatarPreset p = *FindAvatarPreset("default");
  p.body.global_scale = 1.1;
  p.body.overrides_m["thigh"] = 0.5;
  const Avatar b = Build(p);
  EXPECT_NEAR(Length(b.skeleton, Joint::kLKnee), 0.55, 1e-12);
  EXPECT_NEAR(Length(b.skeleton, Joint::kLElbow), 1.1 * DC::kUpperArm * H, 1e-12);
  // The mesh follows: the knee region moves with the longer thigh.
  double min_y = 1e9, max_y = -1e9;
  for (const auto& v : b.mesh.positions) {
    min_y = std::min<double>(min_y, v.y());
    max_y = std::max<double>(max_y, v.y());
  }
  EXPECT_NEAR(min_y, 0.0, 0.01);
  const common::SkeletonState rest = common::ForwardKinematics(b.skeleton, RestPose(b.rest_root_height_m));
  EXPECT_NEAR(max_y, rest.end_site_world_m[common::Index(common::EndSite::kSkullTop)].y(), 0.03);
}

TEST(AvatarTest, DefaultMeshIsAClosedBodySizedSurface) {
  const Avatar& a = DefaultAvatar();
  const Mesh& m = a.mesh;
  std::string err;
  ASSERT_TRUE(m.IsValid(&err)) << err;
  EXPECT_TRUE(IsClosedManifold(m, &err)) << err;
  EXPECT_GE(m.NumTriangles(), 10000u);
  EXPECT_LE(m.NumTriangles(), 20000u);
  const double volume = SignedVolume(m);
  EXPECT_GT(volume, 0.05);  // outward orientation, and a plausible 1.75 m body
  EXPECT_LT(volume, 0.1);
  ASSERT_EQ(m.part_ids.size(), m.positions.size());
  std::set<int> parts(m.part_ids.begin(), m.part_ids.end());
  EXPECT_EQ(parts.size(), 15u);
  EXPECT_EQ(parts.count(0), 0u);
  // Feet on the floor, head at the stature.
  double min_y = 1e9, max_y = -1e9;
  for (const auto& v : m.positions) {
    min_y = std::min<double>(min_y, v.y());
    max_y = std::max<double>(max_y, v.y());
  }
  EXPECT_NEAR(min_y, 0.0, 0.01);
  EXPECT_NEAR(max_y, 1.75, 0.03);
  // Normals are unit and agree with the winding.
  std::vector<Eigen::Vector3f> fn(m.positions.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const auto& p0 = m.positions[m.indices[t]];
    const Eigen::Vector3f n = (m.positions[m.indices[t + 1]] - p0).cross(m.positions[m.indices[t + 2]] - p0);
    for (int k = 0; k < 3; ++k) fn[m.indices[t + k]] += n;
  }
  int disagree = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_NEAR(m.normals[v].norm(), 1.0f, 1e-4f);
    if (m.normals[v].dot(fn[v].normalized()) < 0.5f) ++disagree;
  }
  EXPECT_LT(disagree, static_cast<int>(m.positions.size() / 100));
  // Skin weights are normalised and name real joints.
  for (const auto& s : m.skin) {
    float sum = 0;
    for (int k = 0; k < 4; ++k) {
      EXPECT_LT(s.joint[k], common::kNumJoints);
      EXPECT_GE(s.weight[k], 0.0f);
      sum += s.weight[k];
    }
    EXPECT_NEAR(sum, 1.0f, 1e-5f);
  }
  // Texture and uvs.
  EXPECT_EQ(m.texture.type(), CV_8UC3);
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (const auto& uv : m.uvs) {
    EXPECT_GE(uv.x(), 0.0f);
    EXPECT_LE(uv.x(), 1.0f);
    EXPECT_GE(uv.y(), 0.0f);
    EXPECT_LE(uv.y(), 1.0f);
  }
}

TEST(AvatarTest, HandsAreSkinAndHeadCarriesSkinOrHair) {
  const AvatarPreset& p = *FindAvatarPreset("default");
  const Avatar& a = DefaultAvatar();
  const Mesh& m = a.mesh;
  auto albedo = [&](std::size_t v) {
    const int x = std::clamp(static_cast<int>(m.uvs[v].x() * m.texture.cols), 0, m.texture.cols - 1);
    const int y = std::clamp(static_cast<int>(m.uvs[v].y() * m.texture.rows), 0, m.texture.rows - 1);
    const cv::Vec3b t = m.texture.at<cv::Vec3b>(y, x);
    return Eigen::Vector3f(m.colors[v].x() * t[2] / 255.f, m.colors[v].y() * t[1] / 255.f, m.colors[v].z() * t[0] / 255.f);
  };
  int hands = 0, skin_hands = 0, head = 0, head_ok = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const auto seg = static_cast<common::Segment>(m.part_ids[v]);
    if (seg == common::Segment::kLHand || seg == common::Segment::kRHand) {
      ++hands;
      if ((albedo(v) - p.look.skin_rgb).norm() < 0.03f) ++skin_hands;
    }
    if (seg == common::Segment::kHead) {
      ++head;
      if ((m.colors[v] - p.look.skin_rgb).norm() < 1e-6f || (m.colors[v] - p.look.hair_rgb).norm() < 1e-6f) ++head_ok;
    }
  }
  EXPECT_GT(hands, 50);
  EXPECT_GT(skin_hands, hands * 9 / 10);
  EXPECT_EQ(head_ok, head);
}

TEST(AvatarTest, BentKneeElbowShoulderHipStaysClosedAndSane) {
  const Avatar& a = DefaultAvatar();
  common::BodyPose pose = RestPose(a.rest_root_height_m);
  pose[Dof::kLKneeFlexion] = 1.5;
  pose[Dof::kLHipFlexion] = 1.2;
  pose[Dof::kRHipAbduction] = 0.6;
  pose[Dof::kRElbowFlexion] = 1.8;
  pose[Dof::kLShoulderAbduction] = 1.4;
  pose[Dof::kRShoulderFlexion] = 1.0;
  pose[Dof::kVl5Flexion] = 0.4;
  pose[Dof::kSkullbaseTwist] = 0.6;
  const common::SkeletonState rest_state = common::ForwardKinematics(a.skeleton, RestPose(a.rest_root_height_m));
  const common::SkeletonState posed = common::ForwardKinematics(a.skeleton, pose);
  const SkinningMatrices mats = ComputeSkinningMatrices(a.skeleton, a.rest_root_height_m, posed);
  std::vector<Eigen::Vector3f> P, N;
  SkinMesh(a.mesh, mats, &P, &N);
  Mesh posed_mesh = a.mesh;
  posed_mesh.positions = P;
  posed_mesh.normals = N;
  std::string err;
  EXPECT_TRUE(IsClosedManifold(posed_mesh, &err)) << err;  // topology is untouched by LBS
  for (std::size_t v = 0; v < P.size(); ++v) {
    ASSERT_TRUE(P[v].allFinite()) << v;
    ASSERT_TRUE(N[v].allFinite()) << v;
    // A vertex stays about as far from its dominant joint as it was at rest.
    const int j = a.mesh.skin[v].joint[0];
    const double r0 = (a.mesh.positions[v].cast<double>() - rest_state.Position(static_cast<Joint>(j))).norm();
    const double r1 = (P[v].cast<double>() - posed.Position(static_cast<Joint>(j))).norm();
    EXPECT_LT(std::abs(r1 - r0), 0.15) << "vertex " << v;
  }
  // No candy-wrapper collapse: volume nearly kept, no edge stretched absurdly.
  EXPECT_NEAR(SignedVolume(posed_mesh) / SignedVolume(a.mesh), 1.0, 0.08);
  double worst = 0;
  for (std::size_t t = 0; t < a.mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const auto i0 = a.mesh.indices[t + e], i1 = a.mesh.indices[t + (e + 1) % 3];
      const double l0 = (a.mesh.positions[i0] - a.mesh.positions[i1]).norm();
      const double l1 = (P[i0] - P[i1]).norm();
      worst = std::max(worst, l1 / std::max(l0, 1e-4));
    }
  }
  EXPECT_LT(worst, 6.0);
}

TEST(AvatarTest, WidthFactorChangesGirthNotLengths) {
  AvatarPreset thin = *FindAvatarPreset("default"), broad = thin;
  thin.body.width_factor = 0.85;
  broad.body.width_factor = 1.2;
  const Avatar a = Build(thin), b = Build(broad);
  for (int j = 0; j < common::kNumJoints; ++j) {
    EXPECT_EQ(a.skeleton.offset_in_parent_m[j], b.skeleton.offset_in_parent_m[j]);
  }
  EXPECT_GT(SignedVolume(b.mesh), 1.3 * SignedVolume(a.mesh));
  auto extent = [](const Mesh& m, int axis) {
    float lo = 1e9f, hi = -1e9f;
    for (const auto& p : m.positions) {
      lo = std::min(lo, p[axis]);
      hi = std::max(hi, p[axis]);
    }
    return hi - lo;
  };
  EXPECT_NEAR(extent(a.mesh, 1), extent(b.mesh, 1), 0.03);  // same stature
  EXPECT_GT(extent(b.mesh, 2), extent(a.mesh, 2) + 0.03);   // deeper
}

TEST(AvatarTest, EveryPresetBuildsAValidClosedMesh) {
  std::set<std::array<float, 3>> head_colours;
  for (const auto& p : AvatarPresets()) {
    Avatar a;
    AvatarBuildSummary s;
    std::string err;
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(BuildAvatar(p, {}, &a, &s, &err)) << p.name << ": " << err;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(a.mesh.IsValid(&err)) << p.name << ": " << err;
    EXPECT_TRUE(s.closed) << s.message;
    EXPECT_EQ(s.triangles, static_cast<int>(a.mesh.NumTriangles()));
    EXPECT_GE(s.triangles, 10000) << p.name;
    EXPECT_LE(s.triangles, 22000) << p.name;
    EXPECT_GT(SignedVolume(a.mesh), 0.02) << p.name;
    std::set<int> parts(a.mesh.part_ids.begin(), a.mesh.part_ids.end());
    EXPECT_EQ(parts.size(), 15u) << p.name;
    ::testing::Test::RecordProperty(p.name + "_triangles", s.triangles);
    ::testing::Test::RecordProperty(p.name + "_build_ms", static_cast<int>(seconds * 1000));
    for (std::size_t v = 0; v < a.mesh.positions.size(); ++v) {
      if (a.mesh.part_ids[v] == static_cast<int>(common::Segment::kHead) &&
          a.mesh.positions[v].z() > 0.05f + a.mesh.positions[0].z() * 0) {
        head_colours.insert({a.mesh.colors[v].x(), a.mesh.colors[v].y(), a.mesh.colors[v].z()});
        break;
      }
    }
  }
  EXPECT_GE(head_colours.size(), 4u);  // faces differ in skin tone
}

TEST(AvatarTest, BuildIsDeterministic) {
  const AvatarPreset& p = *FindAvatarPreset("female_p50");  // noise texture
  const Avatar a = Build(p), b = Build(p);
  ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.indices, b.mesh.indices);
  EXPECT_EQ(cv::norm(a.mesh.texture, b.mesh.texture, cv::NORM_INF), 0.0);
  EXPECT_EQ(a.shadow_mesh.positions, b.shadow_mesh.positions);
  EXPECT_EQ(a.shadow_mesh.indices, b.shadow_mesh.indices);
}

// The shadow-caster proxy: a coarse, closed, skinned copy a little inside the body, weighted on
// the same joints as the body nearby.
TEST(AvatarTest, ShadowProxyIsACoarseCopyInsideTheBody) {
  const Avatar& a = DefaultAvatar();
  const Mesh& m = a.mesh;
  const Mesh& p = a.shadow_mesh;
  std::string err;
  ASSERT_TRUE(p.IsValid(&err)) << err;
  EXPECT_TRUE(IsClosedManifold(p, &err)) << err;
  EXPECT_GE(p.NumTriangles(), 1500u);
  EXPECT_LE(p.NumTriangles(), 4000u);
  ASSERT_TRUE(p.IsSkinned());
  EXPECT_TRUE(p.uvs.empty());
  EXPECT_TRUE(p.texture.empty());
  const double volume = SignedVolume(p), body = SignedVolume(m);
  EXPECT_LT(volume, body);
  EXPECT_GT(volume, 0.75 * body);  // ~4 mm inset over ~1.8 m^2, and flat facets
  // Every proxy vertex is near the body's surface, and its dominant joint is that of the nearest
  // body vertex (or a neighbour of it, across a joint's blend) almost everywhere.
  int same = 0;
  for (std::size_t v = 0; v < p.positions.size(); ++v) {
    float best = 1e9f;
    std::size_t nearest = 0;
    for (std::size_t u = 0; u < m.positions.size(); ++u) {
      const float d = (m.positions[u] - p.positions[v]).squaredNorm();
      if (d < best) best = d, nearest = u;
    }
    EXPECT_LT(std::sqrt(best), 0.03f);
    float sum = 0;
    for (int k = 0; k < 4; ++k) sum += p.skin[v].weight[k];
    EXPECT_NEAR(sum, 1.0f, 1e-5f);
    if (p.skin[v].joint[0] == m.skin[nearest].joint[0]) ++same;
  }
  EXPECT_GT(same, static_cast<int>(p.positions.size() * 9 / 10));

  AvatarMeshOptions none;
  none.shadow_proxy_voxel_scale = 0.0;
  Avatar b;
  ASSERT_TRUE(BuildAvatar(*FindAvatarPreset("default"), none, &b, nullptr, &err)) << err;
  EXPECT_TRUE(b.shadow_mesh.positions.empty());
  EXPECT_EQ(b.mesh.positions, m.positions);
  none.shadow_proxy_voxel_scale = 0.5;
  EXPECT_FALSE(none.IsValid(&err));
  EXPECT_NE(err.find("shadow_proxy_voxel_scale"), std::string::npos) << err;
}

TEST(AvatarTest, ShirtTextureHasContrast) {
  for (const char* name : {"male_p50", "female_p05", "female_p50"}) {
    const Avatar a = Build(*FindAvatarPreset(name));
    const int w = a.mesh.texture.cols;
    cv::Mat torso = a.mesh.texture(cv::Rect(static_cast<int>(AvatarAtlas::kShirtTorsoU0 * w), 0,
                                            static_cast<int>((AvatarAtlas::kShirtTorsoU1 - AvatarAtlas::kShirtTorsoU0) * w), w));
    cv::Scalar mean, stddev;
    cv::meanStdDev(torso, mean, stddev);
    EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 60.0) << name;
  }
}

TEST(AvatarTest, InvalidInputsNameTheProblem) {
  AvatarPreset p = *FindAvatarPreset("default");
  Avatar a;
  std::string err;
  AvatarMeshOptions o;
  o.voxel_m = 0.5;
  EXPECT_FALSE(BuildAvatar(p, o, &a, nullptr, &err));
  EXPECT_NE(err.find("voxel_m"), std::string::npos) << err;
  o = {};
  o.texture_size = 300;
  EXPECT_FALSE(BuildAvatar(p, o, &a, nullptr, &err));
  EXPECT_NE(err.find("texture_size"), std::string::npos) << err;
  p.body.width_factor = 5;
  EXPECT_FALSE(BuildAvatar(p, {}, &a, nullptr, &err));
  EXPECT_NE(err.find("male_p50"), std::string::npos) << err;
  EXPECT_NE(err.find("width_factor"), std::string::npos) << err;
}

TEST(AvatarTest, ManifoldCheckCatchesAHole) {
  Mesh m = DefaultAvatar().mesh;
  m.indices.resize(m.indices.size() - 3);
  std::string err;
  EXPECT_FALSE(IsClosedManifold(m, &err));
  EXPECT_NE(err.find("boundary edge"), std::string::npos) << err;
}

}  // namespace
}  // namespace posebench::sim
