#include "algorithms/torso_rgbd/silhouette.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <opencv2/imgproc.hpp>

namespace posebench::torso_rgbd {

bool SilhouetteOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(depth_band_m > 0.0)) return fail("depth_band_m must be > 0");
  if (!(max_depth_step_m > 0.0) || !(depth_step_per_m2 >= 0.0)) {
    return fail("max_depth_step_m must be > 0 and depth_step_per_m2 >= 0");
  }
  if (!(knot_spacing_face_widths > 0.0) || !(min_knot_spacing_px > 0.0)) {
    return fail("knot_spacing_face_widths and min_knot_spacing_px must be > 0");
  }
  if (min_area_px < 1) return fail("min_area_px must be >= 1");
  return true;
}

std::vector<common::OptionField> SilhouetteOptions::Fields() {
  return {{"depth_band_m", "m", "user pixels within this of the face's depth", &depth_band_m},
          {"max_depth_step_m", "m", "neighbours join within this depth step (plus the z^2 term)",
           &max_depth_step_m},
          {"depth_step_per_m2", "m/m^2", "depth step's growth with z^2", &depth_step_per_m2},
          {"knot_spacing_face_widths", "face widths", "spline knot spacing",
           &knot_spacing_face_widths},
          {"min_knot_spacing_px", "px", "smallest spline knot spacing", &min_knot_spacing_px},
          {"min_area_px", "px", "fewest pixels for a silhouette", &min_area_px}};
}

namespace {

// Uniform cubic B-spline basis at local parameter t in [0, 1) and its two derivatives.
void Basis(double t, double b[4], double d1[4], double d2[4]) {
  const double t2 = t * t, t3 = t2 * t, s = 1.0 - t;
  b[0] = s * s * s / 6.0;
  b[1] = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
  b[2] = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
  b[3] = t3 / 6.0;
  d1[0] = -s * s / 2.0;
  d1[1] = (3.0 * t2 - 4.0 * t) / 2.0;
  d1[2] = (-3.0 * t2 + 2.0 * t + 1.0) / 2.0;
  d1[3] = t2 / 2.0;
  d2[0] = s;
  d2[1] = 3.0 * t - 2.0;
  d2[2] = -3.0 * t + 1.0;
  d2[3] = t;
}

}  // namespace

SplineSamples FitClosedSpline(const std::vector<Eigen::Vector2d>& outline, int num_control) {
  SplineSamples out;
  const int n = static_cast<int>(outline.size());
  const int m = std::max(4, num_control);
  if (n < 4) return out;
  // Arc-length parameter u in [0, m).
  std::vector<double> u(static_cast<std::size_t>(n));
  double length = 0.0;
  for (int i = 0; i < n; ++i) {
    u[static_cast<std::size_t>(i)] = length;
    length += (outline[static_cast<std::size_t>((i + 1) % n)] - outline[static_cast<std::size_t>(i)]).norm();
  }
  if (!(length > 0.0)) return out;
  for (double& v : u) v = v / length * m;

  Eigen::MatrixXd AtA = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXd Atb = Eigen::MatrixXd::Zero(m, 2);
  double b[4], d1[4], d2[4];
  for (int i = 0; i < n; ++i) {
    const double ui = u[static_cast<std::size_t>(i)];
    const int j = std::min(static_cast<int>(ui), m - 1);
    Basis(ui - j, b, d1, d2);
    int idx[4];
    for (int k = 0; k < 4; ++k) idx[k] = ((j - 1 + k) % m + m) % m;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) AtA(idx[r], idx[c]) += b[r] * b[c];
      Atb(idx[r], 0) += b[r] * outline[static_cast<std::size_t>(i)].x();
      Atb(idx[r], 1) += b[r] * outline[static_cast<std::size_t>(i)].y();
    }
  }
  // A little ridge keeps spans without samples (a long straight outline pixel step) solvable.
  AtA.diagonal().array() += 1e-6;
  const Eigen::MatrixXd P = AtA.ldlt().solve(Atb);

  out.points.resize(static_cast<std::size_t>(n));
  out.tangents.resize(static_cast<std::size_t>(n));
  out.curvature.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double ui = u[static_cast<std::size_t>(i)];
    const int j = std::min(static_cast<int>(ui), m - 1);
    Basis(ui - j, b, d1, d2);
    Eigen::Vector2d p = Eigen::Vector2d::Zero(), dp = Eigen::Vector2d::Zero(), ddp = Eigen::Vector2d::Zero();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d c = P.row(((j - 1 + k) % m + m) % m).transpose();
      p += b[k] * c;
      dp += d1[k] * c;
      ddp += d2[k] * c;
    }
    const double speed = dp.norm();
    out.points[static_cast<std::size_t>(i)] = p;
    out.tangents[static_cast<std::size_t>(i)] = speed > 0.0 ? Eigen::Vector2d(dp / speed) : Eigen::Vector2d::UnitX();
    out.curvature[static_cast<std::size_t>(i)] =
        speed > 0.0 ? (dp.x() * ddp.y() - dp.y() * ddp.x()) / (speed * speed * speed) : 0.0;
  }
  double area = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = outline[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& c = outline[static_cast<std::size_t>((i + 1) % n)];
    area += a.x() * c.y() - c.x() * a.y();
  }
  out.signed_area = 0.5 * area;
  return out;
}

const Silhouette& SilhouetteExtractor::Extract(const cv::Mat& depth_m, const Eigen::Vector2d& seed_px,
                                               double seed_depth_m, const cv::Rect& window_in,
                                               double face_width_px, const BodySeed* body_seed) {
  Silhouette& s = result_;
  s.ok = false;
  s.failure.clear();
  s.area_px = 0;
  s.points_px.clear();
  s.tangents.clear();
  s.curvature.clear();
  const cv::Rect window = window_in & cv::Rect(0, 0, depth_m.cols, depth_m.rows);
  s.window = window;
  if (s.mask.size() != depth_m.size()) s.mask.create(depth_m.size(), CV_8U);
  s.mask.setTo(0);
  const int sx = static_cast<int>(std::lround(seed_px.x())), sy = static_cast<int>(std::lround(seed_px.y()));
  if (!window.contains(cv::Point(sx, sy))) {
    s.failure = "face centre outside the image";
    return s;
  }

  // Flood fill from the seed over valid depths within the band, 4-connected, with the
  // distance-dependent step.
  const float low = static_cast<float>(seed_depth_m - options_.depth_band_m);
  const float high = static_cast<float>(seed_depth_m + options_.depth_band_m);
  auto inside = [&](float z) { return z > 0.0f && z >= low && z <= high; };
  // A seed pixel may be a hole: start from the nearest valid pixel in a small box whose depth
  // is within `tolerance` of the seed's.
  auto find_start = [&](int cx, int cy, double depth, double tolerance, int radius) -> int {
    for (int r = 0; r <= radius; ++r) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
          const int x = cx + dx, y = cy + dy;
          if (!window.contains(cv::Point(x, y))) continue;
          const float z = depth_m.at<float>(y, x);
          if (inside(z) && std::abs(z - depth) < tolerance) return y * depth_m.cols + x;
        }
      }
    }
    return -1;
  };
  const int face_start = find_start(sx, sy, seed_depth_m, options_.max_depth_step_m * 4, 3);
  if (face_start < 0) {
    s.failure = "no depth at the face";
    return s;
  }
  const int x0 = window.x, x1 = window.x + window.width, y0 = window.y, y1 = window.y + window.height;
  int area = 0;
  auto flood = [&](int start) {
    stack_.assign(1, start);
    s.mask.at<std::uint8_t>(start / depth_m.cols, start % depth_m.cols) = 255;
    while (!stack_.empty()) {
      const int idx = stack_.back();
      stack_.pop_back();
      ++area;
      const int x = idx % depth_m.cols, y = idx / depth_m.cols;
      const float z = depth_m.at<float>(y, x);
      const float step = static_cast<float>(options_.max_depth_step_m + options_.depth_step_per_m2 * z * z);
      const int nx[4] = {x - 1, x + 1, x, x};
      const int ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < x0 || nx[k] >= x1 || ny[k] < y0 || ny[k] >= y1) continue;
        std::uint8_t& m = s.mask.at<std::uint8_t>(ny[k], nx[k]);
        if (m) continue;
        const float zn = depth_m.at<float>(ny[k], nx[k]);
        if (!inside(zn) || std::abs(zn - z) > step) continue;
        m = 255;
        stack_.push_back(ny[k] * depth_m.cols + nx[k]);
      }
    }
  };
  flood(face_start);
  if (body_seed) {
    const int bx = static_cast<int>(std::lround(body_seed->px.x())), by = static_cast<int>(std::lround(body_seed->px.y()));
    const int body_start = find_start(bx, by, body_seed->depth_m, body_seed->tolerance_m, 3);
    if (body_start >= 0 && !s.mask.at<std::uint8_t>(body_start / depth_m.cols, body_start % depth_m.cols)) {
      flood(body_start);
      // The head and the body touch across the sensor's dropout at the jump between them (a
      // band of a pixel or two on each side): a closing joins them into one outline.
      const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5));
      cv::morphologyEx(s.mask(window), s.mask(window), cv::MORPH_CLOSE, kernel);
    }
  }
  s.area_px = area;
  if (area < options_.min_area_px) {
    s.failure = "silhouette of " + std::to_string(area) + " px < min_area_px";
    return s;
  }

  // The outline, with holes ignored.
  contours_.clear();
  cv::findContours(s.mask(window), contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, window.tl());
  std::size_t best = 0;
  for (std::size_t i = 1; i < contours_.size(); ++i) {
    if (contours_[i].size() > contours_[best].size()) best = i;
  }
  if (contours_.empty() || contours_[best].size() < 8) {
    s.failure = "no outline";
    return s;
  }
  std::vector<Eigen::Vector2d> outline;
  outline.reserve(contours_[best].size());
  for (const cv::Point& p : contours_[best]) outline.emplace_back(p.x, p.y);
  double perimeter = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) perimeter += (outline[(i + 1) % outline.size()] - outline[i]).norm();
  const double spacing = std::max(options_.min_knot_spacing_px, options_.knot_spacing_face_widths * face_width_px);
  const int num_control = std::max(8, static_cast<int>(std::lround(perimeter / spacing)));
  SplineSamples spline = FitClosedSpline(outline, num_control);
  if (spline.points.empty()) {
    s.failure = "outline too short for a spline";
    return s;
  }
  // Convex turns have the sign of the outline's orientation; concave positive means the opposite.
  const double sign = spline.signed_area >= 0.0 ? -1.0 : 1.0;
  s.points_px = std::move(spline.points);
  s.tangents = std::move(spline.tangents);
  s.curvature = std::move(spline.curvature);
  for (double& k : s.curvature) k *= sign * face_width_px;
  s.ok = true;
  return s;
}

}  // namespace posebench::torso_rgbd
