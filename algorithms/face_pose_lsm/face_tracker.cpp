#include "algorithms/face_pose_lsm/face_tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include "algorithms/common/rotation.h"

namespace posebench::face_pose_lsm {

bool Options::IsValid(std::string* error) const {
  auto nested = [&](bool ok, const char* prefix) {
    if (!ok && error) *error = prefix + *error;
    return ok;
  };
  if (!nested(skin.IsValid(error), "skin.") || !nested(lsm.IsValid(error), "lsm.") ||
      !nested(head.IsValid(error), "head.")) {
    return false;
  }
  auto fail = [error](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!(template_half_size_face_sd > 0.0)) return fail("template_half_size_face_sd must be > 0");
  if (min_template_half_size_px < 1 || max_template_half_size_px < min_template_half_size_px) {
    return fail("min_template_half_size_px must be >= 1 and at most max_template_half_size_px");
  }
  if (!(reseed_viewing_angle_deg > 0.0 && reseed_viewing_angle_deg < 90.0)) {
    return fail("reseed_viewing_angle_deg must be in (0, 90)");
  }
  if (!(seed_viewing_angle_deg > 0.0 && seed_viewing_angle_deg < reseed_viewing_angle_deg)) {
    return fail("seed_viewing_angle_deg must be in (0, reseed_viewing_angle_deg)");
  }
  if (!(patch_inside_fraction > 0.0 && patch_inside_fraction <= 1.0)) return fail("patch_inside_fraction must be in (0, 1]");
  if (!(reseed_offset_face_sd > 0.0)) return fail("reseed_offset_face_sd must be > 0");
  if (!(reseed_min_area_fraction > 0.0 && reseed_min_area_fraction < 1.0)) {
    return fail("reseed_min_area_fraction must be in (0, 1)");
  }
  if (max_missed_frames < 0) return fail("max_missed_frames must be >= 0");
  if (face_memory_frames < 0) return fail("face_memory_frames must be >= 0");
  if (!(breadth_weight >= 0.0 && breadth_weight <= 1.0)) return fail("breadth_weight must be in [0, 1]");
  if (!(frontal_min_symmetry > -1.0 && frontal_min_symmetry <= 1.0)) return fail("frontal_min_symmetry must be in (-1, 1]");
  if (!(frontal_axis_tolerance_fraction >= 0.0 && frontal_axis_tolerance_fraction < frontal_search_radius_fraction)) {
    return fail("frontal_axis_tolerance_fraction must be >= 0 and below frontal_search_radius_fraction");
  }
  if (!(start_axis_tolerance_fraction >= 0.0 && start_axis_tolerance_fraction <= frontal_search_radius_fraction)) {
    return fail("start_axis_tolerance_fraction must be >= 0 and at most frontal_search_radius_fraction");
  }
  if (!(start_timeout_s >= 0.0)) return fail("start_timeout_s must be >= 0");
  if (!(frontal_search_radius_fraction > 0.0 && frontal_search_radius_fraction < 1.0)) {
    return fail("frontal_search_radius_fraction must be in (0, 1)");
  }
  if (!(frontal_max_correction_deg > 0.0 && frontal_max_correction_deg <= 180.0)) {
    return fail("frontal_max_correction_deg must be in (0, 180]");
  }
  return true;
}

std::vector<common::OptionField> Options::Fields() {
  std::vector<common::OptionField> fields = {
      {"template_half_size_face_sd", "face sd", "template half-size in face blob standard deviations", &template_half_size_face_sd},
      {"min_template_half_size_px", "px", "smallest template half-size", &min_template_half_size_px},
      {"max_template_half_size_px", "px", "largest template half-size", &max_template_half_size_px},
      {"seed_at_texture", "", "seed templates at the best-textured face-on patch (false: at the face blob's centre)", &seed_at_texture},
      {"seed_viewing_angle_deg", "deg", "a textured seed lies within this of face-on", &seed_viewing_angle_deg},
      {"retry_failed_matches", "", "a failed match retries once from a fresh template of the last frame", &retry_failed_matches},
      {"patch_inside_fraction", "head radii", "a textured patch keeps its corners this far inside the head's outline", &patch_inside_fraction},
      {"reseed_viewing_angle_deg", "deg", "re-seed the template once its patch's centre is seen this far from face-on", &reseed_viewing_angle_deg},
      {"reseed_offset_face_sd", "face sd", "re-seed once the patch is this far from the face blob's centre", &reseed_offset_face_sd},
      {"reseed_min_area_fraction", "fraction", "re-seed once the patch's area shrinks below this fraction of its seed's", &reseed_min_area_fraction},
      {"start_face_on", "", "a new face starts once seen face-on, at its symmetry's yaw (false: at once, at 0)", &start_face_on},
      {"start_axis_tolerance_fraction", "head radii", "a start's symmetry axis at most this far from the head's centre", &start_axis_tolerance_fraction},
      {"start_timeout_s", "s", "a face not seen face-on for this long starts anyway, at its symmetry axis's yaw", &start_timeout_s},
      {"frontal_anchoring", "", "reset the yaw where the face is seen face-on (mirror symmetric about the head's centre)", &frontal_anchoring},
      {"frontal_min_symmetry", "ZNCC", "face-on: the face's correlation with its mirror image at least this", &frontal_min_symmetry},
      {"frontal_axis_tolerance_fraction", "head radii", "face-on: the symmetry axis at most this far from the head's centre", &frontal_axis_tolerance_fraction},
      {"frontal_search_radius_fraction", "head radii", "symmetry axes searched this far either side of the head's centre", &frontal_search_radius_fraction},
      {"frontal_max_correction_deg", "deg", "anchor only a yaw within this of face-on (the back of a head is symmetric too)", &frontal_max_correction_deg},
      {"patch_on_equator", "", "the sphere is centred at a template's seed height (false: at the head's)", &patch_on_equator},
      {"breadth_weight", "fraction", "the head sphere's radius: this much the track's narrowest silhouette, the rest this frame's", &breadth_weight},
      {"face_memory_frames", "frames", "a track a face this many frames stays one through other classes (0 = never)", &face_memory_frames},
      {"max_missed_frames", "frames", "a face missing from more frames in a row starts again, as a new face", &max_missed_frames},
  };
  common::AppendOptionFields("lsm.", lsm.Fields(), &fields);
  common::AppendOptionFields("head.", head.Fields(), &fields);
  common::AppendOptionFields("skin.", skin.Fields(), &fields);
  return fields;
}

FaceTracker::FaceTracker(const Options& options) : options_(options) {}

void FaceTracker::Reset() {
  faces_.clear();
  results_.clear();
}

int FaceTracker::TemplateHalfSize(const FaceObservation& obs) const {
  const double sd = std::sqrt(std::max(0.0, obs.shape_cov_px2(0, 0)));
  const int h = static_cast<int>(std::lround(options_.template_half_size_face_sd * sd));
  return std::clamp(h, options_.min_template_half_size_px, options_.max_template_half_size_px);
}

namespace {

void SetFailure(common::Failure failure, std::string detail, FaceResult* out) {
  out->has_yaw = false;
  out->failure = failure;
  out->detail = std::move(detail);
}

std::string Fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

// The failure a match's status is, with this frame's particulars.
void MatchFailure(const LsmResult& m, const LsmOptions& o, FaceResult* out) {
  switch (m.status) {
    case LsmStatus::kLeftImage:
      SetFailure(common::Failure::kTooFewPoints, "the face patch left the image", out);
      break;
    case LsmStatus::kNoTexture:
      SetFailure(common::Failure::kTooFewPoints, "the face patch has no texture to match", out);
      break;
    case LsmStatus::kNotConverged:
      SetFailure(common::Failure::kNotConverged,
                 Fmt("LSM: %.0f iterations at full resolution, last step %.3f px", m.finest_iterations, m.last_step_px), out);
      break;
    case LsmStatus::kDiverged:
      SetFailure(common::Failure::kOptimiserDiverged,
                 Fmt("LSM diverged after %.0f iterations (correlation %.2f, minimum %.2f)", m.iterations, m.correlation,
                     o.min_correlation),
                 out);
      break;
    case LsmStatus::kConverged:
      break;
  }
}

// The patch's footprint (its corners under the warp) with a margin, pixels.
cv::Rect Footprint(const Affine& warp, double half_size_px, double margin_px) {
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (const double sx : {-half_size_px, half_size_px}) {
    for (const double sy : {-half_size_px, half_size_px}) {
      const Eigen::Vector2d p = warp.Apply(sx, sy);
      x_min = std::min(x_min, p.x()), x_max = std::max(x_max, p.x());
      y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
    }
  }
  if (!(x_max - x_min < 1e5 && y_max - y_min < 1e5)) return {};
  const int x0 = static_cast<int>(std::floor(x_min - margin_px)), y0 = static_cast<int>(std::floor(y_min - margin_px));
  const int x1 = static_cast<int>(std::ceil(x_max + margin_px)), y1 = static_cast<int>(std::ceil(y_max + margin_px));
  return cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

}  // namespace

const std::vector<FaceResult>& FaceTracker::Update(double time_s, const cv::Mat& bgr, const cv::Mat& foreground,
                                                   const common::CameraModel& camera,
                                                   const Eigen::Isometry3d& T_world_camera,
                                                   const std::vector<FaceObservation>& faces) {
  CV_Assert(bgr.type() == CV_8UC3 && foreground.type() == CV_8UC1 && bgr.size() == foreground.size());
  results_.clear();
  // Frames each face has been missing for, this one included until it is seen in it.
  for (Face& f : faces_) ++f.missed_frames;
  for (const FaceObservation& obs : faces) {
    auto it = std::find_if(faces_.begin(), faces_.end(), [&obs](const Face& f) { return f.track_id == obs.track_id; });
    // Missing for more frames than max_missed_frames before this one: it turned unobserved.
    const bool lost = it == faces_.end() || it->missed_frames - 1 > options_.max_missed_frames;
    if (!obs.is_face && lost) continue;
    FaceResult& out = results_.emplace_back();
    out.is_face = obs.is_face;
    if (lost) {
      // A new face, or one that turned unobserved: it starts (again) facing the camera.
      if (it == faces_.end()) it = faces_.insert(faces_.end(), Face{});
      *it = Face{};
      it->track_id = obs.track_id;
      it->first_seen_s = time_s;
    }
    it->missed_frames = 0;
    it->face_frames += obs.is_face ? 1 : 0;
    out.reported = obs.is_face || (options_.face_memory_frames > 0 && it->face_frames >= options_.face_memory_frames);
    UpdateFace(&*it, obs, time_s, bgr, foreground, camera, T_world_camera, &out);
  }
  std::erase_if(faces_, [&](const Face& f) { return f.missed_frames > options_.max_missed_frames; });
  return results_;
}

namespace {

// The centre of the best-textured square of half-size h (the largest smaller eigenvalue of its
// structure tensor) among the pixels within `radius_px` of `centre_px` whose corners are within
// `max_corner_px` of it and whose centre is in the
// foreground (any, for an empty mask), from the pyramid's full-resolution gradients; nullopt
// when none has texture.
std::optional<Eigen::Vector2d> BestTexturedCentre(const Pyramid& pyramid, const cv::Mat& foreground,
                                                  const Eigen::Vector2d& centre_px, double radius_px,
                                                  double max_corner_px, int h, cv::Mat* scratch) {
  const cv::Mat& gx = pyramid.gx(0);
  const cv::Mat& gy = pyramid.gy(0);
  if (gx.empty()) return std::nullopt;
  cv::Mat* products = scratch;  // 3 planes: gx^2, gy^2, gx gy, then their window sums
  products[0] = gx.mul(gx);
  products[1] = gy.mul(gy);
  products[2] = gx.mul(gy);
  const cv::Size window(2 * h + 1, 2 * h + 1);
  for (int k = 0; k < 3; ++k) cv::boxFilter(products[k], products[k], -1, window, cv::Point(-1, -1), false);
  const cv::Rect& roi = pyramid.roi();
  double best = 0.0;
  std::optional<Eigen::Vector2d> at;
  const int r = static_cast<int>(std::ceil(radius_px));
  const int cx = static_cast<int>(std::lround(centre_px.x())), cy = static_cast<int>(std::lround(centre_px.y()));
  for (int y = cy - r; y <= cy + r; ++y) {
    for (int x = cx - r; x <= cx + r; ++x) {
      const double d = std::hypot(x - centre_px.x(), y - centre_px.y());
      if (d > radius_px || d + std::sqrt(2.0) * h > max_corner_px) continue;
      const int lx = x - roi.x, ly = y - roi.y;
      // The whole square inside the region, so that its sums are its own.
      if (lx - h < 0 || ly - h < 0 || lx + h >= roi.width || ly + h >= roi.height) continue;
      if (!foreground.empty() && foreground.ptr<std::uint8_t>(y)[x] == 0) continue;
      const double a = products[0].ptr<float>(ly)[lx], b = products[1].ptr<float>(ly)[lx], c = products[2].ptr<float>(ly)[lx];
      const double min_eigen = 0.5 * (a + b) - std::sqrt(0.25 * (a - b) * (a - b) + c * c);
      if (min_eigen > best) best = min_eigen, at = Eigen::Vector2d(x, y);
    }
  }
  return at;
}

}  // namespace

// The face's mirror symmetry about vertical axes near the head's centre (frontal anchoring):
// over the rows from a little above the head's centre to below the face blob's centre and
// 0.6 head radii either side of each axis, the zero-normalised correlation of the high-passed
// grey levels (the face's features, without the shading a side light lays across it) with
// their mirror image. Returns the best axis's offset from the head's centre (pixels) and its
// correlation; nullopt when the region does not fit the pyramid's.
std::optional<std::pair<double, double>> FaceSymmetry(const Pyramid& pyramid, const HeadCircle& head, double bottom_y,
                                                      double search_fraction, cv::Mat* scratch) {
  const double r = head.radius_px;
  const double half_width = 0.6 * r, search = search_fraction * r;
  const cv::Rect& roi = pyramid.roi();
  const int x0 = static_cast<int>(std::floor(head.centre_px.x() - search - half_width - 1.0)) - roi.x;
  const int x1 = static_cast<int>(std::ceil(head.centre_px.x() + search + half_width + 1.0)) - roi.x;
  const int y0 = static_cast<int>(std::floor(head.centre_px.y() - 0.2 * r)) - roi.y;
  const int y1 = static_cast<int>(std::ceil(bottom_y)) - roi.y;
  const cv::Mat& grey = pyramid.image(0);
  if (grey.empty() || x0 < 0 || y0 < 0 || x1 >= grey.cols || y1 >= grey.rows || y1 - y0 < 4) return std::nullopt;
  cv::Mat& blurred = scratch[0];
  cv::Mat& high = scratch[1];
  const cv::Mat region = grey(cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1));
  cv::GaussianBlur(region, blurred, cv::Size(), std::max(1.0, 0.15 * r));
  cv::subtract(region, blurred, high);
  const double centre = head.centre_px.x() - roi.x - x0;  // in the region
  const int steps = static_cast<int>(std::floor(2.0 * search));
  std::optional<std::pair<double, double>> best;
  for (int k = -steps; k <= steps; ++k) {
    // Axes every half pixel; the mirrored pair of a half-pixel axis lies on pixel centres.
    const double axis = std::round(2.0 * centre) / 2.0 + 0.5 * k;
    const double first = axis - std::floor(axis) > 0.25 ? 0.5 : 1.0;
    double sl = 0, sr = 0, sll = 0, srr = 0, slr = 0;
    int n = 0;
    for (int y = 0; y < high.rows; ++y) {
      const float* row = high.ptr<float>(y);
      for (double u = first; u <= half_width; u += 1.0) {
        const int l = static_cast<int>(std::lround(axis - u)), rr = static_cast<int>(std::lround(axis + u));
        if (l < 0 || rr >= high.cols) continue;
        const double a = row[l], b = row[rr];
        sl += a, sr += b, sll += a * a, srr += b * b, slr += a * b;
        ++n;
      }
    }
    if (n < 16) continue;
    const double ml = sl / n, mr = sr / n;
    const double var = (sll / n - ml * ml) * (srr / n - mr * mr);
    if (!(var > 1e-12)) continue;
    const double zncc = (slr / n - ml * mr) / std::sqrt(var);
    if (!best || zncc > best->second) best = std::make_pair(axis - centre, zncc);
  }
  return best;
}

std::optional<HeadSphere> FaceTracker::SphereAt(const Face& face, const HeadCircle& head, double row_offset_px,
                                                const common::CameraModel& camera,
                                                const Eigen::Isometry3d& T_world_camera) const {
  HeadCircle circle = head;
  circle.centre_px.y() += row_offset_px;
  circle.radius_px = options_.breadth_weight * face.breadth_radius_px + (1.0 - options_.breadth_weight) * head.radius_px;
  return HeadSphere::FromCircle(camera, T_world_camera, circle);
}

bool FaceTracker::SeedIn(const Face& face, const Pyramid& pyramid, const cv::Mat& foreground, const HeadCircle& head,
                         const FaceObservation& obs, const common::CameraModel& camera,
                         const Eigen::Isometry3d& T_world_camera, Template* tmpl, double* longitude_rad,
                         double* row_offset_px, FaceResult* out) {
  const int h = TemplateHalfSize(obs);
  Eigen::Vector2d centre = obs.centre_px;
  if (options_.seed_at_texture) {
    // The face-on disc: within the seed angle of the sub-camera point, seen nearly
    // orthographically (the head spans a few degrees).
    const double radius = head.radius_px * std::sin(common::DegToRad(options_.seed_viewing_angle_deg));
    const double inside = options_.patch_inside_fraction * head.radius_px;
    auto best = BestTexturedCentre(pyramid, foreground, head.centre_px, radius, inside, h, scratch_);
    // A head too small for a patch inside it: the face-on disc's patch, outline or not.
    if (!best) best = BestTexturedCentre(pyramid, foreground, head.centre_px, radius, 1e9, h, scratch_);
    if (best) centre = *best;
  }
  // A face blob's centre is the mouth or the chin, below the skull's outline: its sphere is
  // centred at its height whatever patch_on_equator says.
  const bool on_equator = options_.patch_on_equator || !options_.seed_at_texture;
  *row_offset_px = on_equator ? centre.y() - head.centre_px.y() : 0.0;
  const auto sphere = SphereAt(face, head, *row_offset_px, camera, T_world_camera);
  if (!sphere) {
    SetFailure(common::Failure::kTooFewPoints, "the head's outline has no sphere behind it", out);
    return false;
  }
  const LsmStatus s = tmpl->Sample(pyramid, Affine::Translation(centre), h, options_.lsm);
  if (s != LsmStatus::kConverged) {
    LsmResult m;
    m.status = s;
    MatchFailure(m, options_.lsm, out);
    return false;
  }
  const auto p = sphere->Unproject(centre);
  if (!p) {
    SetFailure(common::Failure::kTooFewPoints, "the template's centre lies outside its head's outline", out);
    return false;
  }
  *longitude_rad = p->longitude_rad;
  return true;
}

bool FaceTracker::Seed(Face* face, const FaceObservation& obs, const cv::Mat& foreground,
                       const common::CameraModel& camera, const Eigen::Isometry3d& T_world_camera, FaceResult* out) {
  face->has_template = SeedIn(*face, face->pyramid(), foreground, face->head, obs, camera, T_world_camera, &face->tmpl,
                              &face->longitude_rad, &face->seed_row_offset_px, out);
  if (face->has_template) {
    out->reseeded = true;
    out->patch = face->tmpl.warp();
  }
  return face->has_template;
}

bool FaceTracker::MatchInto(const Face& face, const Template& tmpl, double row_offset_px,
                            const common::CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                            LsmResult* match, HeadSphere::Point* point, FaceResult* out) const {
  *match = Match(tmpl, face.pyramid(), tmpl.warp(), options_.lsm);
  if (match->status != LsmStatus::kConverged) {
    MatchFailure(*match, options_.lsm, out);
    return false;
  }
  const auto sphere = SphereAt(face, face.head, row_offset_px, camera, T_world_camera);
  const auto p = sphere ? sphere->Unproject(match->warp.Centre()) : std::nullopt;
  if (!p) {
    SetFailure(common::Failure::kOptimiserDiverged, "LSM matched the face patch outside its head's outline", out);
    return false;
  }
  *point = *p;
  return true;
}

void FaceTracker::UpdateFace(Face* face, const FaceObservation& obs, double time_s, const cv::Mat& bgr,
                             const cv::Mat& foreground,
                             const common::CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                             FaceResult* out) {
  out->track_id = obs.track_id;
  out->centre_px = obs.centre_px;
  const double sd_x = std::sqrt(std::max(0.0, obs.shape_cov_px2(0, 0)));

  // The head's outline: this frame's, smoothed into the running one; the last one when this
  // frame's silhouette does not show it or is an outlier.
  std::string why;
  if (const auto circle = FindHeadCircle(foreground, obs.centre_px, sd_x, options_.head, &why, head_mask_)) {
    const double jump = options_.head.max_jump_fraction * face->head.radius_px;
    const bool outlier = face->has_head && ((circle->centre_px - face->head.centre_px).norm() > jump ||
                                            std::abs(circle->radius_px - face->head.radius_px) > jump);
    if (outlier && face->head_outliers < options_.head.max_outlier_frames) {
      ++face->head_outliers;
    } else if (face->has_head && !outlier) {
      const double w = options_.head.smoothing;
      face->head.centre_px += w * (circle->centre_px - face->head.centre_px);
      face->head.radius_px += w * (circle->radius_px - face->head.radius_px);
      face->head_outliers = 0;
    } else {
      face->head = *circle;
      face->has_head = true;
      face->head_outliers = 0;
    }
  } else if (face->has_head && face->head_outliers < options_.head.max_outlier_frames) {
    ++face->head_outliers;  // the last outline stands in for a few frames
  } else {
    face->has_head = false;
  }
  // The outline in use must still hold the face (a coasting outline the face has left is not
  // its head any more).
  if (face->has_head) {
    const Eigen::Vector2d d = obs.centre_px - face->head.centre_px;
    const double r = face->head.radius_px;
    if (std::abs(d.x()) > r || d.y() < -r || d.y() > options_.head.max_face_below_radii * r) {
      face->has_head = false;
      if (why.empty()) why = "the face has left the head's outline";
    }
  }
  if (!face->has_head) {
    SetFailure(common::Failure::kTooFewPoints, "no head outline around the face: " + why, out);
    face->has_template = false;
    face->has_previous = false;
    face->head_outliers = 0;
    return;
  }
  face->breadth_radius_px = face->breadth_radius_px > 0.0 ? std::min(face->breadth_radius_px, face->head.radius_px)
                                                          : face->head.radius_px;
  out->head = face->head;
  out->sphere_radius_px =
      options_.breadth_weight * face->breadth_radius_px + (1.0 - options_.breadth_weight) * face->head.radius_px;

  // This frame's pyramid, over the template's patch with room to move, the squares a seed may
  // take, and where a retry's template from the last frame may go.
  face->current = 1 - face->current;
  const int levels = options_.lsm.pyramid_levels;
  const double border = 2.0 * (1 << levels);
  const int h_seed = TemplateHalfSize(obs);
  const double seed_radius = std::sin(common::DegToRad(options_.seed_viewing_angle_deg));
  cv::Rect roi = Footprint(Affine::Translation(obs.centre_px), h_seed, border);
  if (options_.seed_at_texture) {
    roi |= Footprint(Affine::Translation(face->head.centre_px), face->head.radius_px * seed_radius + h_seed, border);
  }
  if (face->has_template) {
    roi |= Footprint(face->tmpl.warp(), face->tmpl.half_size_px(), options_.lsm.max_shift_px + border);
  }
  const double sd_y = std::sqrt(std::max(0.0, obs.shape_cov_px2(1, 1)));
  const double symmetry_bottom = obs.centre_px.y() + 0.3 * sd_y;
  if (options_.frontal_anchoring || options_.start_face_on) {
    const double r = face->head.radius_px;
    const double half = (options_.frontal_search_radius_fraction + 0.6) * r + 2.0;
    roi |= cv::Rect(static_cast<int>(std::floor(face->head.centre_px.x() - half)) - 2,
                    static_cast<int>(std::floor(face->head.centre_px.y() - 0.2 * r)) - 2,
                    static_cast<int>(std::ceil(2.0 * half)) + 5,
                    static_cast<int>(std::ceil(symmetry_bottom - face->head.centre_px.y() + 0.2 * r)) + 5);
  }
  if (face->has_previous) {
    roi |= Footprint(Affine::Translation(face->previous_head.centre_px),
                     face->previous_head.radius_px * seed_radius + h_seed, options_.lsm.max_shift_px + border);
  }
  face->pyramids[face->current].Build(bgr, roi, levels);

  // Seen face-on? Then the yaw is the face's symmetry's, whatever the accumulation says.
  auto anchor = [&] {
    if (!options_.frontal_anchoring) return;
    const auto symmetry = FaceSymmetry(face->pyramid(), face->head, symmetry_bottom,
                                       options_.frontal_search_radius_fraction, scratch_);
    if (!symmetry) return;
    out->symmetry_offset_px = symmetry->first;
    out->symmetry = symmetry->second;
    const double r = face->head.radius_px;
    if (symmetry->second < options_.frontal_min_symmetry ||
        std::abs(symmetry->first) > options_.frontal_axis_tolerance_fraction * r ||
        (!face->yaw_guessed &&
         std::abs(common::WrapAngle(face->yaw_rad)) > common::DegToRad(options_.frontal_max_correction_deg))) {
      return;
    }
    face->yaw_rad = std::asin(std::clamp(symmetry->first / r, -1.0, 1.0));
    face->yaw_guessed = false;
    out->anchored = true;
    if (out->has_yaw) out->yaw_rad = face->yaw_rad;
  };

  if (!face->accumulating) {
    // A new face starts facing the camera: the paper's assumption, or (start_face_on) once
    // its symmetry shows it, at the symmetry's yaw.
    double yaw = 0.0;
    if (options_.start_face_on) {
      const auto symmetry = FaceSymmetry(face->pyramid(), face->head, symmetry_bottom,
                                         options_.frontal_search_radius_fraction, scratch_);
      const double r = face->head.radius_px;
      if (symmetry) out->symmetry_offset_px = symmetry->first, out->symmetry = symmetry->second;
      // Not face-on yet: wait, unless the face has waited start_timeout_s already; then the
      // symmetry's axis, wherever it is, is the best guess there is.
      const bool timed_out = symmetry && time_s - face->first_seen_s >= options_.start_timeout_s;
      if (!timed_out && (!symmetry || symmetry->second < options_.frontal_min_symmetry ||
                         std::abs(symmetry->first) > options_.start_axis_tolerance_fraction * r)) {
        SetFailure(common::Failure::kOther,
                   symmetry ? Fmt("not yet seen face-on (symmetry %.2f, axis %.1f px off the head's centre): its yaw "
                                  "is not known",
                                  symmetry->second, symmetry->first)
                            : std::string("not yet seen face-on: its yaw is not known"),
                   out);
        face->has_previous = true;
        face->previous_head = face->head;
        return;
      }
      yaw = std::asin(std::clamp(symmetry->first / r, -1.0, 1.0));
      face->yaw_guessed = symmetry->second < options_.frontal_min_symmetry ||
                          std::abs(symmetry->first) > options_.start_axis_tolerance_fraction * r;
    }
    face->accumulating = true;
    face->yaw_rad = yaw;
    face->has_template = false;
    out->started = true;
  }

  if (!face->has_template) {
    // The face's first frame, or the one after a frame that could not seed: the yaw holds.
    if (Seed(face, obs, foreground, camera, T_world_camera, out)) {
      out->has_yaw = true;
      out->yaw_rad = face->yaw_rad;
    }
    anchor();
    face->has_previous = true;
    face->previous_head = face->head;
    return;
  }

  HeadSphere::Point p;
  bool matched = MatchInto(*face, face->tmpl, face->seed_row_offset_px, camera, T_world_camera, &out->match, &p, out);
  if (!matched && options_.retry_failed_matches && face->has_previous) {
    // The template had worn out (near the limb, deformed, or onto something that moved): one
    // more try from a fresh template of the last frame's face-on part, so that the frame's
    // rotation is not lost.
    FaceResult retry;
    Template fresh;
    double longitude = 0.0, row_offset = 0.0;
    if (SeedIn(*face, face->previous_pyramid(), cv::Mat(), face->previous_head, obs, camera, T_world_camera, &fresh,
               &longitude, &row_offset, &retry)) {
      LsmResult m;
      if (MatchInto(*face, fresh, row_offset, camera, T_world_camera, &m, &p, &retry)) {
        matched = true;
        out->match = m;
        out->retried = true;
        face->tmpl = fresh;
        face->longitude_rad = longitude;
        face->seed_row_offset_px = row_offset;
      }
    }
  }
  face->has_previous = true;
  face->previous_head = face->head;
  if (!matched) {
    FaceResult seeded;
    Seed(face, obs, foreground, camera, T_world_camera, &seeded);
    out->reseeded = seeded.reseeded;
    out->patch = seeded.patch;
    anchor();
    return;
  }
  out->failure = common::Failure::kUnspecified;
  out->detail.clear();
  // The differential rotation: the matched patch's change of longitude.
  const LsmResult& m = out->match;
  face->yaw_rad += common::WrapAngle(p.longitude_rad - face->longitude_rad);
  out->has_yaw = true;
  out->yaw_rad = face->yaw_rad;
  out->patch = m.warp;

  // Go on from the matched patch, unless it nears the limb, has slid off the face or has
  // foreshortened: then from a new seed.
  const Eigen::Vector2d offset = m.warp.Centre() - obs.centre_px;
  const double offset_sd = std::sqrt(std::max(0.0, offset.dot(obs.shape_cov_px2.ldlt().solve(offset))));
  double corner_px = 0.0;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const double h = face->tmpl.half_size_px();
      corner_px = std::max(corner_px, (m.warp.Apply(sx * h, sy * h) - face->head.centre_px).norm());
    }
  }
  bool reseed = p.viewing_angle_rad > common::DegToRad(options_.reseed_viewing_angle_deg) ||
                (options_.seed_at_texture && corner_px > options_.patch_inside_fraction * face->head.radius_px) ||
                (!options_.seed_at_texture && offset_sd > options_.reseed_offset_face_sd) ||
                m.warp.Linear().determinant() < options_.reseed_min_area_fraction;
  if (!reseed) {
    if (face->tmpl.Sample(face->pyramid(), m.warp, face->tmpl.half_size_px(), options_.lsm) == LsmStatus::kConverged) {
      face->longitude_rad = p.longitude_rad;
    } else {
      reseed = true;
    }
  }
  if (reseed) {
    FaceResult seeded;
    Seed(face, obs, foreground, camera, T_world_camera, &seeded);
    out->reseeded = seeded.reseeded;
    if (seeded.reseeded) out->patch = seeded.patch;
  }
  anchor();
}

}  // namespace posebench::face_pose_lsm
