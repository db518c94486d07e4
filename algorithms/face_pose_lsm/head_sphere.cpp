#include "algorithms/face_pose_lsm/head_sphere.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include <opencv2/imgproc.hpp>

namespace posebench::face_pose_lsm {

bool HeadCircleOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (gap_px < 1) return fail("gap_px must be >= 1");
  if (close_radius_px < 0) return fail("close_radius_px must be >= 0");
  if (!(equator_tolerance_px >= 0.0)) return fail("equator_tolerance_px must be >= 0");
  if (!(neck_fraction > 0.0 && neck_fraction < 1.0)) return fail("neck_fraction must be in (0, 1)");
  if (!(min_radius_face_sd > 0.0 && max_radius_face_sd > min_radius_face_sd)) {
    return fail("min_radius_face_sd must be > 0 and below max_radius_face_sd");
  }
  if (!(smoothing > 0.0 && smoothing <= 1.0)) return fail("smoothing must be in (0, 1]");
  if (!(max_face_below_radii > 0.0)) return fail("max_face_below_radii must be > 0");
  if (!(max_jump_fraction > 0.0)) return fail("max_jump_fraction must be > 0");
  if (max_outlier_frames < 0) return fail("max_outlier_frames must be >= 0");
  return true;
}

std::vector<common::OptionField> HeadCircleOptions::Fields() {
  return {
      {"gap_px", "px", "the head's top is the first foreground run this long down a column", &gap_px},
      {"close_radius_px", "px", "radius of the closing of the head's mask before it is read", &close_radius_px},
      {"equator_tolerance_px", "px", "rows this close to the widest silhouette row make the equator", &equator_tolerance_px},
      {"neck_fraction", "fraction", "the silhouette narrowing below this fraction of the widest ends the head", &neck_fraction},
      {"min_radius_face_sd", "face sd", "smallest head radius, in face blob standard deviations", &min_radius_face_sd},
      {"max_radius_face_sd", "face sd", "largest head radius, in face blob standard deviations", &max_radius_face_sd},
      {"max_face_below_radii", "head radii", "a face's centre at most this far below its head's centre", &max_face_below_radii},
      {"smoothing", "weight", "weight of this frame's head circle in the running one (1 = none)", &smoothing},
      {"max_jump_fraction", "radii", "a circle this far from the running one (centre or radius) is an outlier", &max_jump_fraction},
      {"max_outlier_frames", "frames", "outliers persisting longer restart the running circle", &max_outlier_frames},
  };
}

namespace {

inline bool Fg(const cv::Mat& m, int x, int y) {
  return x >= 0 && y >= 0 && x < m.cols && y < m.rows && m.ptr<std::uint8_t>(y)[x] != 0;
}

}  // namespace

std::optional<HeadCircle> FindHeadCircle(const cv::Mat& foreground_image, const Eigen::Vector2d& face_centre_px,
                                         double face_sd_px, const HeadCircleOptions& o, std::string* why,
                                         cv::Mat* scratch) {
  CV_Assert(foreground_image.type() == CV_8UC1);
  // The head's region: as wide as the largest head, from well above it to below the face's
  // centre; closed (the mask's edge is ragged).
  const double w = o.max_radius_face_sd * std::max(face_sd_px, 1.0);
  const cv::Rect region = cv::Rect(static_cast<int>(std::floor(face_centre_px.x() - w - 2.0)),
                                   static_cast<int>(std::floor(face_centre_px.y() - 2.0 * w)),
                                   static_cast<int>(std::ceil(2.0 * w + 5.0)),
                                   static_cast<int>(std::ceil(2.0 * w + face_sd_px + 3.0))) &
                          cv::Rect(0, 0, foreground_image.cols, foreground_image.rows);
  if (region.empty()) {
    if (why) *why = "the face lies outside the image";
    return std::nullopt;
  }
  cv::Mat local, local_labels;
  cv::Mat& m = scratch ? scratch[0] : local;
  // One pixel of background around the region: the head's outline stays inside it.
  cv::copyMakeBorder(foreground_image(region), m, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::threshold(m, m, 0, 255, cv::THRESH_BINARY);
  if (o.close_radius_px > 0) {
    const int k = 2 * o.close_radius_px + 1;
    cv::morphologyEx(m, m, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }
  const int ox = region.x - 1, oy = region.y - 1;  // full image = local + (ox, oy)
  const int xc = static_cast<int>(std::lround(face_centre_px.x())) - ox;
  const int yc = static_cast<int>(std::lround(face_centre_px.y())) - oy;

  // The top of the head: over the columns of the face's middle, the first foreground run of
  // gap_px pixels from the region's top down (from above: holes in the face do not matter);
  // their median.
  const int half = std::max(2, static_cast<int>(0.5 * face_sd_px));
  std::vector<int> tops;
  for (int x = xc - half; x <= xc + half; ++x) {
    for (int y = 0, run = 0; y <= yc; ++y) {
      run = Fg(m, x, y) ? run + 1 : 0;
      if (run == o.gap_px) {
        tops.push_back(y - o.gap_px + 1);
        break;
      }
    }
  }
  if (tops.empty()) {
    if (why) *why = "no foreground above the face";
    return std::nullopt;
  }
  std::nth_element(tops.begin(), tops.begin() + static_cast<long>(tops.size() / 2), tops.end());
  const int y_top = tops[tops.size() / 2];
  if (y_top <= 1) {
    if (why) *why = "the head reaches above the region searched (or the image's top)";
    return std::nullopt;
  }
  // The head is the connected part of the mask at its top: other things in the region are not
  // it, and a hole in the face, open to one side or not, does not narrow its outline.
  cv::Mat& labels = scratch ? scratch[1] : local_labels;
  cv::connectedComponents(m, labels, 8, CV_32S);
  int label = 0;
  for (int x = xc - half; x <= xc + half && label == 0; ++x) {
    if (x >= 0 && x < labels.cols) label = labels.at<int>(y_top, x);
  }
  if (label == 0) {
    if (why) *why = "no head at the top of the face's column";
    return std::nullopt;
  }

  // Down from the top, row by row: the head's extent, until it narrows into the chin or neck
  // (or reaches a little below the face's centre).
  struct Row {
    int y, left, right;
  };
  std::vector<Row> rows;
  int widest = 0;
  const int y_end = std::min(m.rows - 2, yc + static_cast<int>(face_sd_px));
  for (int y = y_top; y <= y_end; ++y) {
    const int* row = labels.ptr<int>(y);
    int l = -1, r = -1;
    for (int x = 0; x < labels.cols; ++x) {
      if (row[x] != label) continue;
      if (l < 0) l = x;
      r = x;
    }
    if (l < 0) break;
    const int width = r - l + 1;
    if (widest > 0 && width < o.neck_fraction * widest) break;
    widest = std::max(widest, width);
    rows.push_back({y, l, r});
  }
  if (rows.empty()) {
    if (why) *why = "no head silhouette above the face";
    return std::nullopt;
  }
  double sum_l = 0, sum_r = 0;
  int n = 0;
  for (const Row& row : rows) {
    if (row.right - row.left + 1 + o.equator_tolerance_px < widest) continue;
    sum_l += row.left;
    sum_r += row.right;
    ++n;
  }
  HeadCircle c;
  // Pixel centres: a run from l to r spans [l - 0.5, r + 0.5].
  c.radius_px = 0.5 * ((sum_r - sum_l) / n + 1.0);
  c.centre_px = Eigen::Vector2d(0.5 * (sum_l + sum_r) / n + ox, y_top - 0.5 + c.radius_px + oy);
  if (c.radius_px < o.min_radius_face_sd * face_sd_px || c.radius_px > o.max_radius_face_sd * face_sd_px) {
    if (why) {
      *why = "head silhouette of radius " + std::to_string(static_cast<int>(std::lround(c.radius_px))) +
             " px for a face of sd " + std::to_string(static_cast<int>(std::lround(face_sd_px))) + " px";
    }
    return std::nullopt;
  }
  // A face lies on its head: its centre within the head's width and between the crown and a
  // little below the chin. A blob elsewhere (the skin of a neckline, a hand below a head) has
  // found some other outline.
  const Eigen::Vector2d d = face_centre_px - c.centre_px;
  if (std::abs(d.x()) > c.radius_px || d.y() < -c.radius_px || d.y() > o.max_face_below_radii * c.radius_px) {
    if (why) *why = "the face's centre lies off the head's outline found above it";
    return std::nullopt;
  }
  return c;
}

std::optional<Eigen::Vector3d> PixelRay(const common::CameraModel& camera, const Eigen::Vector2d& pixel_px) {
  if (const auto* pinhole = std::get_if<common::PinholeCamera>(&camera)) {
    return pinhole->Unproject(pixel_px).normalized();
  }
  return std::get<common::FisheyeCamera>(camera).Unproject(pixel_px);
}

std::optional<HeadSphere> HeadSphere::FromCircle(const common::CameraModel& camera,
                                                 const Eigen::Isometry3d& T_world_camera, const HeadCircle& circle) {
  if (!(circle.radius_px > 0.0)) return std::nullopt;
  const auto centre = PixelRay(camera, circle.centre_px);
  const auto left = PixelRay(camera, circle.centre_px - Eigen::Vector2d(circle.radius_px, 0.0));
  const auto right = PixelRay(camera, circle.centre_px + Eigen::Vector2d(circle.radius_px, 0.0));
  if (!centre || !left || !right) return std::nullopt;
  // The angular radius: the mean of the two sides' (the outline of an off-axis sphere is not
  // quite a circle in the image).
  const double alpha = 0.5 * (std::acos(std::clamp(centre->dot(*left), -1.0, 1.0)) +
                              std::acos(std::clamp(centre->dot(*right), -1.0, 1.0)));
  if (!(alpha > 1e-6 && alpha < 0.5 * 3.14159265358979323846)) return std::nullopt;
  HeadSphere s;
  s.camera_ = camera;
  s.centre_ = *centre / std::sin(alpha);
  // The head's view frame: z towards the camera, y world up made perpendicular to it, x = y x z
  // (the camera's +x side for an upright camera).
  const Eigen::Vector3d z = -centre->normalized();
  const Eigen::Vector3d up = T_world_camera.linear().transpose() * Eigen::Vector3d::UnitY();
  Eigen::Vector3d y = up - up.dot(z) * z;
  if (y.norm() < 1e-6) return std::nullopt;  // looking straight down at the head
  y.normalize();
  const Eigen::Vector3d x = y.cross(z);
  s.head_from_camera_.row(0) = x.transpose();
  s.head_from_camera_.row(1) = y.transpose();
  s.head_from_camera_.row(2) = z.transpose();
  return s;
}

std::optional<HeadSphere::Point> HeadSphere::Unproject(const Eigen::Vector2d& pixel_px) const {
  const auto ray = PixelRay(camera_, pixel_px);
  if (!ray) return std::nullopt;
  // |t d - C| = 1: t^2 - 2 t d.C + |C|^2 - 1 = 0, the nearer root.
  const double dc = ray->dot(centre_);
  const double disc = dc * dc - (centre_.squaredNorm() - 1.0);
  if (disc < 0.0) return std::nullopt;
  const double t = dc - std::sqrt(disc);
  if (!(t > 0.0)) return std::nullopt;
  const Eigen::Vector3d point = t * *ray;
  const Eigen::Vector3d n = head_from_camera_ * (point - centre_);
  Point p;
  p.longitude_rad = std::atan2(n.x(), n.z());
  p.latitude_rad = std::asin(std::clamp(n.y(), -1.0, 1.0));
  p.viewing_angle_rad = std::acos(std::clamp((point - centre_).dot(-*ray), -1.0, 1.0));
  return p;
}

std::optional<Eigen::Vector2d> HeadSphere::Project(double longitude_rad, double latitude_rad) const {
  const Eigen::Vector3d n_head(std::cos(latitude_rad) * std::sin(longitude_rad), std::sin(latitude_rad),
                               std::cos(latitude_rad) * std::cos(longitude_rad));
  const Eigen::Vector3d n = head_from_camera_.transpose() * n_head;
  const Eigen::Vector3d point = centre_ + n;
  if (n.dot(-point) <= 0.0) return std::nullopt;  // faces away from the camera
  return common::Project(camera_, point);
}

}  // namespace posebench::face_pose_lsm
