#include "sim/render/camera_lut.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <climits>
#include <cmath>

namespace posebench::sim::render {
namespace {

// The six cube faces as rotations camera <- face (columns: the face's x, y, z axes in camera
// coordinates; every face frame is right-handed with OpenCV axes).
std::array<Eigen::Matrix3d, 6> CubeFaceRotations() {
  std::array<Eigen::Matrix3d, 6> r;
  auto make = [](Eigen::Vector3d x, Eigen::Vector3d y, Eigen::Vector3d z) {
    Eigen::Matrix3d m;
    m.col(0) = x;
    m.col(1) = y;
    m.col(2) = z;
    return m;
  };
  using V = Eigen::Vector3d;
  r[0] = make(V(1, 0, 0), V(0, 1, 0), V(0, 0, 1));    // front (+z)
  r[1] = make(V(0, 0, -1), V(0, 1, 0), V(1, 0, 0));   // right (+x)
  r[2] = make(V(0, 0, 1), V(0, 1, 0), V(-1, 0, 0));   // left (-x)
  r[3] = make(V(1, 0, 0), V(0, 0, -1), V(0, 1, 0));   // down (+y)
  r[4] = make(V(1, 0, 0), V(0, 0, 1), V(0, -1, 0));   // up (-y)
  r[5] = make(V(-1, 0, 0), V(0, 1, 0), V(0, 0, -1));  // back (-z)
  return r;
}

int FaceOf(const Eigen::Vector3d& d) {
  const double ax = std::abs(d.x()), ay = std::abs(d.y()), az = std::abs(d.z());
  if (az >= ax && az >= ay) return d.z() >= 0 ? 0 : 5;
  if (ax >= ay) return d.x() >= 0 ? 1 : 2;
  return d.y() >= 0 ? 3 : 4;
}

struct Box {
  int u0 = INT_MAX, v0 = INT_MAX, u1 = INT_MIN, v1 = INT_MIN;
  bool empty() const { return u1 < u0; }
  void Add(int u, int v) {
    u0 = std::min(u0, u);
    v0 = std::min(v0, v);
    u1 = std::max(u1, u);
    v1 = std::max(v1, v);
  }
};

int Nearest(double x, int size) {
  return std::clamp(static_cast<int>(std::lround(x)), 0, size - 1);
}

void Finish(const std::vector<Box>& boxes, const std::vector<PinholeView>& full,
            const std::vector<int>& pixel_view, const std::vector<std::int32_t>& pixel_u,
            const std::vector<std::int32_t>& pixel_v, CameraLut* lut) {
  // Each view shrinks to the box of pixels the table uses, with the principal point shifted so
  // that the remaining pixels keep exactly their rays.
  std::vector<int> view_of_full(full.size(), -1);
  std::vector<Box> kept;
  int x = 0, h = 0;
  for (std::size_t f = 0; f < full.size(); ++f) {
    if (boxes[f].empty()) continue;
    PinholeView v = full[f];
    v.cx_px -= boxes[f].u0;
    v.cy_px -= boxes[f].v0;
    v.width_px = boxes[f].u1 - boxes[f].u0 + 1;
    v.height_px = boxes[f].v1 - boxes[f].v0 + 1;
    v.atlas_x_px = x;
    x += v.width_px;
    h = std::max(h, v.height_px);
    view_of_full[f] = static_cast<int>(lut->views.size());
    lut->views.push_back(v);
    kept.push_back(boxes[f]);
  }
  lut->atlas_width_px = x;
  lut->atlas_height_px = h;
  const std::size_t n = pixel_view.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (pixel_view[i] < 0) continue;
    const int k = view_of_full[pixel_view[i]];
    const PinholeView& v = lut->views[k];
    const int col = v.atlas_x_px + pixel_u[i] - kept[k].u0;
    const int row = pixel_v[i] - kept[k].v0;
    lut->source_index[i] = row * lut->atlas_width_px + col;
  }
}

CameraLut BuildPinhole(const common::PinholeCamera& c) {
  CameraLut lut;
  lut.width_px = c.width_px;
  lut.height_px = c.height_px;
  PinholeView ideal;
  ideal.fx_px = c.fx_px;
  ideal.fy_px = c.fy_px;
  ideal.cx_px = c.cx_px;
  ideal.cy_px = c.cy_px;
  const bool distorted = std::any_of(c.distortion.begin(), c.distortion.end(),
                                     [](double k) { return k != 0.0; });
  if (!distorted) {
    ideal.width_px = c.width_px;
    ideal.height_px = c.height_px;
    lut.views.push_back(ideal);
    lut.atlas_width_px = c.width_px;
    lut.atlas_height_px = c.height_px;
    lut.direct = true;
    return lut;
  }
  // The ideal pinhole keeps f and shifts c so that it covers every undistorted output ray; its
  // size is capped (at 3x the output per side) against pathological distortion.
  const std::size_t n = static_cast<std::size_t>(c.width_px) * c.height_px;
  lut.source_index.assign(n, -1);
  lut.depth_scale.assign(n, 1.0f);
  std::vector<int> pixel_view(n, 0);
  std::vector<std::int32_t> pu(n), pv(n);
  const double lo_u = -c.width_px, hi_u = 2.0 * c.width_px;
  const double lo_v = -c.height_px, hi_v = 2.0 * c.height_px;
  Box box;
  for (int v = 0; v < c.height_px; ++v) {
    for (int u = 0; u < c.width_px; ++u) {
      const Eigen::Vector3d ray = c.Unproject(Eigen::Vector2d(u, v));
      const double iu = std::clamp(c.fx_px * ray.x() + c.cx_px, lo_u, hi_u);
      const double iv = std::clamp(c.fy_px * ray.y() + c.cy_px, lo_v, hi_v);
      const std::size_t i = static_cast<std::size_t>(v) * c.width_px + u;
      pu[i] = static_cast<std::int32_t>(std::lround(iu));
      pv[i] = static_cast<std::int32_t>(std::lround(iv));
      box.Add(pu[i], pv[i]);
    }
  }
  // Pixel coordinates relative to an unshifted "full" view whose principal point is c; Finish
  // shifts it by the box corner.
  ideal.width_px = box.u1 + 1;
  ideal.height_px = box.v1 + 1;
  Finish({box}, {ideal}, pixel_view, pu, pv, &lut);
  return lut;
}

CameraLut BuildFisheye(const common::FisheyeCamera& c, int face_px) {
  CameraLut lut;
  lut.width_px = c.width_px;
  lut.height_px = c.height_px;
  const std::array<Eigen::Matrix3d, 6> rot = CubeFaceRotations();
  const double f = 0.5 * face_px;
  const double cc = 0.5 * face_px - 0.5;
  std::vector<PinholeView> full(6);
  for (int k = 0; k < 6; ++k) {
    full[k].R_camera_view = rot[k];
    full[k].fx_px = full[k].fy_px = f;
    full[k].cx_px = full[k].cy_px = cc;
    full[k].width_px = full[k].height_px = face_px;
  }
  const std::size_t n = static_cast<std::size_t>(c.width_px) * c.height_px;
  lut.source_index.assign(n, -1);
  lut.depth_scale.assign(n, 0.0f);
  std::vector<int> pixel_view(n, -1);
  std::vector<std::int32_t> pu(n, 0), pv(n, 0);
  std::vector<Box> boxes(6);
  for (int v = 0; v < c.height_px; ++v) {
    for (int u = 0; u < c.width_px; ++u) {
      const std::optional<Eigen::Vector3d> ray = c.Unproject(Eigen::Vector2d(u, v));
      if (!ray) continue;
      const int k = FaceOf(*ray);
      const Eigen::Vector3d q = rot[k].transpose() * *ray;  // q.z() > 0 by construction
      const int fu = Nearest(f * q.x() / q.z() + cc, face_px);
      const int fv = Nearest(f * q.y() / q.z() + cc, face_px);
      const std::size_t i = static_cast<std::size_t>(v) * c.width_px + u;
      pixel_view[i] = k;
      pu[i] = fu;
      pv[i] = fv;
      boxes[k].Add(fu, fv);
      // The sample is the surface point on the face pixel's centre ray at face depth z_f:
      // P_face = z_f * (x, y, 1), so its camera z is z_f * (row 2 of R) . (x, y, 1).
      const Eigen::Vector3d centre_ray((fu - cc) / f, (fv - cc) / f, 1.0);
      lut.depth_scale[i] = static_cast<float>(rot[k].row(2).dot(centre_ray));
    }
  }
  Finish(boxes, full, pixel_view, pu, pv, &lut);
  return lut;
}

}  // namespace

int AutoCubeFacePx(const common::FisheyeCamera& c) {
  // Largest dtheta_d/dtheta over the imaged field, sampled finely (Kannala-Brandt polynomials
  // are smooth); a face pixel at the face centre spans 2 / face_px radians.
  double max_slope = 0.0;
  const int samples = 512;
  for (int i = 0; i < samples; ++i) {
    const double t0 = c.max_theta_rad * i / samples;
    const double t1 = c.max_theta_rad * (i + 1) / samples;
    max_slope = std::max(max_slope, (c.DistortTheta(t1) - c.DistortTheta(t0)) / (t1 - t0));
  }
  const double px = 2.0 * std::max(c.fx_px, c.fy_px) * std::max(max_slope, 1e-3);
  const int rounded = (static_cast<int>(std::ceil(px)) + 3) / 4 * 4;
  return std::clamp(rounded, 8, 4096);
}

CameraLut BuildCameraLut(const common::CameraModel& camera, int cube_face_px) {
  if (const auto* p = std::get_if<common::PinholeCamera>(&camera)) return BuildPinhole(*p);
  const auto& fe = std::get<common::FisheyeCamera>(camera);
  return BuildFisheye(fe, cube_face_px > 0 ? cube_face_px : AutoCubeFacePx(fe));
}

}  // namespace posebench::sim::render
