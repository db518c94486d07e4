#include "sim/render/renderer.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "sim/render/camera_lut.h"

namespace posebench::sim {
namespace {

using common::FisheyeCamera;
using common::PinholeCamera;

constexpr double kPi = 3.14159265358979323846;

bool AllowNoGl() {
  const char* e = std::getenv("POSEBENCH_ALLOW_NO_GL");
  return e != nullptr && std::strcmp(e, "1") == 0;
}

// A quad c +- u +- v, counter-clockwise seen from the side u x v points to.
Mesh MakeQuad(const Eigen::Vector3f& c, const Eigen::Vector3f& u, const Eigen::Vector3f& v,
              std::uint8_t part, const Eigen::Vector3f& color = Eigen::Vector3f(0.8f, 0.8f, 0.8f)) {
  Mesh m;
  m.name = "quad";
  const Eigen::Vector3f n = u.cross(v).normalized();
  m.positions = {c - u - v, c + u - v, c + u + v, c - u + v};
  m.normals.assign(4, n);
  m.colors.assign(4, color);
  m.part_ids.assign(4, part);
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// Axis-aligned box centred at c with half extents h, outward normals.
Mesh MakeBox(const Eigen::Vector3f& c, const Eigen::Vector3f& h, std::uint8_t part) {
  Mesh box;
  box.name = "box";
  const Eigen::Vector3f ax[3] = {Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(),
                                 Eigen::Vector3f::UnitZ()};
  for (int a = 0; a < 3; ++a) {
    for (int s = -1; s <= 1; s += 2) {
      const Eigen::Vector3f n = s * ax[a];
      Eigen::Vector3f u = ax[(a + 1) % 3] * h[(a + 1) % 3];
      Eigen::Vector3f v = ax[(a + 2) % 3] * h[(a + 2) % 3];
      if (u.cross(v).dot(n) < 0) std::swap(u, v);
      Mesh q = MakeQuad(c + n.cwiseProduct(h), u, v, part);
      const auto base = static_cast<std::uint32_t>(box.positions.size());
      for (int k = 0; k < 4; ++k) {
        box.positions.push_back(q.positions[k]);
        box.normals.push_back(q.normals[k]);
        box.colors.push_back(q.colors[k]);
        box.part_ids.push_back(part);
      }
      for (auto i : q.indices) box.indices.push_back(base + i);
    }
  }
  return box;
}

// OpenCV camera (x right, y down, z forward) at eye looking at target, world +Y up.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d up(0, 1, 0);
  if (std::abs(z.dot(up)) > 0.999) up = Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector3d x = z.cross(up).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

struct Centroid {
  double u = 0, v = 0;
  int count = 0;
};
Centroid LabelCentroid(const cv::Mat& labels, int value) {
  Centroid c;
  for (int r = 0; r < labels.rows; ++r) {
    for (int col = 0; col < labels.cols; ++col) {
      if (labels.at<std::uint8_t>(r, col) == value) {
        c.u += col;
        c.v += r;
        ++c.count;
      }
    }
  }
  if (c.count > 0) {
    c.u /= c.count;
    c.v /= c.count;
  }
  return c;
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  const std::size_t bytes = a.total() * a.elemSize();
  return std::memcmp(a.data, b.data, bytes) == 0;
}

std::unique_ptr<Renderer> MakeRenderer(GlBackend backend, std::string* error,
                                       bool shadows = true) {
  RendererOptions o;
  o.backend = backend;
  o.shadows = shadows;
  return Renderer::Create(o, error);
}

#define POSEBENCH_RENDERER_OR_SKIP(var, backend)                       \
  std::string var##_error;                                             \
  std::unique_ptr<Renderer> var = MakeRenderer(backend, &var##_error); \
  if (!var) GTEST_SKIP() << var##_error;

TEST(RendererTest, SomeBackendStarts) {
  std::string error;
  std::unique_ptr<Renderer> r = MakeRenderer(GlBackend::kAuto, &error);
  if (!r && AllowNoGl()) GTEST_SKIP() << error;
  ASSERT_NE(r, nullptr) << error << " (set POSEBENCH_ALLOW_NO_GL=1 on machines without GL)";
  EXPECT_NE(r->backend(), GlBackend::kAuto);
  EXPECT_NE(r->Description().find("Mesa"), std::string::npos) << r->Description();
  RecordProperty("description", r->Description());
}

TEST(RendererTest, InvalidOptionsAreRejected) {
  std::string error;
  RendererOptions o;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.near_m = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("near_m"), std::string::npos);
  o = RendererOptions();
  o.far_m = 0.01;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("far_m"), std::string::npos);
  o = RendererOptions();
  o.shadow_map_size_px = 3;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("shadow_map_size_px"), std::string::npos);
  o = RendererOptions();
  o.cube_face_px = 2;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("cube_face_px"), std::string::npos);
  o = RendererOptions();
  o.near_m = -1;
  EXPECT_EQ(Renderer::Create(o, &error), nullptr);
  EXPECT_NE(error.find("near_m"), std::string::npos);
}

TEST(RendererTest, EnvironmentPicksTheBackend) {
  const char* old = std::getenv("POSEBENCH_GL");
  const std::string saved = old ? old : "";
  std::string error;
  setenv("POSEBENCH_GL", "vulkan", 1);
  EXPECT_EQ(MakeRenderer(GlBackend::kAuto, &error), nullptr);
  EXPECT_NE(error.find("POSEBENCH_GL"), std::string::npos) << error;
  setenv("POSEBENCH_GL", "osmesa", 1);
  std::unique_ptr<Renderer> r = MakeRenderer(GlBackend::kAuto, &error);
  const bool started = r != nullptr;
  const GlBackend backend = started ? r->backend() : GlBackend::kAuto;
  r.reset();
  if (old) {
    setenv("POSEBENCH_GL", saved.c_str(), 1);
  } else {
    unsetenv("POSEBENCH_GL");
  }
  if (started) {
    EXPECT_EQ(backend, GlBackend::kOsMesa);
  } else {
    EXPECT_NE(error.find("osmesa"), std::string::npos) << error;
  }
}

TEST(RendererTest, BackendNames) {
  for (GlBackend b : {GlBackend::kAuto, GlBackend::kEgl, GlBackend::kOsMesa}) {
    EXPECT_EQ(GlBackendFromName(GlBackendName(b)), b);
  }
  EXPECT_FALSE(GlBackendFromName("vulkan").has_value());
}

// A tilted plane seen from 0.5 to 5 m: every pixel's depth equals the analytic ray-plane z.
TEST(RendererTest, DepthMatchesAnalyticPlane) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  // The floor y = 0, 8 m x 8 m, seen from 1 m high looking down steeply enough that the
  // visible part spans ~0.5 to ~5 m of z-depth.
  const MeshId floor = r->Upload(MakeQuad(Eigen::Vector3f(0, 0, 4), Eigen::Vector3f(0, 0, 4),
                                          Eigen::Vector3f(4, 0, 0), 0));
  PinholeCamera cam = PinholeCamera::KinectV1().Scaled(320, 240);
  cam.cx_px += 3.3;
  cam.cy_px -= 2.1;
  const Eigen::Isometry3d T = LookAt(Eigen::Vector3d(0.2, 0.6, 0.0), Eigen::Vector3d(0, 0, 1.2));
  RenderedFrame f;
  DrawItem item;
  item.mesh = floor;
  r->Render({item}, Lighting(), cam, T, &f);
  ASSERT_EQ(f.depth_m.rows, 240);
  ASSERT_EQ(f.depth_m.cols, 320);
  const Eigen::Vector3d n(0, 1, 0);
  int checked = 0;
  double min_z = 1e9, max_z = 0, max_err = 0;
  for (int v = 0; v < cam.height_px; ++v) {
    for (int u = 0; u < cam.width_px; ++u) {
      const Eigen::Vector3d ray_c = cam.Unproject(Eigen::Vector2d(u, v));
      const Eigen::Vector3d ray_w = T.linear() * ray_c;
      const double t = -T.translation().dot(n) / ray_w.dot(n);
      const float z = f.depth_m.at<float>(v, u);
      if (!(t > 0)) {
        EXPECT_EQ(z, 0.0f);
        continue;
      }
      const Eigen::Vector3d p = T.translation() + t * ray_w;
      if (std::abs(p.x()) > 3.9 || p.z() < 0.1 || p.z() > 7.9 || t > 29) continue;
      const double z_true = t;  // ray_c has z = 1
      max_err = std::max(max_err, std::abs(z - z_true));
      min_z = std::min(min_z, z_true);
      max_z = std::max(max_z, z_true);
      ++checked;
    }
  }
  EXPECT_GT(checked, 20000);
  EXPECT_LT(min_z, 1.0);
  EXPECT_GT(max_z, 5.0);
  EXPECT_LT(max_err, 1e-4) << "z range " << min_z << " to " << max_z;
  RecordProperty("max_depth_error_m", std::to_string(max_err));
}

// The rendered centre of a small quad is where PinholeCamera::Project puts it.
TEST(RendererTest, PinholeProjectionMatchesCameraModel) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  PinholeCamera cam;
  cam.width_px = 400;
  cam.height_px = 300;
  cam.fx_px = 410.0;
  cam.fy_px = 395.0;
  cam.cx_px = 190.3;
  cam.cy_px = 160.7;
  const Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  // camera frame = world frame
  // Quads facing the camera (normal towards -z): u x v must point to -z.
  const Eigen::Vector3f points[] = {{0.0f, 0.0f, 2.0f}, {0.61f, -0.33f, 2.5f},
                                    {-0.7f, 0.42f, 1.7f}, {0.05f, 0.5f, 3.1f}};
  std::vector<MeshId> ids;
  std::vector<DrawItem> items;
  for (int k = 0; k < 4; ++k) {
    DrawItem it;
    it.mesh = r->Upload(MakeQuad(points[k], Eigen::Vector3f(0.012f, 0, 0),
                                 Eigen::Vector3f(0, -0.012f, 0), static_cast<std::uint8_t>(k + 1)));
    it.person_id = static_cast<std::uint8_t>(10 + k);
    items.push_back(it);
  }
  RenderedFrame f;
  r->Render(items, Lighting(), cam, T, &f);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d px = *cam.Project(points[k].cast<double>());
    const Centroid c = LabelCentroid(f.part_id, k + 1);
    ASSERT_GT(c.count, 4) << k;
    EXPECT_NEAR(c.u, px.x(), 0.5) << k;
    EXPECT_NEAR(c.v, px.y(), 0.5) << k;
    const Centroid cp = LabelCentroid(f.person_id, 10 + k);
    EXPECT_EQ(cp.count, c.count);
    const int iu = static_cast<int>(std::lround(px.x())), iv = static_cast<int>(std::lround(px.y()));
    EXPECT_NEAR(f.depth_m.at<float>(iv, iu), points[k].z(), 1e-4);
  }
}

// With distortion the same holds, through the look-up table.
TEST(RendererTest, DistortedPinholeMatchesCameraModel) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  PinholeCamera cam = PinholeCamera::KinectV1().Scaled(320, 240);
  cam.distortion = {-0.28, 0.09, 0.001, -0.0005, 0.0};
  const Eigen::Vector3f points[] = {{0.0f, 0.0f, 2.0f}, {0.9f, -0.6f, 2.0f}, {-0.95f, 0.65f, 2.0f}};
  std::vector<DrawItem> items;
  for (int k = 0; k < 3; ++k) {
    DrawItem it;
    it.mesh = r->Upload(MakeQuad(points[k], Eigen::Vector3f(0.02f, 0, 0),
                                 Eigen::Vector3f(0, -0.02f, 0), static_cast<std::uint8_t>(k + 1)));
    items.push_back(it);
  }
  RenderedFrame f;
  r->Render(items, Lighting(), cam, Eigen::Isometry3d::Identity(), &f);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d px = *cam.Project(points[k].cast<double>());
    const Centroid c = LabelCentroid(f.part_id, k + 1);
    ASSERT_GT(c.count, 4) << k;
    EXPECT_NEAR(c.u, px.x(), 0.75) << k;
    EXPECT_NEAR(c.v, px.y(), 0.75) << k;
    EXPECT_NEAR(f.depth_m.at<float>(static_cast<int>(std::lround(px.y())),
                                    static_cast<int>(std::lround(px.x()))),
                2.0f, 1e-4);
  }
}

// Labels carry the mesh's per-vertex part ids and the item's person id; colour is shaded.
TEST(RendererTest, LabelsAreWrittenAsGiven) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  Mesh two = MakeQuad(Eigen::Vector3f(-0.3f, 0, 2), Eigen::Vector3f(0.2f, 0, 0),
                      Eigen::Vector3f(0, -0.2f, 0), 7);
  Mesh b = MakeQuad(Eigen::Vector3f(0.3f, 0, 2), Eigen::Vector3f(0.2f, 0, 0),
                    Eigen::Vector3f(0, -0.2f, 0), 12);
  for (int k = 0; k < 4; ++k) {
    two.positions.push_back(b.positions[k]);
    two.normals.push_back(b.normals[k]);
    two.colors.push_back(b.colors[k]);
    two.part_ids.push_back(12);
  }
  for (auto i : b.indices) two.indices.push_back(i + 4);
  DrawItem it;
  it.mesh = r->Upload(two);
  it.person_id = 3;
  DrawItem prop;
  prop.mesh = r->Upload(MakeQuad(Eigen::Vector3f(0, 0.45f, 2.5f), Eigen::Vector3f(0.2f, 0, 0),
                                 Eigen::Vector3f(0, -0.1f, 0), 0));
  PinholeCamera cam = PinholeCamera::KinectV1().Scaled(320, 240);
  RenderedFrame f;
  r->Render({it, prop}, Lighting(), cam, Eigen::Isometry3d::Identity(), &f);
  const Eigen::Vector2d left = *cam.Project(Eigen::Vector3d(-0.3, 0, 2));
  const Eigen::Vector2d right = *cam.Project(Eigen::Vector3d(0.3, 0, 2));
  const Eigen::Vector2d below = *cam.Project(Eigen::Vector3d(0, 0.45, 2.5));
  auto at = [](const cv::Mat& m, const Eigen::Vector2d& p) {
    return m.at<std::uint8_t>(static_cast<int>(p.y()), static_cast<int>(p.x()));
  };
  EXPECT_EQ(at(f.part_id, left), 7);
  EXPECT_EQ(at(f.part_id, right), 12);
  EXPECT_EQ(at(f.person_id, left), 3);
  EXPECT_EQ(at(f.person_id, right), 3);
  EXPECT_EQ(at(f.part_id, below), 0);
  EXPECT_EQ(at(f.person_id, below), 0);
  EXPECT_GT(f.depth_m.at<float>(static_cast<int>(below.y()), static_cast<int>(below.x())), 2.4f);
  EXPECT_EQ(f.part_id.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(f.depth_m.at<float>(0, 0), 0.0f);
  const cv::Vec3b c = f.bgr.at<cv::Vec3b>(static_cast<int>(left.y()), static_cast<int>(left.x()));
  EXPECT_GT(c[0], 30);
  EXPECT_EQ(f.bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
}

// A scene with every feature: floor with texture, box, skinned bar, shadows.
struct Scene {
  std::vector<DrawItem> items;
  SkinningMatrices bones;
};

Mesh TexturedFloor() {
  Mesh m = MakeQuad(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0, 0, 3), Eigen::Vector3f(3, 0, 0), 0);
  m.uvs = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  m.texture = cv::Mat(64, 64, CV_8UC3);
  for (int r = 0; r < 64; ++r) {
    for (int c = 0; c < 64; ++c) {
      const bool odd = ((r / 8) + (c / 8)) % 2 != 0;
      m.texture.at<cv::Vec3b>(r, c) = odd ? cv::Vec3b(200, 180, 160) : cv::Vec3b(60, 90, 120);
    }
  }
  return m;
}

Scene BuildScene(Renderer* r) {
  Scene s;
  DrawItem floor;
  floor.mesh = r->Upload(TexturedFloor());
  floor.casts_shadow = false;
  DrawItem box;
  box.mesh = r->Upload(MakeBox(Eigen::Vector3f(0, 0.5f, 0), Eigen::Vector3f(0.2f, 0.2f, 0.2f), 4));
  box.person_id = 1;
  s.items = {floor, box};
  return s;
}

TEST(RendererTest, RenderingIsDeterministicAndBackendsAgree) {
  std::string e1, e2;
  std::unique_ptr<Renderer> egl = MakeRenderer(GlBackend::kEgl, &e1);
  std::unique_ptr<Renderer> osm = MakeRenderer(GlBackend::kOsMesa, &e2);
  if (!egl && !osm) GTEST_SKIP() << e1 << "; " << e2;
  const PinholeCamera pin = PinholeCamera::KinectV1().Scaled(320, 240);
  const FisheyeCamera fish = FisheyeCamera::Equidistant(320, 240, 190.0 * kPi / 180.0);
  const Eigen::Isometry3d T = LookAt(Eigen::Vector3d(1.0, 1.6, 2.5), Eigen::Vector3d(0, 0.4, 0));
  std::vector<RenderedFrame> frames;
  for (Renderer* r : {egl.get(), osm.get()}) {
    if (r == nullptr) continue;
    Scene s = BuildScene(r);
    for (const common::CameraModel& cam : {common::CameraModel(pin), common::CameraModel(fish)}) {
      RenderedFrame a, b;
      r->Render(s.items, Lighting(), cam, T, &a);
      r->Render(s.items, Lighting(), cam, T, &b);
      EXPECT_TRUE(SameBytes(a.bgr, b.bgr));
      EXPECT_TRUE(SameBytes(a.depth_m, b.depth_m));
      EXPECT_TRUE(SameBytes(a.part_id, b.part_id));
      EXPECT_TRUE(SameBytes(a.person_id, b.person_id));
      EXPECT_GT(cv::countNonZero(a.person_id), 100);
      frames.push_back(a);
    }
  }
  if (!egl || !osm) GTEST_SKIP() << "only one backend: " << (egl ? e2 : e1);
  EXPECT_EQ(egl->Description().substr(egl->Description().find(';')),
            osm->Description().substr(osm->Description().find(';')));
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(SameBytes(frames[k].bgr, frames[k + 2].bgr)) << k;
    EXPECT_TRUE(SameBytes(frames[k].depth_m, frames[k + 2].depth_m)) << k;
    EXPECT_TRUE(SameBytes(frames[k].part_id, frames[k + 2].part_id)) << k;
    EXPECT_TRUE(SameBytes(frames[k].person_id, frames[k + 2].person_id)) << k;
  }
}

// Fish-eye: small quads at 30, 60, 85 and 95 degrees off-axis land where Project says.
TEST(RendererTest, FisheyeMatchesCameraModel) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  const FisheyeCamera cam = FisheyeCamera::Equidistant(640, 480, 200.0 * kPi / 180.0);
  const double thetas_deg[] = {0.0, 30.0, 60.0, 85.0, 95.0};
  const double phis_deg[] = {0.0, 20.0, 135.0, -60.0, 250.0};
  std::vector<DrawItem> items;
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 5; ++k) {
    const double t = thetas_deg[k] * kPi / 180.0, p = phis_deg[k] * kPi / 180.0;
    const Eigen::Vector3d dir(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
    const Eigen::Vector3d c = 2.0 * dir;
    points.push_back(c);
    // Quad facing the camera centre, 4 cm wide.
    Eigen::Vector3d a = dir.cross(Eigen::Vector3d(0, 1, 0.3)).normalized();
    Eigen::Vector3d b = dir.cross(a);  // a x b = -dir... checked below
    if (a.cross(b).dot(dir) > 0) std::swap(a, b);
    DrawItem it;
    it.mesh = r->Upload(MakeQuad(c.cast<float>(), (0.02 * a).cast<float>(),
                                 (0.02 * b).cast<float>(), static_cast<std::uint8_t>(k + 1)));
    items.push_back(it);
  }
  RenderedFrame f;
  r->Render(items, Lighting(), cam, Eigen::Isometry3d::Identity(), &f);
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector2d px = *cam.Project(points[k]);
    const Centroid c = LabelCentroid(f.part_id, k + 1);
    ASSERT_GT(c.count, 3) << thetas_deg[k];
    EXPECT_NEAR(c.u, px.x(), 1.0) << thetas_deg[k];
    EXPECT_NEAR(c.v, px.y(), 1.0) << thetas_deg[k];
    // The quad faces the camera: its z-depth is close to the centre's (2 cos theta), and the
    // sign follows theta (negative beyond 90 degrees).
    const float z = f.depth_m.at<float>(static_cast<int>(std::lround(px.y())),
                                        static_cast<int>(std::lround(px.x())));
    EXPECT_NEAR(z, points[k].z(), 0.02) << thetas_deg[k];
  }
  // Outside the image circle (radius 240 around the centre): nothing.
  for (const cv::Point p : {cv::Point(0, 0), cv::Point(639, 0), cv::Point(0, 479), cv::Point(639, 479),
                            cv::Point(60, 240)}) {
    EXPECT_EQ(f.bgr.at<cv::Vec3b>(p), cv::Vec3b(0, 0, 0));
    EXPECT_EQ(f.depth_m.at<float>(p), 0.0f);
    EXPECT_EQ(f.part_id.at<std::uint8_t>(p), 0);
  }
}

// The exact z-depth through the fish-eye table: a plane facing the camera at z = 1.5 reads 1.5
// everywhere it is seen, within the sampling of a face pixel.
TEST(RendererTest, FisheyeDepthOfFrontoParallelPlane) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  const FisheyeCamera cam = FisheyeCamera::Equidistant(320, 240, 180.0 * kPi / 180.0);
  DrawItem it;
  it.mesh = r->Upload(MakeQuad(Eigen::Vector3f(0, 0, 1.5f), Eigen::Vector3f(3, 0, 0),
                               Eigen::Vector3f(0, -3, 0), 1));
  RenderedFrame f;
  r->Render({it}, Lighting(), cam, Eigen::Isometry3d::Identity(), &f);
  int n = 0;
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) {
      if (f.part_id.at<std::uint8_t>(v, u) != 1) continue;
      ASSERT_NEAR(f.depth_m.at<float>(v, u), 1.5f, 1e-4) << u << "," << v;
      ++n;
    }
  }
  EXPECT_GT(n, 20000);
}

// Created on one thread, used on another (the render command's producer thread), with a
// second renderer on the first thread meanwhile.
TEST(RendererTest, RendersOnAnotherThread) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  POSEBENCH_RENDERER_OR_SKIP(local, GlBackend::kAuto);
  const Mesh quad = MakeQuad(Eigen::Vector3f(0, 0, 2), Eigen::Vector3f(0.2f, 0, 0),
                             Eigen::Vector3f(0, -0.2f, 0), 5);
  const PinholeCamera cam = PinholeCamera::KinectV1().Scaled(160, 120);
  RenderedFrame in_thread, here;
  std::thread worker([&] {
    DrawItem it;
    it.mesh = r->Upload(quad);
    r->Render({it}, Lighting(), cam, Eigen::Isometry3d::Identity(), &in_thread);
  });
  DrawItem it;
  it.mesh = local->Upload(quad);
  local->Render({it}, Lighting(), cam, Eigen::Isometry3d::Identity(), &here);
  worker.join();
  EXPECT_GT(cv::countNonZero(in_thread.part_id == 5), 100);
  EXPECT_TRUE(SameBytes(in_thread.bgr, here.bgr));
  EXPECT_TRUE(SameBytes(in_thread.depth_m, here.depth_m));
}

TEST(CameraLutTest, FisheyeUsesOnlyTheFacesItSees) {
  const FisheyeCamera narrow = FisheyeCamera::Equidistant(320, 240, 80.0 * kPi / 180.0);
  EXPECT_EQ(render::BuildCameraLut(narrow, 0).views.size(), 1u);
  const FisheyeCamera half = FisheyeCamera::Equidistant(320, 240, 170.0 * kPi / 180.0);
  EXPECT_EQ(render::BuildCameraLut(half, 0).views.size(), 5u);
  const FisheyeCamera wide = FisheyeCamera::Equidistant(320, 240, 185.0 * kPi / 180.0);
  const render::CameraLut lut = render::BuildCameraLut(wide, 0);
  ASSERT_EQ(lut.views.size(), 5u);  // the back face is never seen below 270 degrees
  // The side faces contribute slivers only, not whole faces.
  for (std::size_t k = 1; k < lut.views.size(); ++k) {
    EXPECT_LT(lut.views[k].width_px * lut.views[k].height_px,
              lut.views[0].width_px * lut.views[0].height_px * 3 / 5);
  }
}

// A floor with a box above it: the floor under the box (in the light's direction) is darker.
TEST(RendererTest, ShadowsDarkenTheFloor) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  DrawItem floor;
  floor.mesh = r->Upload(MakeQuad(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0, 0, 3),
                                  Eigen::Vector3f(3, 0, 0), 0));
  floor.casts_shadow = false;
  DrawItem box;
  box.mesh = r->Upload(MakeBox(Eigen::Vector3f(0, 0.8f, 0), Eigen::Vector3f(0.3f, 0.05f, 0.3f), 4));
  Lighting light;
  light.direction_to_light_world = Eigen::Vector3f(0, 1, 0);
  const PinholeCamera cam = PinholeCamera::KinectV1().Scaled(320, 240);
  // Looking at the floor from the side, below the box's height, so the floor under it shows.
  const Eigen::Isometry3d T = LookAt(Eigen::Vector3d(0, 0.5, 2.5), Eigen::Vector3d(0, 0, 0));
  RenderedFrame f;
  r->Render({floor, box}, light, cam, T, &f);
  const Eigen::Isometry3d Tcw = T.inverse();
  auto gray = [&](const Eigen::Vector3d& world) {
    const Eigen::Vector2d px = *cam.Project(Tcw * world);
    const cv::Vec3b c = f.bgr.at<cv::Vec3b>(static_cast<int>(px.y()), static_cast<int>(px.x()));
    EXPECT_EQ(f.part_id.at<std::uint8_t>(static_cast<int>(px.y()), static_cast<int>(px.x())), 0);
    return (c[0] + c[1] + c[2]) / 3.0;
  };
  const double shadowed = gray(Eigen::Vector3d(0, 0, 0.1));
  const double lit = gray(Eigen::Vector3d(0.8, 0, 0.1));
  EXPECT_LT(shadowed, 0.7 * lit) << shadowed << " vs " << lit;

  // Without shadows both are equally lit.
  std::string error;
  std::unique_ptr<Renderer> flat = MakeRenderer(GlBackend::kAuto, &error, /*shadows=*/false);
  ASSERT_NE(flat, nullptr) << error;
  floor.mesh = flat->Upload(MakeQuad(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0, 0, 3),
                                     Eigen::Vector3f(3, 0, 0), 0));
  box.mesh = flat->Upload(MakeBox(Eigen::Vector3f(0, 0.8f, 0), Eigen::Vector3f(0.3f, 0.05f, 0.3f), 4));
  flat->Render({floor, box}, light, cam, T, &f);
  EXPECT_NEAR(gray(Eigen::Vector3d(0, 0, 0.1)), gray(Eigen::Vector3d(0.8, 0, 0.1)), 2.0);
}

// A two-bone bar bent at its joint: the tip marker lands where the CPU SkinMesh puts it.
TEST(RendererTest, SkinnedMeshFollowsCpuSkinning) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  // Bar along +y from 0 to 1 m (thin box of quads facing +z), lower half on joint 0, upper half
  // on joint 1, blended at the middle; a marker quad at the tip on joint 1 with part 9.
  Mesh m;
  m.name = "bar";
  const int rings = 11;
  for (int i = 0; i < rings; ++i) {
    const float y = i / float(rings - 1);
    for (float x : {-0.03f, 0.03f}) {
      m.positions.emplace_back(x, y, 0.0f);
      m.normals.emplace_back(0, 0, 1);
      m.colors.emplace_back(0.7f, 0.7f, 0.7f);
      m.part_ids.push_back(2);
      SkinInfluence s;
      const float w1 = std::clamp((y - 0.4f) / 0.2f, 0.0f, 1.0f);
      s.joint = {0, 1, 0, 0};
      s.weight = {1.0f - w1, w1, 0, 0};
      m.skin.push_back(s);
    }
  }
  for (int i = 0; i + 1 < rings; ++i) {
    const std::uint32_t a = 2 * i;
    m.indices.insert(m.indices.end(), {a, a + 1, a + 3, a, a + 3, a + 2});
  }
  const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
  const Mesh marker = MakeQuad(Eigen::Vector3f(0, 1.0f, 0.01f), Eigen::Vector3f(0.015f, 0, 0),
                               Eigen::Vector3f(0, 0.015f, 0), 9);
  for (int k = 0; k < 4; ++k) {
    m.positions.push_back(marker.positions[k]);
    m.normals.push_back(marker.normals[k]);
    m.colors.push_back(marker.colors[k]);
    m.part_ids.push_back(9);
    SkinInfluence s;
    s.joint = {1, 0, 0, 0};
    s.weight = {1, 0, 0, 0};
    m.skin.push_back(s);
  }
  for (auto i : marker.indices) m.indices.push_back(base + i);
  ASSERT_TRUE(m.IsValid(nullptr));

  SkinningMatrices bones;
  for (auto& b : bones) b = Eigen::Matrix4f::Identity();
  // Joint 1 bends 50 degrees about z around the pivot (0, 0.5, 0), then the whole bar moves.
  Eigen::Isometry3f bend = Eigen::Translation3f(0, 0.5f, 0) *
                           Eigen::AngleAxisf(50.0f * float(kPi) / 180.0f, Eigen::Vector3f::UnitZ()) *
                           Eigen::Translation3f(0, -0.5f, 0);
  Eigen::Isometry3f place = Eigen::Translation3f(0.1f, -0.2f, 0) * Eigen::Isometry3f::Identity();
  bones[0] = place.matrix();
  bones[1] = (place * bend).matrix();

  DrawItem it;
  it.mesh = r->Upload(m);
  it.skinning = &bones;
  const PinholeCamera cam = PinholeCamera::KinectV1().Scaled(320, 240);
  // Camera at z = 2.5 looking back at the bar along -z.
  const Eigen::Isometry3d T = LookAt(Eigen::Vector3d(0, 0.4, 2.5), Eigen::Vector3d(0, 0.4, 0));
  RenderedFrame f;
  r->Render({it}, Lighting(), cam, T, &f);

  std::vector<Eigen::Vector3f> pos, nor;
  SkinMesh(m, bones, &pos, &nor);
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) tip += pos[base + k].cast<double>() / 4.0;
  const Eigen::Vector2d px = *cam.Project(T.inverse() * tip);
  const Centroid c = LabelCentroid(f.part_id, 9);
  ASSERT_GT(c.count, 4);
  EXPECT_NEAR(c.u, px.x(), 0.5);
  EXPECT_NEAR(c.v, px.y(), 0.5);
  // The unbent tip would be far away: the bend really happened.
  const Eigen::Vector2d straight = *cam.Project(T.inverse() * Eigen::Vector3d(0.1, 0.8, 0.01));
  EXPECT_GT((straight - px).norm(), 20.0);
  // Same for the bar's upper half: a pixel on the CPU-skinned segment midpoint is part 2.
  const Eigen::Vector3d upper = (0.5 * (pos[2 * 8] + pos[2 * 8 + 1])).cast<double>();
  const Eigen::Vector2d pu = *cam.Project(T.inverse() * upper);
  EXPECT_EQ(f.part_id.at<std::uint8_t>(static_cast<int>(std::lround(pu.y())),
                                       static_cast<int>(std::lround(pu.x()))),
            2);
}

// DrawItem::shadow_mesh: the shadow pass draws the proxy, skinned by the item's matrices, and the
// main pass still draws the mesh. The proxy is the same box moved 0.7 m sideways, so the floor
// shadow moves with it while the box itself stays where it was.
TEST(RendererTest, ShadowMeshCastsInsteadOfTheMesh) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  auto skinned_box = [](const Eigen::Vector3f& c) {
    Mesh m = MakeBox(c, Eigen::Vector3f(0.2f, 0.05f, 0.2f), 4);
    SkinInfluence s;
    s.joint = {1, 0, 0, 0};
    s.weight = {1, 0, 0, 0};
    m.skin.assign(m.positions.size(), s);
    return m;
  };
  DrawItem floor;
  floor.mesh = r->Upload(MakeQuad(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0, 0, 3),
                                  Eigen::Vector3f(3, 0, 0), 0));
  floor.casts_shadow = false;
  // Rest frame: the box at x = 0.3, its proxy at x = 1.0; joint 1 moves both by -0.3 m in x.
  SkinningMatrices bones;
  for (auto& b : bones) b = Eigen::Matrix4f::Identity();
  bones[1] = (Eigen::Translation3f(-0.3f, 0, 0) * Eigen::Isometry3f::Identity()).matrix();
  DrawItem box;
  box.mesh = r->Upload(skinned_box(Eigen::Vector3f(0.3f, 0.8f, 0)));
  box.skinning = &bones;
  DrawItem with_proxy = box;
  Mesh proxy = skinned_box(Eigen::Vector3f(1.0f, 0.8f, 0));
  proxy.colors.assign(proxy.positions.size(), Eigen::Vector3f(1, 1, 1));
  with_proxy.shadow_mesh = r->Upload(proxy);

  Lighting light;
  light.direction_to_light_world = Eigen::Vector3f(0, 1, 0);
  const PinholeCamera cam = PinholeCamera::KinectV1().Scaled(320, 240);
  const Eigen::Isometry3d T = LookAt(Eigen::Vector3d(0, 0.5, 2.5), Eigen::Vector3d(0, 0, 0));
  const Eigen::Isometry3d Tcw = T.inverse();
  RenderedFrame plain, proxied;
  r->Render({floor, box}, light, cam, T, &plain);
  r->Render({floor, with_proxy}, light, cam, T, &proxied);
  auto pixel = [&](const Eigen::Vector3d& world) {
    const Eigen::Vector2d px = *cam.Project(Tcw * world);
    return cv::Point(static_cast<int>(px.x()), static_cast<int>(px.y()));
  };
  auto gray = [&](const RenderedFrame& f, const Eigen::Vector3d& world) {
    const cv::Vec3b c = f.bgr.at<cv::Vec3b>(pixel(world));
    EXPECT_EQ(f.part_id.at<std::uint8_t>(pixel(world)), 0);
    return (c[0] + c[1] + c[2]) / 3.0;
  };
  const Eigen::Vector3d under_box(0, 0, 0.1), under_proxy(0.7, 0, 0.1);
  // Without a proxy the box shadows the floor under itself, with it the floor under the proxy.
  EXPECT_LT(gray(plain, under_box), 0.7 * gray(plain, under_proxy));
  EXPECT_LT(gray(proxied, under_proxy), 0.7 * gray(proxied, under_box));
  EXPECT_NEAR(gray(proxied, under_box), gray(plain, under_proxy), 2.0);
  // The main pass draws the box, skinned, and never the proxy.
  const Eigen::Vector3d box_front(0, 0.8, 0.2), proxy_front(0.7, 0.8, 0.2);
  EXPECT_EQ(proxied.part_id.at<std::uint8_t>(pixel(box_front)), 4);
  EXPECT_EQ(proxied.part_id.at<std::uint8_t>(pixel(proxy_front)), 0);
  EXPECT_TRUE(SameBytes(plain.part_id, proxied.part_id));
  EXPECT_TRUE(SameBytes(plain.depth_m, proxied.depth_m));
}

// Under white light of exactly 1 (ambient only) a texel and a vertex colour come out as the
// sRGB codes they went in as: proves the linear colours of Upload, the shader's approximate
// sRGB decode of UNORM texels and the colour buffer's encode together. Tolerance 1 code: the
// decode is a quartic within one code of the exact curve (see kMainFragmentGlsl), and the
// encode rounds.
TEST(RendererTest, TexelsAndColoursKeepTheirSrgbCodes) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  // A 16x16 texture holding every code once per channel (blue, green and red differ), each
  // changing by at most 16 codes to a neighbouring texel: the pixel read lies up to half a
  // pixel off the texel's centre, and a texel is ~26 pixels wide, so the bilinear filter blends
  // in at most 2 % of a neighbour (0.3 code).
  Mesh quad = MakeQuad(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0.8f, 0, 0),
                       Eigen::Vector3f(0, 0.8f, 0), 1, Eigen::Vector3f(1, 1, 1));
  quad.texture = cv::Mat(16, 16, CV_8UC3);
  for (int k = 0; k < 256; ++k) {
    quad.texture.at<cv::Vec3b>(k / 16, k % 16) =
        cv::Vec3b(static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(255 - k),
                  static_cast<std::uint8_t>((k % 16) * 16 + k / 16));
  }
  // uv (0, 0) is the top-left texel; the quad's corners are (-u - v), (+u - v), (+u + v), ...
  quad.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  Lighting white;
  white.ambient_rgb = Eigen::Vector3f(1, 1, 1);
  white.directional_rgb = Eigen::Vector3f::Zero();
  DrawItem item;
  item.mesh = r->Upload(quad);
  item.casts_shadow = false;
  const PinholeCamera cam = PinholeCamera::KinectV1();
  const Eigen::Isometry3d T = LookAt(Eigen::Vector3d(0, 0, 2.0), Eigen::Vector3d(0, 0, 0));
  RenderedFrame f;
  r->Render({item}, white, cam, T, &f);
  const Eigen::Isometry3d Tcw = T.inverse();
  int worst = 0;
  for (int k = 0; k < 256; ++k) {
    // The world point at texel k's centre (texel row 0 at the top, +y world).
    const double x = -0.8 + 1.6 * ((k % 16) + 0.5) / 16.0;
    const double y = 0.8 - 1.6 * ((k / 16) + 0.5) / 16.0;
    const Eigen::Vector2d px = *cam.Project(Tcw * Eigen::Vector3d(x, y, 0));
    const cv::Vec3b got = f.bgr.at<cv::Vec3b>(static_cast<int>(std::lround(px.y())),
                                              static_cast<int>(std::lround(px.x())));
    const cv::Vec3b want = quad.texture.at<cv::Vec3b>(k / 16, k % 16);
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - want[c]));
  }
  EXPECT_LE(worst, 1);

  // Untextured: the vertex colour's codes.
  worst = 0;
  for (int k = 0; k < 256; k += 5) {
    const float v = static_cast<float>(k) / 255.0f;
    DrawItem plain;
    plain.mesh = r->Upload(MakeQuad(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0.8f, 0, 0),
                                    Eigen::Vector3f(0, 0.8f, 0), 1,
                                    Eigen::Vector3f(v, 1.0f - v, 0.5f * v)));
    plain.casts_shadow = false;
    r->Render({plain}, white, cam, T, &f);
    const cv::Vec3b got = f.bgr.at<cv::Vec3b>(cam.height_px / 2, cam.width_px / 2);
    const int want[3] = {static_cast<int>(std::lround(127.5f * v)), 255 - k, k};  // B, G, R
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - want[c]));
  }
  EXPECT_LE(worst, 1);
}

// The shadow map keeps no trace of earlier frames: a renderer that drew other shadows before
// (in its small window texture, in the full map, and a frame with no caster) gives the same
// bytes as a fresh one.
TEST(RendererTest, ShadowsOfEarlierFramesLeaveNoTrace) {
  POSEBENCH_RENDERER_OR_SKIP(used, GlBackend::kAuto);
  POSEBENCH_RENDERER_OR_SKIP(fresh, GlBackend::kAuto);
  const Mesh floor_mesh = MakeQuad(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0, 0, 3),
                                   Eigen::Vector3f(3, 0, 0), 0);
  const Mesh box_mesh =
      MakeBox(Eigen::Vector3f(0, 0.8f, 0), Eigen::Vector3f(0.3f, 0.05f, 0.3f), 4);
  Lighting light;
  light.direction_to_light_world = Eigen::Vector3f(0.2f, 1, 0.1f);
  const PinholeCamera cam = PinholeCamera::KinectV1().Scaled(320, 240);
  const Eigen::Isometry3d T = LookAt(Eigen::Vector3d(0, 1.5, 3.0), Eigen::Vector3d(0, 0, 0));
  auto scene = [&](Renderer& r, std::vector<Eigen::Vector3f> boxes) {
    DrawItem floor;
    floor.mesh = r.Upload(floor_mesh);
    floor.casts_shadow = false;
    const MeshId box = r.Upload(box_mesh);
    std::vector<DrawItem> items = {floor};
    for (const Eigen::Vector3f& at : boxes) {
      DrawItem b;
      b.mesh = box;
      b.T_world_mesh = Eigen::Translation3f(at) * Eigen::Isometry3f::Identity();
      items.push_back(b);
    }
    return items;
  };
  RenderedFrame before, after, reference;
  // Near boxes fit the window texture; boxes 5 m apart need the full map.
  for (const auto& earlier : std::vector<std::vector<Eigen::Vector3f>>{
           {{0.8f, 0, 0.5f}}, {{-4.0f, 0, 0}, {1.0f, 0, 0}}, {}}) {
    used->Render(scene(*used, earlier), light, cam, T, &before);
  }
  const std::vector<Eigen::Vector3f> now = {{-0.6f, 0, -0.3f}};
  used->Render(scene(*used, now), light, cam, T, &after);
  fresh->Render(scene(*fresh, now), light, cam, T, &reference);
  EXPECT_TRUE(SameBytes(after.bgr, reference.bgr));
  // And the last frame really had a shadow to leave behind (the one with none does not count).
  used->Render(scene(*used, {{0.8f, 0, 0.5f}}), light, cam, T, &before);
  EXPECT_FALSE(SameBytes(before.bgr, reference.bgr));
  used->Render(scene(*used, now), light, cam, T, &after);
  EXPECT_TRUE(SameBytes(after.bgr, reference.bgr));
  // Back from the full map to the window.
  used->Render(scene(*used, {{-4.0f, 0, 0}, {1.0f, 0, 0}}), light, cam, T, &before);
  used->Render(scene(*used, now), light, cam, T, &after);
  EXPECT_TRUE(SameBytes(after.bgr, reference.bgr));
}

}  // namespace
}  // namespace posebench::sim

namespace posebench::sim {
namespace {

TEST(RendererTest, ObjectIdsComeBackExactlyWithTheColourUnchanged) {
  POSEBENCH_RENDERER_OR_SKIP(r, GlBackend::kAuto);
  // Quads side by side, each with its own object id (up to 255, through the colour target's
  // alpha), one without; the same quads again with every id 0 must give the same colour.
  const int ids[] = {1, 2, 7, 128, 200, 254, 255, 0};
  std::vector<DrawItem> with, without;
  for (int k = 0; k < 8; ++k) {
    DrawItem it;
    it.mesh = r->Upload(MakeQuad(Eigen::Vector3f(-0.8f + 0.2f * k, 0, 2), Eigen::Vector3f(0.07f, 0, 0),
                                 Eigen::Vector3f(0, -0.2f, 0), 0));
    without.push_back(it);
    it.object_id = static_cast<std::uint8_t>(ids[k]);
    with.push_back(it);
  }
  for (const bool distorted : {false, true}) {
    PinholeCamera cam = PinholeCamera::KinectV1().Scaled(320, 240);
    if (distorted) cam.distortion = {0.05, -0.02, 0.0, 0.0, 0.0};  // the resampled path
    RenderedFrame a, b;
    r->Render(with, Lighting(), cam, Eigen::Isometry3d::Identity(), &a);
    r->Render(without, Lighting(), cam, Eigen::Isometry3d::Identity(), &b);
    ASSERT_EQ(a.object_id.type(), CV_8U);
    EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::countNonZero(b.object_id), 0);
    for (int k = 0; k < 8; ++k) {
      const auto p = cam.Project(Eigen::Vector3d(-0.8 + 0.2 * k, 0.0, 2));
      ASSERT_TRUE(p);
      EXPECT_EQ(a.object_id.at<std::uint8_t>(static_cast<int>(p->y()), static_cast<int>(p->x())), ids[k])
          << "quad " << k << (distorted ? " (distorted)" : "");
    }
    // The background has none.
    EXPECT_EQ(a.object_id.at<std::uint8_t>(5, 5), 0);
  }
}

}  // namespace
}  // namespace posebench::sim
