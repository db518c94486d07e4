#include "algorithms/torso_rgbd/shoulders.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "algorithms/common/rotation.h"

namespace posebench::torso_rgbd {
namespace {

bool Fail(std::string* error, const char* message) {
  if (error) *error = message;
  return false;
}

}  // namespace

bool FaceArea::LineIntersects(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double scale) const {
  // In the whitened frame the ellipse (x - c)^T cov^-1 (x - c) = (2 scale)^2 is a circle.
  const Eigen::LLT<Eigen::Matrix2d> llt(cov_px2);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::Vector2d q = llt.matrixL().solve(p - centre_px);
  const Eigen::Vector2d e = llt.matrixL().solve(d);
  const double e2 = e.squaredNorm();
  if (!(e2 > 0.0)) return false;
  // Distance of the origin from the line q + s e.
  const double cross = q.x() * e.y() - q.y() * e.x();
  const double dist2 = cross * cross / e2;
  const double radius = 2.0 * scale;
  return dist2 <= radius * radius;
}

double FaceArea::WidthPx() const { return 4.0 * std::sqrt(std::max(cov_px2(0, 0), 0.0)); }

bool ShoulderDetectionOptions::IsValid(std::string* error) const {
  if (!(neck_max_beside_h > 0.0) || !(neck_max_below_h > 0.0)) return Fail(error, "neck_max_beside_h and neck_max_below_h must be > 0");
  if (!(shoulder_max_beside_h > 0.0) || !(shoulder_max_below_h > 0.0) || !(shoulder_max_above_h >= 0.0)) {
    return Fail(error, "shoulder_max_beside_h and shoulder_max_below_h must be > 0, shoulder_max_above_h >= 0");
  }
  if (!(acromial_min_curvature >= 0.0) || !(axillary_min_curvature >= 0.0)) {
    return Fail(error, "acromial_min_curvature and axillary_min_curvature must be >= 0");
  }
  if (!(face_area_scale > 0.0)) return Fail(error, "face_area_scale must be > 0");
  if (!(shoulder_area_radius_h > 0.0) || !(armpit_to_joint_h >= 0.0)) {
    return Fail(error, "shoulder_area_radius_h must be > 0, armpit_to_joint_h >= 0");
  }
  if (pixel_stride < 1) return Fail(error, "pixel_stride must be >= 1");
  if (min_area_points < 4) return Fail(error, "min_area_points must be >= 4");
  if (!(min_sphere_radius_h > 0.0) || !(max_sphere_radius_h >= min_sphere_radius_h)) {
    return Fail(error, "need 0 < min_sphere_radius_h <= max_sphere_radius_h");
  }
  return true;
}

std::vector<common::OptionField> ShoulderDetectionOptions::Fields() {
  return {{"neck_max_beside_h", "fraction of H", "neck within this sideways of the face", &neck_max_beside_h},
          {"neck_max_below_h", "fraction of H", "neck within this below the face centre", &neck_max_below_h},
          {"shoulder_max_beside_h", "fraction of H", "shoulder points within this sideways of the face",
           &shoulder_max_beside_h},
          {"shoulder_max_above_h", "fraction of H", "shoulder points from this above the face centre",
           &shoulder_max_above_h},
          {"shoulder_max_below_h", "fraction of H", "shoulder points to this below the face centre",
           &shoulder_max_below_h},
          {"acromial_min_curvature", "face widths^-1", "acromial points' convexity at least", &acromial_min_curvature},
          {"axillary_min_curvature", "face widths^-1", "axillary points' concavity at least", &axillary_min_curvature},
          {"face_area_scale", "", "face ellipse scale of the tangent and normal tests", &face_area_scale},
          {"shoulder_area_radius_h", "fraction of H", "2D shoulder area's radius", &shoulder_area_radius_h},
          {"armpit_to_joint_h", "fraction of H", "shoulder area's centre from an axillary point", &armpit_to_joint_h},
          {"pixel_stride", "px", "shoulder area points every this many pixels", &pixel_stride},
          {"min_area_points", "", "fewest points for a shoulder sphere", &min_area_points},
          {"min_sphere_radius_h", "fraction of H", "shoulder sphere's smallest radius", &min_sphere_radius_h},
          {"max_sphere_radius_h", "fraction of H", "shoulder sphere's largest radius", &max_sphere_radius_h}};
}

const ShoulderDetection& ShoulderDetector::Detect(const Silhouette& silhouette, const FaceArea& face,
                                                  const UserScale& scale, const cv::Mat& depth_m,
                                                  const CameraRays& rays) {
  ShoulderDetection& r = result_;
  r.neck_found[0] = r.neck_found[1] = false;
  r.neck_index[0] = r.neck_index[1] = -1;
  r.points_tested = 0;
  r.candidates.clear();
  r.area_points_m.clear();
  if (!silhouette.ok) return r;
  const std::vector<Eigen::Vector2d>& pts = silhouette.points_px;
  const int n = static_cast<int>(pts.size());
  const Eigen::Vector2d fc = face.centre_px;

  // 1. The neck on each side: the most concave point next to the face.
  double neck_beside_px[2] = {0.5 * face.WidthPx(), 0.5 * face.WidthPx()};
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? -1.0 : 1.0;
    double best = 0.0;
    for (int i = 0; i < n; ++i) {
      const double dx = (pts[i].x() - fc.x()) * s, dy = pts[i].y() - fc.y();
      if (dx < 0.0 || dx > scale.Px(options_.neck_max_beside_h) || dy < 0.0 || dy > scale.Px(options_.neck_max_below_h)) {
        continue;
      }
      if (silhouette.curvature[i] > best) {
        best = silhouette.curvature[i];
        r.neck_found[side] = true;
        r.neck_index[side] = i;
        neck_beside_px[side] = dx;
      }
    }
  }

  // 2. Runs of outline points beyond the neck that pass the curvature and face-area tests.
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? -1.0 : 1.0;
    auto in_bounds = [&](int i) {
      const double dx = (pts[i].x() - fc.x()) * s, dy = pts[i].y() - fc.y();
      return dx > neck_beside_px[side] && dx <= scale.Px(options_.shoulder_max_beside_h) &&
             dy >= -scale.Px(options_.shoulder_max_above_h) && dy <= scale.Px(options_.shoulder_max_below_h);
    };
    for (int i = 0; i < n; ++i) r.points_tested += in_bounds(i) ? 1 : 0;
    for (const ShoulderPointKind kind : {ShoulderPointKind::kAcromial, ShoulderPointKind::kAxillary}) {
      auto passes = [&](int i) {
        if (!in_bounds(i)) return false;
        const double k = silhouette.curvature[i];
        const Eigen::Vector2d& t = silhouette.tangents[i];
        if (kind == ShoulderPointKind::kAcromial) {
          return k <= -options_.acromial_min_curvature && face.LineIntersects(pts[i], t, options_.face_area_scale);
        }
        return k >= options_.axillary_min_curvature &&
               face.LineIntersects(pts[i], Eigen::Vector2d(-t.y(), t.x()), options_.face_area_scale);
      };
      // Start the scan at a point that fails, so that no run wraps around the start.
      int start = -1;
      for (int i = 0; i < n && start < 0; ++i) {
        if (!passes(i)) start = i;
      }
      if (start < 0) continue;  // every point passes: no structure to find
      int run_best = -1;
      for (int step = 1; step <= n; ++step) {
        const int i = (start + step) % n;
        if (passes(i)) {
          const double k = silhouette.curvature[i];
          if (run_best < 0 || (kind == ShoulderPointKind::kAcromial ? k < silhouette.curvature[run_best]
                                                                    : k > silhouette.curvature[run_best])) {
            run_best = i;
          }
        } else if (run_best >= 0) {
          AddCandidate(silhouette, face, scale, depth_m, rays, kind, side == 0 ? -1 : 1, run_best);
          run_best = -1;
        }
      }
    }
  }
  return r;
}

void ShoulderDetector::AddCandidate(const Silhouette& silhouette, const FaceArea& face, const UserScale& scale,
                                    const cv::Mat& depth_m, const CameraRays& rays, ShoulderPointKind kind,
                                    int side, int index) {
  ShoulderCandidate c;
  c.kind = kind;
  c.image_side = side;
  c.outline_index = index;
  c.point_px = silhouette.points_px[static_cast<std::size_t>(index)];
  c.curvature = silhouette.curvature[static_cast<std::size_t>(index)];
  const Eigen::Vector2d t = silhouette.tangents[static_cast<std::size_t>(index)];
  Eigen::Vector2d normal(-t.y(), t.x());
  const double radius_px = scale.Px(options_.shoulder_area_radius_h);
  auto in_mask = [&](const Eigen::Vector2d& p) {
    const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
    return x >= 0 && y >= 0 && x < silhouette.mask.cols && y < silhouette.mask.rows &&
           silhouette.mask.at<std::uint8_t>(y, x) != 0;
  };
  if (kind == ShoulderPointKind::kAcromial) {
    // Inward: the side of the outline the user's pixels are on.
    if (!in_mask(c.point_px + normal * 0.5 * radius_px)) normal = -normal;
    c.area_centre_px = c.point_px + normal * radius_px;
  } else {
    if (normal.dot(face.centre_px - c.point_px) < 0.0) normal = -normal;
    c.area_centre_px = c.point_px + normal * scale.Px(options_.armpit_to_joint_h);
  }
  if (!in_mask(c.area_centre_px)) return;

  // 3. The area: the user's pixels within the disk, connected to its centre in the image and
  // within one area radius of its depth (a hand raised in front of the shoulder is not the
  // shoulder).
  const int cx = static_cast<int>(std::lround(c.area_centre_px.x())), cy = static_cast<int>(std::lround(c.area_centre_px.y()));
  const float zc = depth_m.at<float>(cy, cx);
  if (!(zc > 0.0f)) return;
  const double radius_m = options_.shoulder_area_radius_h * scale.height_m;
  const float max_dz = static_cast<float>(1.5 * radius_m);
  const int r = static_cast<int>(std::ceil(radius_px));
  const cv::Rect box = cv::Rect(cx - r, cy - r, 2 * r + 1, 2 * r + 1) & cv::Rect(0, 0, depth_m.cols, depth_m.rows);
  if (visited_.size() != depth_m.size()) visited_ = cv::Mat::zeros(depth_m.size(), CV_8U);
  area_points_.clear();
  stack_.clear();
  stack_.push_back(cy * depth_m.cols + cx);
  visited_.at<std::uint8_t>(cy, cx) = 1;
  touched_.clear();  // to clear visited_ afterwards without a full-image pass
  touched_.push_back(stack_.back());
  const double r2 = radius_px * radius_px;
  while (!stack_.empty()) {
    const int idx = stack_.back();
    stack_.pop_back();
    const int x = idx % depth_m.cols, y = idx / depth_m.cols;
    const float z = depth_m.at<float>(y, x);
    if ((x - cx) % options_.pixel_stride == 0 && (y - cy) % options_.pixel_stride == 0) {
      area_points_.push_back(rays.Point(x, y, z));
    }
    const int nx[4] = {x - 1, x + 1, x, x};
    const int ny[4] = {y, y, y - 1, y + 1};
    for (int k = 0; k < 4; ++k) {
      if (!box.contains(cv::Point(nx[k], ny[k]))) continue;
      if ((nx[k] - cx) * (nx[k] - cx) + (ny[k] - cy) * (ny[k] - cy) > r2) continue;
      std::uint8_t& v = visited_.at<std::uint8_t>(ny[k], nx[k]);
      if (v || !silhouette.mask.at<std::uint8_t>(ny[k], nx[k])) continue;
      const float zn = depth_m.at<float>(ny[k], nx[k]);
      if (!(zn > 0.0f) || std::abs(zn - zc) > max_dz) continue;
      v = 1;
      touched_.push_back(ny[k] * depth_m.cols + nx[k]);
      stack_.push_back(touched_.back());
    }
  }
  for (const int idx : touched_) visited_.at<std::uint8_t>(idx / depth_m.cols, idx % depth_m.cols) = 0;
  c.area_points = static_cast<int>(area_points_.size());
  if (c.area_points < options_.min_area_points) return;

  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : area_points_) mean += p;
  mean /= static_cast<double>(area_points_.size());
  SphereFitOptions sphere;
  sphere.min_radius_m = options_.min_sphere_radius_h * scale.height_m;
  sphere.max_radius_m = options_.max_sphere_radius_h * scale.height_m;
  c.sphere = FitSphere(area_points_, mean.normalized(), sphere);
  if (!c.sphere.ok) return;
  c.first_point = static_cast<int>(result_.area_points_m.size());
  result_.area_points_m.insert(result_.area_points_m.end(), area_points_.begin(), area_points_.end());
  result_.candidates.push_back(c);
}

bool PairScoringOptions::IsValid(std::string* error) const {
  if (!(torso_width_h > 0.0) || !(face_to_shoulders_h > 0.0)) {
    return Fail(error, "torso_width_h and face_to_shoulders_h must be > 0");
  }
  if (!(width_sigma_h > 0.0) || !(face_distance_sigma_h > 0.0)) return Fail(error, "width_sigma_h and face_distance_sigma_h must be > 0");
  if (!(min_score >= 0.0 && min_score <= 1.0)) return Fail(error, "min_score must be in [0, 1]");
  if (!(max_roll_deg > 0.0 && max_roll_deg <= 90.0)) return Fail(error, "max_roll_deg must be in (0, 90]");
  return true;
}

std::vector<common::OptionField> PairScoringOptions::Fields() {
  return {{"torso_width_h", "fraction of H", "expected shoulder-to-shoulder width (paper: about 0.25)", &torso_width_h},
          {"face_to_shoulders_h", "fraction of H", "expected face centroid to shoulder midpoint (paper: about 0.18)",
           &face_to_shoulders_h},
          {"width_sigma_h", "fraction of H", "width criterion's sigma", &width_sigma_h},
          {"face_distance_sigma_h", "fraction of H", "face distance criterion's sigma", &face_distance_sigma_h},
          {"min_score", "", "lowest pair score", &min_score},
          {"max_roll_deg", "deg", "a pair's shoulder line tilts at most this from the horizontal", &max_roll_deg}};
}

ShoulderPair ChoosePair(const std::vector<ShoulderCandidate>& candidates, const Eigen::Vector3d& face_m,
                        const Eigen::Vector3d& up_m, double height_m, const PairScoringOptions& options,
                        const std::vector<bool>* allowed) {
  ShoulderPair best;
  const double max_rise = std::sin(common::DegToRad(options.max_roll_deg));
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].image_side != -1 || (allowed && !(*allowed)[i])) continue;
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      if (candidates[j].image_side != 1 || (allowed && !(*allowed)[j])) continue;
      const Eigen::Vector3d& a = candidates[i].sphere.centre_m;
      const Eigen::Vector3d& b = candidates[j].sphere.centre_m;
      const double width = (a - b).norm();
      if (std::abs((a - b).dot(up_m)) > max_rise * width) continue;
      const double face_distance = (face_m - 0.5 * (a + b)).norm();
      const double ew = (width - options.torso_width_h * height_m) / (options.width_sigma_h * height_m);
      const double ed = (face_distance - options.face_to_shoulders_h * height_m) / (options.face_distance_sigma_h * height_m);
      const double score = std::exp(-0.5 * (ew * ew + ed * ed));
      if (score >= options.min_score && score > best.score) {
        best.found = true;
        best.right = static_cast<int>(i);
        best.left = static_cast<int>(j);
        best.score = score;
        best.width_m = width;
        best.face_distance_m = face_distance;
      }
    }
  }
  return best;
}

}  // namespace posebench::torso_rgbd
