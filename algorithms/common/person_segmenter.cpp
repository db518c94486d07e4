#include "algorithms/common/person_segmenter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Eigenvalues>

namespace posebench::common {
namespace {


bool Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

std::string Metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f m", v);
  return buf;
}

bool SameCamera(const CameraModel& a, const CameraModel& b) {
  if (a.index() != b.index()) return false;
  if (const auto* pa = std::get_if<PinholeCamera>(&a)) {
    const auto& pb = std::get<PinholeCamera>(b);
    return pa->width_px == pb.width_px && pa->height_px == pb.height_px && pa->fx_px == pb.fx_px &&
           pa->fy_px == pb.fy_px && pa->cx_px == pb.cx_px && pa->cy_px == pb.cy_px &&
           pa->distortion == pb.distortion;
  }
  const auto& fa = std::get<FisheyeCamera>(a);
  const auto& fb = std::get<FisheyeCamera>(b);
  return fa.width_px == fb.width_px && fa.height_px == fb.height_px && fa.fx_px == fb.fx_px &&
         fa.fy_px == fb.fy_px && fa.cx_px == fb.cx_px && fa.cy_px == fb.cy_px &&
         fa.distortion == fb.distortion && fa.max_theta_rad == fb.max_theta_rad;
}

}  // namespace

bool PersonSegmenterOptions::IsValidAsMember(std::string* error) const {
  std::string e;
  if (IsValid(&e)) return true;
  if (error) *error = "segmenter." + e;
  return false;
}

bool PersonSegmenterOptions::IsValid(std::string* error) const {
  if (pixel_stride < 1 || pixel_stride > 16) return Fail(error, "pixel_stride must be in [1, 16]");
  if (!(min_depth_m >= 0.0)) return Fail(error, "min_depth_m must be >= 0");
  if (!(max_depth_m > min_depth_m) || !(max_depth_m <= 50.0)) {
    return Fail(error, "max_depth_m must be > min_depth_m and <= 50");
  }
  if (!(min_height_m >= 0.0) || !(max_height_m > min_height_m)) {
    return Fail(error, "need 0 <= min_height_m < max_height_m");
  }
  if (!(cell_m >= 0.01) || !(cell_m <= 0.5)) return Fail(error, "cell_m must be in [0.01, 0.5]");
  if (!(band_cell_m >= cell_m) || !(band_cell_m <= 0.5)) {
    return Fail(error, "band_cell_m must be in [cell_m, 0.5]");
  }
  // The grid spans the horizontal range around the camera; keep it to a few million cells.
  if (max_depth_m / cell_m > 1000.0) {
    return Fail(error, "max_depth_m / cell_m must be <= 1000 (the floor grid would be too large)");
  }
  if (min_cell_points < 1) return Fail(error, "min_cell_points must be >= 1");
  if (!(max_footprint_length_m > 0.0) || !(max_footprint_width_m > 0.0)) {
    return Fail(error, "max_footprint_length_m and max_footprint_width_m must be > 0");
  }
  if (!(min_top_height_m >= 0.0) || !(max_top_height_m > min_top_height_m)) {
    return Fail(error, "need 0 <= min_top_height_m < max_top_height_m");
  }
  if (min_points < 1) return Fail(error, "min_points must be >= 1");
  if (!(box_test_min_height_m >= 0.0)) return Fail(error, "box_test_min_height_m must be >= 0");
  if (!(box_top_band_m > 0.0)) return Fail(error, "box_top_band_m must be > 0");
  if (!(box_top_ratio > 0.0)) {
    return Fail(error, "box_top_ratio must be > 0 (> 1 turns the box test off)");
  }
  if (!(box_top_fill >= 0.0) || !(box_top_fill <= 1.0)) {
    return Fail(error, "box_top_fill must be in [0, 1]");
  }
  if (!(upright_min_top_m >= 0.0)) return Fail(error, "upright_min_top_m must be >= 0");
  if (!(max_jump_m > 0.0)) return Fail(error, "max_jump_m must be > 0");
  return true;
}

std::vector<OptionField> PersonSegmenterOptions::Fields() {
  return {
      {"pixel_stride", "px", "use every n-th depth pixel along x and y", &pixel_stride},
      {"min_depth_m", "m", "depths below this are ignored", &min_depth_m},
      {"max_depth_m", "m", "depths above this (and points farther horizontally) are ignored",
       &max_depth_m},
      {"min_height_m", "m", "points lower above the floor are floor", &min_height_m},
      {"max_height_m", "m", "points higher above the floor are ceiling or wall tops",
       &max_height_m},
      {"cell_m", "m", "side of a floor-grid cell", &cell_m},
      {"band_cell_m", "m", "floor-grid cell that splits a height band into connected parts",
       &band_cell_m},
      {"min_cell_points", "", "fewest points in an occupied floor cell", &min_cell_points},
      {"max_footprint_length_m", "m", "longest footprint a person can have",
       &max_footprint_length_m},
      {"max_footprint_width_m", "m", "widest footprint a person can have", &max_footprint_width_m},
      {"min_top_height_m", "m", "lowest top a person can have (lying)", &min_top_height_m},
      {"max_top_height_m", "m", "highest top a person can have", &max_top_height_m},
      {"min_points", "", "fewest points for a person", &min_points},
      {"box_test_min_height_m", "m", "the box test applies to components taller than this",
       &box_test_min_height_m},
      {"box_top_band_m", "m", "height of the top band the box test looks at", &box_top_band_m},
      {"box_top_ratio", "fraction", "a top band spread this much of the footprint is a box",
       &box_top_ratio},
      {"box_top_fill", "fraction", "...and occupied over this much of its span", &box_top_fill},
      {"upright_min_top_m", "m", "acquisition prefers candidates at least this tall",
       &upright_min_top_m},
      {"max_jump_m", "m", "farthest a tracked person moves between frames", &max_jump_m},
  };
}

std::string PersonSegmenter::Component::Describe() const {
  const char* why = "";
  switch (reject) {
    case Reject::kNone: why = "a candidate"; break;
    case Reject::kFewPoints: why = "too few points"; break;
    case Reject::kTooLow: why = "too low"; break;
    case Reject::kTooHigh: why = "too high"; break;
    case Reject::kTooLong: why = "footprint too long"; break;
    case Reject::kTooWide: why = "footprint too wide"; break;
    case Reject::kBox: why = "box-shaped top"; break;
  }
  return std::to_string(num_points) + " points, footprint " + Metres(major_max - major_min) +
         " x " + Metres(minor_max - minor_min) + ", top " + Metres(max_y) + ": " + why;
}

PersonSegmenter::PersonSegmenter(const PersonSegmenterOptions& options) : options_(options) {}

void PersonSegmenter::Reset() { last_centroid_world_m_.reset(); }

void PersonSegmenter::UpdateRays(const CameraModel& camera, int stride) {
  if (rays_valid_ && ray_stride_ == stride && SameCamera(camera, ray_camera_)) return;
  const int w = Width(camera), h = Height(camera);
  rays_.clear();
  ray_pixel_.clear();
  for (int v = 0; v < h; v += stride) {
    for (int u = 0; u < w; u += stride) {
      const Eigen::Vector2d px(u, v);
      Eigen::Vector3f ray = Eigen::Vector3f::Zero();  // z = 0: no ray through this pixel
      if (const auto* pin = std::get_if<PinholeCamera>(&camera)) {
        ray = pin->Unproject(px).cast<float>();
      } else if (const auto r = std::get<FisheyeCamera>(camera).Unproject(px)) {
        // Depth is z along the axis, so only rays in front of the camera carry one.
        if (r->z() > 1e-3) ray = (*r / r->z()).cast<float>();
      }
      rays_.push_back(ray);
      ray_pixel_.push_back(v * w + u);
    }
  }
  ray_camera_ = camera;
  ray_stride_ = stride;
  rays_valid_ = true;
}

void PersonSegmenter::TestComponent(Component* c) const {
  const PersonSegmenterOptions& o = options_;
  const double length = c->major_max - c->major_min, width = c->minor_max - c->minor_min;
  if (c->num_points < o.min_points) {
    c->reject = Reject::kFewPoints;
  } else if (length > o.max_footprint_length_m) {
    c->reject = Reject::kTooLong;
  } else if (width > o.max_footprint_width_m) {
    c->reject = Reject::kTooWide;
  } else if (c->max_y < o.min_top_height_m) {
    c->reject = Reject::kTooLow;
  } else if (c->max_y > o.max_top_height_m) {
    c->reject = Reject::kTooHigh;
  } else {
    c->reject = Reject::kNone;
  }
}

double PersonSegmenter::TopBinM(const Component& c) const {
  return std::max(options_.cell_m, (c.top_major_max - c.top_major_min) / 63.0);
}

bool PersonSegmenter::LooksLikeBox(const Component& c) const {
  if (c.max_y < options_.box_test_min_height_m || !c.has_top) return false;
  const double spread = c.major_max - c.major_min;
  const double top_spread = c.top_major_max - c.top_major_min;
  if (!(spread > 0.0) || top_spread < options_.box_top_ratio * spread) return false;
  const int bins = static_cast<int>(top_spread / TopBinM(c)) + 1;
  return static_cast<double>(c.top_bins.count()) >= options_.box_top_fill * std::min(bins, 64);
}

int PersonSegmenter::LabelComponents(const std::vector<Eigen::Vector3f>& points, double cell_m,
                                     int min_cell_points) {
  float x_lo = std::numeric_limits<float>::max(), x_hi = -x_lo, z_lo = x_lo, z_hi = -x_lo;
  for (const Eigen::Vector3f& p : points) {
    x_lo = std::min(x_lo, p.x());
    x_hi = std::max(x_hi, p.x());
    z_lo = std::min(z_lo, p.z());
    z_hi = std::max(z_hi, p.z());
  }
  const float inv_cell = static_cast<float>(1.0 / cell_m);
  const int nx = static_cast<int>((x_hi - x_lo) * inv_cell) + 1;
  const int nz = static_cast<int>((z_hi - z_lo) * inv_cell) + 1;
  cell_count_.assign(static_cast<std::size_t>(nx) * nz, 0);
  point_cell_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int ix = std::min(nx - 1, static_cast<int>((points[i].x() - x_lo) * inv_cell));
    const int iz = std::min(nz - 1, static_cast<int>((points[i].z() - z_lo) * inv_cell));
    point_cell_[i] = iz * nx + ix;
    ++cell_count_[point_cell_[i]];
  }
  cell_label_.assign(cell_count_.size(), -1);
  int num_components = 0;
  for (int start = 0; start < nx * nz; ++start) {
    if (cell_count_[start] < min_cell_points || cell_label_[start] >= 0) continue;
    const int label = num_components++;
    stack_.clear();
    stack_.push_back(start);
    cell_label_[start] = label;
    while (!stack_.empty()) {
      const int c = stack_.back();
      stack_.pop_back();
      const int cx = c % nx, cz = c / nx;
      for (int dz = -1; dz <= 1; ++dz) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx, z = cz + dz;
          if (x < 0 || x >= nx || z < 0 || z >= nz) continue;
          const int n = z * nx + x;
          if (cell_count_[n] < min_cell_points || cell_label_[n] >= 0) continue;
          cell_label_[n] = label;
          stack_.push_back(n);
        }
      }
    }
  }
  return num_components;
}

const std::vector<Eigen::Vector3f>& PersonSegmenter::BandCluster(double low_m, double high_m) {
  band_points_.clear();
  band_cluster_.clear();
  if (!result_.found) return band_cluster_;
  for (const Eigen::Vector3f& p : result_.points_world_m) {
    if (p.y() >= low_m && p.y() <= high_m) band_points_.push_back(p);
  }
  if (band_points_.empty()) return band_cluster_;
  const int n = LabelComponents(band_points_, options_.band_cell_m, 1);
  band_counts_.assign(n, 0);
  for (std::size_t i = 0; i < band_points_.size(); ++i) ++band_counts_[cell_label_[point_cell_[i]]];
  const int best = static_cast<int>(std::max_element(band_counts_.begin(), band_counts_.end()) -
                                    band_counts_.begin());
  for (std::size_t i = 0; i < band_points_.size(); ++i) {
    if (cell_label_[point_cell_[i]] == best) band_cluster_.push_back(band_points_[i]);
  }
  return band_cluster_;
}

const PersonPoints* PersonSegmenter::FindFor(const Observation& observation,
                                             Estimate* estimate) {
  const PersonPoints& person = Find(observation);
  if (person.found) return &person;
  estimate->Fail(person.failure, person.failure_detail);
  return nullptr;
}

const PersonPoints& PersonSegmenter::Find(const Observation& observation) {
  const PersonSegmenterOptions& o = options_;
  PersonPoints& r = result_;
  r.found = false;
  r.failure_detail.clear();
  r.camera_index = -1;
  r.points_world_m.clear();
  r.num_candidates = 0;

  for (std::size_t i = 0; i < observation.cameras.size(); ++i) {
    if (observation.cameras[i].HasDepth()) {
      r.camera_index = static_cast<int>(i);
      break;
    }
  }
  if (r.camera_index < 0) {
    r.failure = Failure::kMissingInput;
    r.failure_detail = "no camera with depth";
    return r;
  }
  const CameraObservation& cam = observation.cameras[r.camera_index];
  const cv::Mat& depth = cam.depth_m;
  const int w = Width(cam.model), h = Height(cam.model);
  if (depth.type() != CV_32FC1 || depth.cols != w || depth.rows != h) {
    r.failure = Failure::kBadInput;
    r.failure_detail = "depth image of camera '" + cam.name + "' is not CV_32F " + std::to_string(w) + "x" +
               std::to_string(h) + " as its camera model";
    return r;
  }
  UpdateRays(cam.model, o.pixel_stride);
  const Eigen::Matrix3f R = cam.T_world_camera.linear().cast<float>();
  const Eigen::Vector3f t = cam.T_world_camera.translation().cast<float>();
  r.camera_center_world_m = cam.T_world_camera.translation();

  // 1-2: back-project and keep the band above the floor, within range of the camera.
  points_.clear();
  const float min_d = static_cast<float>(o.min_depth_m), max_d = static_cast<float>(o.max_depth_m);
  const float min_y = static_cast<float>(o.min_height_m),
              max_y = static_cast<float>(o.max_height_m);
  const float max_r2 = max_d * max_d;
  const float* depth_data = depth.ptr<float>(0);
  const bool continuous = depth.isContinuous();
  for (std::size_t k = 0; k < rays_.size(); ++k) {
    const Eigen::Vector3f& ray = rays_[k];
    if (ray.z() == 0.0f) continue;
    const int pixel = ray_pixel_[k];
    const float d = continuous ? depth_data[pixel] : depth.ptr<float>(pixel / w)[pixel % w];
    if (!(d >= min_d && d <= max_d)) continue;  // also drops 0 (no measurement) and NaN
    const Eigen::Vector3f p = R * (ray * d) + t;
    if (p.y() < min_y || p.y() > max_y) continue;
    const float dx = p.x() - t.x(), dz = p.z() - t.z();
    if (dx * dx + dz * dz > max_r2) continue;  // bounds the grid for wide fish-eye rays
    points_.push_back(p);
  }
  if (points_.empty()) {
    r.failure = Failure::kNoPersonFound;
    r.failure_detail = "no depth points between " + Metres(o.min_height_m) + " and " +
                       Metres(o.max_height_m) + " above the floor";
    return r;
  }

  // 3: floor grid and its 8-connected components.
  const int num_components = LabelComponents(points_, o.cell_m, o.min_cell_points);

  // 4: statistics per component. First moments and height, then the footprint's axes, then
  // extents along them (overall and of the top band).
  components_.assign(num_components, Component{});
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const int label = cell_label_[point_cell_[i]];
    if (label < 0) continue;
    Component& c = components_[label];
    const Eigen::Vector3d p = points_[i].cast<double>();
    const Eigen::Vector2d xz(p.x(), p.z());
    c.max_y = c.num_points == 0 ? p.y() : std::max(c.max_y, p.y());
    ++c.num_points;
    c.sum += p;
    c.xz_second_moment += xz * xz.transpose();
  }
  for (Component& c : components_) {
    const double n = c.num_points;
    const Eigen::Vector2d mean(c.sum.x() / n, c.sum.z() / n);
    const Eigen::Matrix2d cov = c.xz_second_moment / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    c.axis = eig.eigenvectors().col(1).normalized();  // largest eigenvalue last
    c.major_min = c.minor_min = c.top_major_min = std::numeric_limits<double>::max();
    c.major_max = c.minor_max = c.top_major_max = -std::numeric_limits<double>::max();
  }
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const int label = cell_label_[point_cell_[i]];
    if (label < 0) continue;
    Component& c = components_[label];
    const Eigen::Vector2d xz(points_[i].x(), points_[i].z());
    const double major = c.axis.dot(xz);
    const double minor = c.axis.x() * xz.y() - c.axis.y() * xz.x();
    c.major_min = std::min(c.major_min, major);
    c.major_max = std::max(c.major_max, major);
    c.minor_min = std::min(c.minor_min, minor);
    c.minor_max = std::max(c.minor_max, minor);
    if (points_[i].y() >= c.max_y - o.box_top_band_m) {
      c.has_top = true;
      c.top_major_min = std::min(c.top_major_min, major);
      c.top_major_max = std::max(c.top_major_max, major);
    }
  }
  // Which stretches of the top band's span its points occupy (for the box test).
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const int label = cell_label_[point_cell_[i]];
    if (label < 0) continue;
    Component& c = components_[label];
    if (points_[i].y() < c.max_y - o.box_top_band_m) continue;
    const double major = c.axis.dot(Eigen::Vector2d(points_[i].x(), points_[i].z()));
    const int bin = static_cast<int>((major - c.top_major_min) / TopBinM(c));
    c.top_bins.set(static_cast<std::size_t>(std::clamp(bin, 0, 63)));
  }

  // 5: the candidates; keep the track if one is near the last position, else acquire the
  // nearest candidate that does not look like a box, upright ones first. A tracked person may
  // look like a box for a while (both hands raised above the head); a new one may not.
  int tracked = -1, acquired = -1;
  bool acquired_upright = false;
  double acquired_range = 0.0;
  double best_distance = o.max_jump_m;
  for (int k = 0; k < num_components; ++k) {
    Component& c = components_[k];
    TestComponent(&c);
    if (c.reject != Reject::kNone) continue;
    ++r.num_candidates;
    const Eigen::Vector3d centroid = c.sum / c.num_points;
    if (last_centroid_world_m_) {
      const Eigen::Vector3d d = centroid - *last_centroid_world_m_;
      const double distance = std::hypot(d.x(), d.z());
      if (distance <= best_distance) {
        best_distance = distance;
        tracked = k;
      }
    }
    if (LooksLikeBox(c)) {
      c.reject = Reject::kBox;
      continue;
    }
    // The nearest upright one (a person who stands or sits; what a robot attends to first),
    // else the nearest lower one (a person lying, or furniture that passed the tests).
    const bool upright = c.max_y >= o.upright_min_top_m;
    const double range = std::hypot(centroid.x() - r.camera_center_world_m.x(),
                                    centroid.z() - r.camera_center_world_m.z());
    if (acquired < 0 || upright > acquired_upright ||
        (upright == acquired_upright && range < acquired_range)) {
      acquired = k;
      acquired_upright = upright;
      acquired_range = range;
    }
  }
  const int chosen = tracked >= 0 ? tracked : acquired;
  if (chosen < 0) {
    // Say what the biggest thing in view was and why it is not a person.
    int largest = 0;
    for (int k = 1; k < num_components; ++k) {
      if (components_[k].num_points > components_[largest].num_points) largest = k;
    }
    r.num_candidates = 0;
    r.failure = Failure::kNoPersonFound;
    r.failure_detail = std::to_string(num_components) + " objects; largest: " +
                       components_[largest].Describe();
    return r;
  }

  const Component& c = components_[chosen];
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (cell_label_[point_cell_[i]] == chosen) r.points_world_m.push_back(points_[i]);
  }
  r.found = true;
  r.centroid_world_m = c.sum / c.num_points;
  r.top_height_m = c.max_y;
  r.major_axis_xz = c.axis;
  r.footprint_length_m = c.major_max - c.major_min;
  r.footprint_width_m = c.minor_max - c.minor_min;
  last_centroid_world_m_ = r.centroid_world_m;
  return r;
}

}  // namespace posebench::common
