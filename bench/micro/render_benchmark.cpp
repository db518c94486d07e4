// Renderer throughput: frames per second (items/s) for the sizes the bench uses, with the
// "default" avatar of sim/avatar (BuildAvatar: ~12k triangles, skinned, textured) on a textured
// floor, shadows on and cast by the avatar's coarse shadow proxy (Avatar::shadow_mesh, as
// sim/world draws people), full read-back (colour, depth, part and person labels). The
// *FullMeshShadow variants cast with the full mesh instead, for comparison; *Capsules keeps the
// earlier ~12k-triangle capsule figure (no proxy) for continuity with older figures.
//
// Two cores: run two processes, one per core, e.g.
//   taskset -c 0 posebench_micro --benchmark_filter=Render & taskset -c 1 posebench_micro ...
// and add their rates. Set POSEBENCH_RENDER_BENCH_DUMP=<dir> to write one frame of each as PNG.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "algorithms/common/anthropometry.h"
#include "algorithms/common/camera.h"
#include "algorithms/common/skeleton.h"
#include "sim/avatar/avatar.h"
#include "sim/avatar/avatar_preset.h"
#include "sim/mesh.h"
#include "sim/render/renderer.h"
#include "sim/skinning.h"

namespace posebench::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

cv::Mat Checker(int size, int cell, cv::Vec3b a, cv::Vec3b b) {
  cv::Mat t(size, size, CV_8UC3);
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) {
      t.at<cv::Vec3b>(r, c) = ((r / cell) + (c / cell)) % 2 ? a : b;
    }
  }
  return t;
}

// A capsule from a to b (radius r) appended to mesh, on joint ja, blending into jb near b.
void AddCapsule(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r, int ja, int jb,
                std::uint8_t part, Mesh* m) {
  const int kAround = 22, kHalf = 6;  // 2 * (kHalf + 1) rings -> (2 kHalf + 1) * kAround quads
  const Eigen::Vector3f axis = (b - a).normalized();
  const Eigen::Vector3f helper =
      std::abs(axis.y()) < 0.9f ? Eigen::Vector3f(0, 1, 0) : Eigen::Vector3f(1, 0, 0);
  const Eigen::Vector3f e1 = axis.cross(helper).normalized();
  const Eigen::Vector3f e2 = axis.cross(e1);
  const auto base = static_cast<std::uint32_t>(m->positions.size());
  const float length = (b - a).norm();
  int rings = 0;
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i <= kHalf; ++i) {
      // phi from -pi/2 (a's pole) to 0 on the first half, 0 to pi/2 (b's pole) on the second.
      const float phi = static_cast<float>((half == 0 ? -0.5 + 0.5 * i / kHalf : 0.5 * i / kHalf) * kPi);
      const Eigen::Vector3f centre = half == 0 ? a : b;
      for (int k = 0; k < kAround; ++k) {
        const float th = static_cast<float>(2.0 * kPi * k / kAround);
        const Eigen::Vector3f n = std::cos(phi) * (std::cos(th) * e1 + std::sin(th) * e2) +
                                  std::sin(phi) * axis;
        const Eigen::Vector3f p = centre + r * n;
        m->positions.push_back(p);
        m->normals.push_back(n);
        m->colors.emplace_back(0.85f, 0.7f, 0.6f);
        m->uvs.emplace_back(static_cast<float>(k) / kAround, (p - a).dot(axis) / length);
        m->part_ids.push_back(part);
        const float t = std::clamp((p - a).dot(axis) / length, 0.0f, 1.0f);
        const float wb = jb == ja ? 0.0f : 0.5f * std::clamp((t - 0.8f) / 0.2f, 0.0f, 1.0f);
        SkinInfluence s;
        s.joint = {static_cast<std::uint8_t>(ja), static_cast<std::uint8_t>(jb), 0, 0};
        s.weight = {1.0f - wb, wb, 0, 0};
        m->skin.push_back(s);
      }
      ++rings;
    }
  }
  for (int i = 0; i + 1 < rings; ++i) {
    for (int k = 0; k < kAround; ++k) {
      const std::uint32_t p0 = base + i * kAround + k, p1 = base + i * kAround + (k + 1) % kAround;
      const std::uint32_t q0 = p0 + kAround, q1 = p1 + kAround;
      // Counter-clockwise seen from outside (normals point away from the axis).
      m->indices.insert(m->indices.end(), {p0, q1, p1, p0, q0, q1});
    }
  }
}

struct Figure {
  common::SkeletonModel model;
  double root_height = 0;
  Mesh mesh;
  Mesh shadow_mesh;  // empty: casts with mesh
};

Figure MakeAvatarFigure() {
  Figure f;
  const AvatarPreset* preset = FindAvatarPreset("default");
  Avatar avatar;
  std::string error;
  if (preset == nullptr || !BuildAvatar(*preset, AvatarMeshOptions{}, &avatar, nullptr, &error)) {
    std::fprintf(stderr, "render_benchmark: the default avatar failed: %s\n", error.c_str());
    std::abort();
  }
  f.model = avatar.skeleton;
  f.root_height = avatar.rest_root_height_m;
  f.mesh = std::move(avatar.mesh);
  f.shadow_mesh = std::move(avatar.shadow_mesh);
  return f;
}

Figure MakeCapsuleFigure() {
  Figure f;
  common::Anthropometry anthro;
  const common::SegmentLengths lengths = anthro.Lengths();
  f.model = common::MakeSkeleton(lengths);
  f.root_height = common::RootHeight(lengths);
  const common::SkeletonState rest = common::ForwardKinematics(f.model, RestPose(f.root_height));
  f.mesh.name = "bench_figure";
  std::uint8_t part = 1;
  for (int j = 1; j < common::kNumJoints; ++j) {
    const int p = common::Index(*common::Parent(static_cast<common::Joint>(j)));
    const Eigen::Vector3f a = rest.T_world_joint[p].translation().cast<float>();
    const Eigen::Vector3f b = rest.T_world_joint[j].translation().cast<float>();
    if ((b - a).norm() < 0.02f) continue;
    AddCapsule(a, b, 0.05f, p, j, part, &f.mesh);
    part = static_cast<std::uint8_t>(part % 15 + 1);
  }
  for (int e = 0; e < common::kNumEndSites; ++e) {
    const auto site = static_cast<common::EndSite>(e);
    const int j = common::Index(common::EndSiteJoint(site));
    const Eigen::Vector3f a = rest.T_world_joint[j].translation().cast<float>();
    const Eigen::Vector3f b = rest.end_site_world_m[e].cast<float>();
    if ((b - a).norm() < 0.02f) continue;
    AddCapsule(a, b, e == 0 ? 0.09f : 0.04f, j, j, part, &f.mesh);
    part = static_cast<std::uint8_t>(part % 15 + 1);
  }
  f.mesh.texture = Checker(128, 8, cv::Vec3b(200, 200, 220), cv::Vec3b(150, 160, 200));
  return f;
}

Mesh MakeFloor() {
  Mesh m;
  m.name = "floor";
  const float h = 5.0f;
  m.positions = {{-h, 0, -h}, {-h, 0, h}, {h, 0, h}, {h, 0, -h}};
  m.normals.assign(4, Eigen::Vector3f(0, 1, 0));
  m.colors.assign(4, Eigen::Vector3f(1, 1, 1));
  m.uvs = {{0, 0}, {0, 10}, {10, 10}, {10, 0}};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.texture = Checker(256, 32, cv::Vec3b(90, 110, 130), cv::Vec3b(170, 175, 180));
  return m;
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d(0, 1, 0)).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

enum class Caster { kProxy, kFullMesh, kCapsules };

void RunRenderBenchmark(benchmark::State& state, const common::CameraModel& camera,
                        const Eigen::Isometry3d& T_world_camera, const char* dump_name,
                        bool shadows = true, Caster caster = Caster::kProxy) {
  RendererOptions options;
  options.shadows = shadows;
  std::string error;
  std::unique_ptr<Renderer> renderer = Renderer::Create(options, &error);
  if (!renderer) {
    state.SkipWithError(error.c_str());
    return;
  }
  static const Figure avatar = MakeAvatarFigure();
  static const Figure capsules = MakeCapsuleFigure();
  const Figure& figure = caster == Caster::kCapsules ? capsules : avatar;
  static const Mesh floor = MakeFloor();
  DrawItem floor_item;
  floor_item.mesh = renderer->Upload(floor);
  floor_item.casts_shadow = false;
  DrawItem person;
  person.mesh = renderer->Upload(figure.mesh);
  const bool proxy = caster == Caster::kProxy && !figure.shadow_mesh.positions.empty();
  if (proxy) person.shadow_mesh = renderer->Upload(figure.shadow_mesh);
  person.person_id = 1;
  SkinningMatrices bones;
  person.skinning = &bones;
  const std::vector<DrawItem> items_template = {floor_item, person};
  std::vector<DrawItem> items = items_template;
  Lighting lighting;
  RenderedFrame frame;
  common::BodyPose pose = RestPose(figure.root_height);
  pose.root_rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY());
  long frame_index = 0;
  auto pose_frame = [&] {
    // A walking-like pose change per frame, so skinning and shadows are really recomputed.
    const double phase = 0.1 * static_cast<double>(frame_index++);
    pose[common::Dof::kLShoulderFlexion] = 0.6 * std::sin(phase);
    pose[common::Dof::kRShoulderFlexion] = -0.6 * std::sin(phase);
    pose[common::Dof::kLElbowFlexion] = 0.8;
    pose[common::Dof::kRElbowFlexion] = 0.5;
    pose[common::Dof::kLHipFlexion] = -0.4 * std::sin(phase);
    pose[common::Dof::kRHipFlexion] = 0.4 * std::sin(phase);
    pose[common::Dof::kLKneeFlexion] = 0.3 + 0.3 * std::sin(phase);
    bones = ComputeSkinningMatrices(figure.model, figure.root_height,
                                    common::ForwardKinematics(figure.model, pose));
    renderer->Render(items, lighting, camera, T_world_camera, &frame);
  };
  // Untimed: the first frames compile llvmpipe's shader variants and build the camera table.
  for (int i = 0; i < 5; ++i) pose_frame();
  for (auto _ : state) {
    pose_frame();
    benchmark::DoNotOptimize(frame.bgr.data);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] =
      static_cast<double>(figure.mesh.NumTriangles() + floor.NumTriangles());
  state.counters["shadow_triangles"] =
      static_cast<double>(!shadows ? 0
                          : proxy  ? figure.shadow_mesh.NumTriangles()
                                   : figure.mesh.NumTriangles());
  state.SetLabel(renderer->Description());
  if (const char* dir = std::getenv("POSEBENCH_RENDER_BENCH_DUMP"); dir && *dir) {
    // A fixed frame, whatever the iteration count, so dumps of two runs can be compared.
    frame_index = 0;
    pose_frame();
    const std::string base = std::string(dir) + "/" + dump_name;
    cv::imwrite(base + "_bgr.png", frame.bgr);
    cv::Mat labels;
    frame.part_id.convertTo(labels, CV_8U, 16.0);
    cv::imwrite(base + "_part.png", labels);
    cv::Mat depth;
    frame.depth_m.convertTo(depth, CV_16U, 1000.0);
    cv::imwrite(base + "_depth_mm.png", depth);
  }
}

const Eigen::Isometry3d kFrontCamera =
    LookAt(Eigen::Vector3d(0.6, 1.3, 3.0), Eigen::Vector3d(0.0, 0.9, 0.0));

void BM_RenderPinhole320x240(benchmark::State& state) {
  RunRenderBenchmark(state, common::PinholeCamera::KinectV1().Scaled(320, 240), kFrontCamera,
                     "pinhole320");
}
void BM_RenderPinhole640x480(benchmark::State& state) {
  RunRenderBenchmark(state, common::PinholeCamera::KinectV1(), kFrontCamera, "pinhole640");
}
void BM_RenderFisheye640x480(benchmark::State& state) {
  // A robot's forward fish-eye at 1 m, 185 degrees, the figure 2 m ahead.
  RunRenderBenchmark(state, common::FisheyeCamera::Equidistant(640, 480, 185.0 * kPi / 180.0),
                     LookAt(Eigen::Vector3d(0.3, 1.0, 2.0), Eigen::Vector3d(0.0, 0.9, 0.0)),
                     "fisheye640");
}

// For reference: what the shadow pass costs, with the proxy and with the full mesh casting.
void BM_RenderPinhole320x240NoShadows(benchmark::State& state) {
  RunRenderBenchmark(state, common::PinholeCamera::KinectV1().Scaled(320, 240), kFrontCamera,
                     "pinhole320_noshadow", /*shadows=*/false);
}
void BM_RenderPinhole320x240FullMeshShadow(benchmark::State& state) {
  RunRenderBenchmark(state, common::PinholeCamera::KinectV1().Scaled(320, 240), kFrontCamera,
                     "pinhole320_fullshadow", true, Caster::kFullMesh);
}
void BM_RenderPinhole640x480FullMeshShadow(benchmark::State& state) {
  RunRenderBenchmark(state, common::PinholeCamera::KinectV1(), kFrontCamera,
                     "pinhole640_fullshadow", true, Caster::kFullMesh);
}
// The capsule figure of earlier versions of this benchmark (12.6k triangles, no proxy).
void BM_RenderPinhole320x240Capsules(benchmark::State& state) {
  RunRenderBenchmark(state, common::PinholeCamera::KinectV1().Scaled(320, 240), kFrontCamera,
                     "pinhole320_capsules", true, Caster::kCapsules);
}

BENCHMARK(BM_RenderPinhole320x240)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderPinhole320x240NoShadows)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderPinhole320x240FullMeshShadow)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderPinhole320x240Capsules)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderPinhole640x480)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderPinhole640x480FullMeshShadow)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderFisheye640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace posebench::sim
