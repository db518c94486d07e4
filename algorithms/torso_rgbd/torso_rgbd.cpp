#include "algorithms/torso_rgbd/torso_rgbd.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "algorithms/common/anthropometry.h"
#include "algorithms/common/rotation.h"
#include "algorithms/torso_rgbd/arm_chain.h"

namespace posebench::torso_rgbd {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Eigen::Vector3d kNaNPoint = Eigen::Vector3d::Constant(kNaN);
// A hand blob farther from the shoulder than this times the arm's length (upper arm, forearm
// and hand; the margin for depth noise and the shoulder's error) is not this arm's hand.
constexpr double kHandReach = 1.15;
// A blob whose ellipse comes this close to the image's edge, pixels, is cut by it.
constexpr double kEdgePx = 2.0;
// A hand's centre this close to the user's silhouette, pixels, is on it (the skin tracker's
// centre and the depth's edge may disagree by a pixel or two).
constexpr int kHandOnMaskPx = 2;

// Whether a pixel within r of (x, y) is set in the 8-bit mask.
bool NearMask(const cv::Mat& mask, int x, int y, int r) {
  for (int v = std::max(0, y - r); v <= std::min(mask.rows - 1, y + r); ++v) {
    const auto* row = mask.ptr<std::uint8_t>(v);
    for (int u = std::max(0, x - r); u <= std::min(mask.cols - 1, x + r); ++u) {
      if (row[u]) return true;
    }
  }
  return false;
}

bool Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

// IsValid of a nested options struct, its message prefixed with the struct's field name.
template <typename T>
bool Nested(const T& options, const char* prefix, std::string* error) {
  if (options.IsValid(error)) return true;
  if (error) *error = prefix + *error;
  return false;
}

// Median of the valid depths in a square of half-size r around (x, y); 0 when none.
double MedianDepth(const cv::Mat& depth_m, int x, int y, int r, std::vector<float>* buffer) {
  buffer->clear();
  for (int yy = std::max(0, y - r); yy <= std::min(depth_m.rows - 1, y + r); ++yy) {
    for (int xx = std::max(0, x - r); xx <= std::min(depth_m.cols - 1, x + r); ++xx) {
      const float z = depth_m.at<float>(yy, xx);
      if (z > 0.0f) buffer->push_back(z);
    }
  }
  if (buffer->empty()) return 0.0;
  auto mid = buffer->begin() + static_cast<std::ptrdiff_t>(buffer->size() / 2);
  std::nth_element(buffer->begin(), mid, buffer->end());
  return *mid;
}

// A right-handed basis whose first column is `d` (unit).
Eigen::Matrix3d BasisAlong(const Eigen::Vector3d& d, const Eigen::Vector3d& hint) {
  Eigen::Vector3d b = hint - hint.dot(d) * d;
  if (b.norm() < 1e-6) b = d.unitOrthogonal();
  b.normalize();
  Eigen::Matrix3d Q;
  Q.col(0) = d;
  Q.col(1) = b;
  Q.col(2) = d.cross(b);
  return Q;
}

bool InsideConvexQuad(const Eigen::Vector2d q[4], const Eigen::Vector2d& p) {
  int sign = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d e = q[(i + 1) % 4] - q[i];
    const Eigen::Vector2d v = p - q[i];
    const double c = e.x() * v.y() - e.y() * v.x();
    const int s = c > 0.0 ? 1 : (c < 0.0 ? -1 : 0);
    if (s == 0) continue;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

}  // namespace

bool Options::IsValid(std::string* error) const {
  if (!Nested(skin, "skin.", error) || !Nested(silhouette, "silhouette.", error) ||
      !Nested(shoulders, "shoulders.", error) || !Nested(pairs, "pairs.", error) || !Nested(filter, "filter.", error) ||
      !Nested(torso_fit, "torso_fit.", error) || !Nested(arm_fit, "arm_fit.", error)) {
    return false;
  }
  if (!(face_height_fraction > 0.5 && face_height_fraction <= 1.0)) {
    return Fail(error, "face_height_fraction must be in (0.5, 1]");
  }
  if (height_frames < 1) return Fail(error, "height_frames must be >= 1");
  if (!(min_height_m > 0.0) || !(max_height_m > min_height_m)) return Fail(error, "need 0 < min_height_m < max_height_m");
  if (!(max_face_below_top_h > 0.0)) return Fail(error, "max_face_below_top_h must be > 0");
  if (!(face_belief_margin >= 0.0 && face_belief_margin <= 1.0)) return Fail(error, "face_belief_margin must be in [0, 1]");
  if (!(window_half_width_h > 0.0) || !(window_above_h > 0.0) || !(window_below_h > 0.0)) {
    return Fail(error, "window_half_width_h, window_above_h and window_below_h must be > 0");
  }
  if (!(body_seed_tolerance_m > 0.0)) return Fail(error, "body_seed_tolerance_m must be > 0");
  if (!(torso_half_width_h > 0.0) || !(torso_half_length_h > 0.0) || !(torso_half_depth_h > 0.0)) {
    return Fail(error, "torso_half_width_h, torso_half_length_h and torso_half_depth_h must be > 0");
  }
  if (!(torso_centre_below_shoulders_h >= 0.0)) return Fail(error, "torso_centre_below_shoulders_h must be >= 0");
  if (!(torso_sample_length_h > 0.0) || !(torso_sample_inset_h >= 0.0)) {
    return Fail(error, "torso_sample_length_h must be > 0 and torso_sample_inset_h >= 0");
  }
  if (torso_sample_px < 1 || arm_sample_px < 1) return Fail(error, "torso_sample_px and arm_sample_px must be >= 1");
  if (min_torso_points < 9 || min_arm_points < 9) {
    return Fail(error, "min_torso_points and min_arm_points must be >= 9 (an ellipsoid has 9 parameters)");
  }
  if (!(arm_torso_exclusion >= 1.0) || !(arm_margin_h >= 0.0) || !(arm_radius_h > 0.0)) {
    return Fail(error, "need arm_torso_exclusion >= 1, arm_margin_h >= 0, arm_radius_h > 0");
  }
  if (!(hand_to_wrist_h >= 0.0) || !(hand_depth_h >= 0.0) || !(forearm_tolerance >= 0.0)) {
    return Fail(error, "need hand_to_wrist_h >= 0, hand_depth_h >= 0 and forearm_tolerance >= 0");
  }
  if (!(max_turn_rate_dps > 0.0) || !(turn_margin_deg >= 0.0)) {
    return Fail(error, "max_turn_rate_dps must be > 0 and turn_margin_deg >= 0");
  }
  if (!(reacquire_memory_s >= 0.0)) return Fail(error, "reacquire_memory_s must be >= 0");
  if (!(start_max_yaw_deg >= 0.0 && start_max_yaw_deg <= 180.0)) return Fail(error, "start_max_yaw_deg must be in [0, 180]");
  if (confirm_frames < 0 || !(confirm_turn_deg >= 0.0) || !(confirm_memory_s >= 0.0)) {
    return Fail(error, "need confirm_frames >= 0, confirm_turn_deg >= 0 and confirm_memory_s >= 0");
  }
  if (!(coast_s >= 0.0) || !(coast_min_yaw_deg >= 0.0) || !(coast_max_yaw_deg > coast_min_yaw_deg) ||
      !(coast_gate_scale >= 1.0)) {
    return Fail(error, "need coast_s >= 0, 0 <= coast_min_yaw_deg < coast_max_yaw_deg and coast_gate_scale >= 1");
  }
  if (!(coast_rotation_prior_m_per_rad >= 0.0)) return Fail(error, "coast_rotation_prior_m_per_rad must be >= 0");
  if (!(pair_width_tolerance > 0.0) || !(max_pair_turn_deg > 0.0)) {
    return Fail(error, "pair_width_tolerance and max_pair_turn_deg must be > 0");
  }
  if (width_seed_pairs < 1) return Fail(error, "width_seed_pairs must be >= 1");
  if (max_missed_frames < 0 || face_memory_frames < 0 || face_memory_max_frames < 0) {
    return Fail(error, "max_missed_frames, face_memory_frames and face_memory_max_frames must be >= 0");
  }
  return true;
}

std::vector<common::OptionField> Options::Fields() {
  std::vector<common::OptionField> f = {
      {"face_height_fraction", "fraction of H", "face centroid's height above the floor over stature", &face_height_fraction},
      {"height_frames", "frames", "H is the median of a face track's first this many frames", &height_frames},
      {"min_height_m", "m", "shortest standing user", &min_height_m},
      {"max_height_m", "m", "tallest standing user", &max_height_m},
      {"max_face_below_top_h", "fraction of H", "a face's centre lies at most this below the top of its silhouette",
       &max_face_below_top_h},
      {"face_belief_margin", "", "a face on the silhouette of a face believed more by this is a hand", &face_belief_margin},
      {"window_half_width_h", "fraction of H", "silhouette window: to each side of the face", &window_half_width_h},
      {"window_above_h", "fraction of H", "silhouette window: above the face centre", &window_above_h},
      {"window_below_h", "fraction of H", "silhouette window: below the face centre", &window_below_h},
      {"body_seed_tolerance_m", "m", "a tracked user's predicted chest seeds the silhouette within this depth",
       &body_seed_tolerance_m},
      {"torso_half_width_h", "fraction of H", "torso ellipsoid's start: half width", &torso_half_width_h},
      {"torso_half_length_h", "fraction of H", "torso ellipsoid's start: half length", &torso_half_length_h},
      {"torso_half_depth_h", "fraction of H", "torso ellipsoid's start: half depth", &torso_half_depth_h},
      {"torso_centre_below_shoulders_h", "fraction of H", "torso ellipsoid's start: centre below the shoulders",
       &torso_centre_below_shoulders_h},
      {"torso_sample_length_h", "fraction of H", "torso points from the shoulders down this far", &torso_sample_length_h},
      {"torso_sample_inset_h", "fraction of H", "torso points this far inside the shoulders", &torso_sample_inset_h},
      {"torso_sample_px", "px", "torso points every this many pixels", &torso_sample_px},
      {"min_torso_points", "", "fewest torso points for a fit", &min_torso_points},
      {"torso_with_shoulder_areas", "", "the chosen shoulder areas' points join the torso fit", &torso_with_shoulder_areas},
      {"arms", "", "fit upper-arm and forearm ellipsoids (elbows, wrists)", &arms},
      {"arm_torso_exclusion", "", "arm points lie beyond the torso ellipsoid scaled by this", &arm_torso_exclusion},
      {"arm_margin_h", "fraction of H", "arm points within the part's length plus this of its joint", &arm_margin_h},
      {"arm_radius_h", "fraction of H", "arm ellipsoids' start: their radius", &arm_radius_h},
      {"arm_sample_px", "px", "arm points every this many pixels", &arm_sample_px},
      {"min_arm_points", "", "fewest points for an arm part's fit", &min_arm_points},
      {"hand_to_wrist_h", "fraction of H", "the wrist lies this far back from the hand blob's centre", &hand_to_wrist_h},
      {"hand_depth_h", "fraction of H", "a hand's skin lies this far in front of its axis", &hand_depth_h},
      {"forearm_tolerance", "", "an elbow this fraction off the forearm's length from the wrist is moved",
       &forearm_tolerance},
      {"max_turn_rate_dps", "deg/s", "a torso yaw changing faster than this (plus the margin) is refused", &max_turn_rate_dps},
      {"turn_margin_deg", "deg", "a torso yaw may always change by this much", &turn_margin_deg},
      {"max_missed_frames", "frames", "frames of predicted shoulders before a user is not reported", &max_missed_frames},
      {"pair_width_tolerance", "", "a tracked pair's width may differ from the user's by this fraction", &pair_width_tolerance},
      {"width_seed_pairs", "pairs", "the user's shoulder width starts as the median of this many facing pairs", &width_seed_pairs},
      {"max_pair_turn_deg", "deg", "a tracked pair may turn this far from the prediction", &max_pair_turn_deg},
      {"reacquire_memory_s", "s", "a user lost this recently is found again only by a pair the turn rate allows",
       &reacquire_memory_s},
      {"coast_s", "s", "a user without shoulders coasts on the torso alone this long after the last shoulders", &coast_s},
      {"coast_min_yaw_deg", "deg", "only a user last turned at least this far coasts", &coast_min_yaw_deg},
      {"coast_max_yaw_deg", "deg", "a coasting torso turned further from the camera is refused", &coast_max_yaw_deg},
      {"coast_gate_scale", "", "coasting torso points lie inside the last torso scaled by this", &coast_gate_scale},
      {"coast_rotation_prior_m_per_rad", "m/rad", "a coasting torso's turn from the last costs every point this", &coast_rotation_prior_m_per_rad},
      {"confirm_frames", "frames", "a user found again far off the last yaw is confirmed over this many frames", &confirm_frames},
      {"confirm_turn_deg", "deg", "found again further than this from the last yaw needs confirming", &confirm_turn_deg},
      {"confirm_memory_s", "s", "the last yaw counts this long for confirming", &confirm_memory_s},
      {"confirm_swap", "", "a user found again nearly turned round is read with the pair's left and right swapped", &confirm_swap},
      {"start_max_yaw_deg", "deg", "a user's first yaw further than this from the camera is refused", &start_max_yaw_deg},
      {"face_memory_frames", "frames", "a face track stays a face through this many frames classified otherwise",
       &face_memory_frames},
      {"face_memory_max_frames", "frames", "plus the frames it was classified a face, up to this many",
       &face_memory_max_frames},
  };
  common::AppendOptionFields("silhouette.", silhouette.Fields(), &f);
  common::AppendOptionFields("shoulders.", shoulders.Fields(), &f);
  common::AppendOptionFields("pairs.", pairs.Fields(), &f);
  common::AppendOptionFields("filter.", filter.Fields(), &f);
  common::AppendOptionFields("torso_fit.", torso_fit.Fields(), &f);
  common::AppendOptionFields("arm_fit.", arm_fit.Fields(), &f);
  common::AppendOptionFields("skin.", skin.Fields(), &f);
  return f;
}

TorsoTracker::TorsoTracker(const Options& options)
    : options_(options),
      skin_(options.skin),
      silhouettes_(options.silhouette),
      detector_(options.shoulders) {}

const Silhouette& TorsoTracker::last_silhouette() const {
  static const Silhouette kNone;
  return last_silhouette_ ? *last_silhouette_ : kNone;
}

const std::vector<skin_tracker::ClassifiedBlob>& TorsoTracker::last_blobs() const {
  static const std::vector<skin_tracker::ClassifiedBlob> kNone;
  return blobs_ ? *blobs_ : kNone;
}

const ShoulderDetection& TorsoTracker::last_detection() const {
  static const ShoulderDetection kNone;
  return last_detection_ ? *last_detection_ : kNone;
}

void TorsoTracker::Reset(const std::vector<cv::Mat>& empty_frames) {
  skin_.Reset(empty_frames);
  users_.clear();
  face_frames_.clear();
  results_.clear();
  frame_ = 0;
  last_silhouette_ = nullptr;
  last_detection_ = nullptr;
}

const std::vector<UserResult>& TorsoTracker::Process(double time_s, const cv::Mat& bgr, const cv::Mat& depth_m,
                                                     const common::PinholeCamera& camera,
                                                     const Eigen::Isometry3d& T_world_camera) {
  ++frame_;
  results_.clear();
  rays_.Update(camera);
  const skin_tracker::SkinFrame& frame = skin_.Process(time_s, bgr);
  blobs_ = &frame.blobs;
  for (const skin_tracker::ClassifiedBlob& b : frame.blobs) {
    if (b.blob_class == common::BlobClass::kFace) {
      FaceHistory& h = face_frames_[b.track_id];
      h.last_frame = frame_;
      ++h.face_frames;
    }
  }
  for (const skin_tracker::ClassifiedBlob& b : frame.blobs) {
    if (b.blob_class == common::BlobClass::kObject) continue;
    if (!RememberedFace(b.track_id)) continue;
    User& user = users_.try_emplace(b.track_id, options_.filter, camera, options_.width_seed_pairs).first->second;
    user.last_seen_frame = frame_;
    UserResult& out = results_.emplace_back();
    out.track_id = b.track_id;
    ProcessUser(time_s, b, depth_m, T_world_camera, &user, &out);
  }
  // Forget users whose face has been gone for a while (a new track id comes back anyway).
  for (auto it = users_.begin(); it != users_.end();) {
    it = frame_ - it->second.last_seen_frame > 4 * options_.face_memory_frames + 1 ? users_.erase(it) : std::next(it);
  }
  for (auto it = face_frames_.begin(); it != face_frames_.end();) {
    it = frame_ - it->second.last_frame > 4 * options_.face_memory_frames + options_.face_memory_max_frames + 1
             ? face_frames_.erase(it)
             : std::next(it);
  }
  return results_;
}

bool PairFitsTrack(const Eigen::Vector3d& lateral_m, const Eigen::Vector3d& reference_m, const Eigen::Vector3d& up,
                   double shoulder_width_m, double width_tolerance, double max_turn_deg) {
  if (shoulder_width_m > 0.0 && std::abs(lateral_m.norm() - shoulder_width_m) > width_tolerance * shoulder_width_m) {
    return false;
  }
  const Eigen::Vector3d a = lateral_m - lateral_m.dot(up) * up, b = reference_m - reference_m.dot(up) * up;
  if (a.norm() < 1e-6 || b.norm() < 1e-6) return true;  // a vertical pair has no direction to compare
  const double turn_deg = common::RadToDeg(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
  return turn_deg <= max_turn_deg;
}

bool TorsoTracker::RememberedFace(int track_id) const {
  const auto seen = face_frames_.find(track_id);
  if (seen == face_frames_.end()) return false;
  const int memory = options_.face_memory_frames + std::min(seen->second.face_frames, options_.face_memory_max_frames);
  return frame_ - seen->second.last_frame <= memory;
}

bool TorsoTracker::Alive(const User& user) const {
  return user.shoulder[0].initialised() && user.missed <= options_.max_missed_frames;
}

void TorsoTracker::ProcessUser(double time_s, const skin_tracker::ClassifiedBlob& face_blob, const cv::Mat& depth_m,
                               const Eigen::Isometry3d& T_world_camera, User* user, UserResult* out) {
  auto fail = [&](common::Failure why, const std::string& detail) {
    out->ok = false;
    out->failure = why;
    out->detail = detail;
  };
  for (int s = 0; s < 2; ++s) out->shoulder_world_m[s] = out->elbow_world_m[s] = out->wrist_world_m[s] = kNaNPoint;
  const FaceArea face{face_blob.mean_px, face_blob.shape_cov_px2};
  out->face_px = face.centre_px;
  const double face_width_px = std::max(4.0, face.WidthPx());
  const int fx = static_cast<int>(std::lround(face.centre_px.x())), fy = static_cast<int>(std::lround(face.centre_px.y()));
  if (fx < 0 || fy < 0 || fx >= depth_m.cols || fy >= depth_m.rows) {
    fail(common::Failure::kNoPersonFound, "face centre outside the depth image");
    return;
  }
  const double z_face = MedianDepth(depth_m, fx, fy, std::max(1, static_cast<int>(face_width_px / 4.0)), &depths_);
  if (!(z_face > 0.0)) {
    fail(common::Failure::kTooFewPoints, "no depth at the face");
    return;
  }
  const Eigen::Vector3d face_m = rays_.Point(fx, fy, z_face);
  const Eigen::Matrix3d R_wc = T_world_camera.linear();
  const Eigen::Vector3d up_m = R_wc.transpose() * Eigen::Vector3d::UnitY();

  // The user's height from the face, held once the track's first frames have given it.
  if (!user->height_fixed) {
    const double h = (T_world_camera * face_m).y() / options_.face_height_fraction;
    if (h >= options_.min_height_m && h <= options_.max_height_m) user->height_samples.push_back(h);
    if (user->height_samples.empty()) {
      fail(common::Failure::kNoPersonFound, "face at a height no standing user's is (" + std::to_string(h) + " m stature)");
      return;
    }
    std::vector<double> sorted = user->height_samples;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    user->height_m = sorted[sorted.size() / 2];
    user->height_fixed = static_cast<int>(user->height_samples.size()) >= options_.height_frames;
  }
  const double H = user->height_m;
  out->height_m = H;
  const UserScale scale{rays_.camera().fx_px / z_face, H};

  const cv::Rect window(static_cast<int>(face.centre_px.x() - scale.Px(options_.window_half_width_h)),
                        static_cast<int>(face.centre_px.y() - scale.Px(options_.window_above_h)),
                        static_cast<int>(2.0 * scale.Px(options_.window_half_width_h)) + 1,
                        static_cast<int>(scale.Px(options_.window_above_h) + scale.Px(options_.window_below_h)) + 1);
  // A tracked user's predicted chest seeds the silhouette too (side on, the near shoulder hides
  // the neck and the head's component alone is the face's).
  const bool tracking = Alive(*user);
  ShoulderFilter predicted[2] = {user->shoulder[0], user->shoulder[1]};
  std::optional<SilhouetteExtractor::BodySeed> body_seed;
  if (tracking) {
    // Each side predicted once, on copies: the filters themselves move in Update below.
    predicted[0].Predict(time_s);
    predicted[1].Predict(time_s);
    const Eigen::Vector3d chest_m = 0.5 * (predicted[0].position_m() + predicted[1].position_m()) - up_m * (0.08 * H);
    if (const std::optional<Eigen::Vector2d> px = rays_.camera().Project(chest_m)) {
      body_seed = SilhouetteExtractor::BodySeed{*px, chest_m.z(), options_.body_seed_tolerance_m};
    }
  }
  const Silhouette& silhouette = silhouettes_.Extract(depth_m, face.centre_px, z_face, window, face_width_px,
                                                      body_seed ? &*body_seed : nullptr);
  last_silhouette_ = &silhouette;
  if (silhouette.ok) {
    // A face is the top of its user: above its centre only the head (a hand at the chest that the
    // skin tracker took for a face has its user's head above it).
    int top = fy;
    const int half = std::max(1, static_cast<int>(face_width_px / 4.0));
    for (int x = std::max(0, fx - half); x <= std::min(depth_m.cols - 1, fx + half); ++x) {
      for (int y = silhouette.window.y; y < top; ++y) {
        if (silhouette.mask.at<std::uint8_t>(y, x)) {
          top = y;
          break;
        }
      }
    }
    if (fy - top > scale.Px(options_.max_face_below_top_h)) {
      fail(common::Failure::kNoPersonFound, "face blob " + std::to_string(fy - top) +
                                                " px below the top of its silhouette: not a face");
      return;
    }
    // One user, one face: another face blob on the same silhouette that the skin tracker
    // believes more is the user's face, and this one a hand beside it.
    for (const skin_tracker::ClassifiedBlob& other : *blobs_) {
      if (other.track_id == face_blob.track_id || other.blob_class == common::BlobClass::kObject) continue;
      if (!RememberedFace(other.track_id)) continue;
      const int ox = static_cast<int>(std::lround(other.mean_px.x())), oy = static_cast<int>(std::lround(other.mean_px.y()));
      if (ox < 0 || oy < 0 || ox >= depth_m.cols || oy >= depth_m.rows || !silhouette.mask.at<std::uint8_t>(oy, ox)) continue;
      // Two users side by side whose silhouettes touch are both faces with a high belief.
      const double mine = face_blob.belief[0], theirs = other.belief[0];
      if (theirs - mine > options_.face_belief_margin) {
        fail(common::Failure::kNoPersonFound, "face blob on the silhouette of face " + std::to_string(other.track_id) +
                                                  ", which is more of a face");
        return;
      }
    }
  }
  const ShoulderDetection* detection = nullptr;
  ShoulderPair pair;
  if (silhouette.ok) {
    detection = &detector_.Detect(silhouette, face, scale, depth_m, rays_);
    last_detection_ = detection;
    out->shoulder_candidates = static_cast<int>(detection->candidates.size());
    // A tracked user's filters first admit the candidates within their gates: the pair is
    // chosen among those, and among all only when no gated pair scores.
    if (tracking) {
      gated_.assign(detection->candidates.size(), false);
      for (std::size_t k = 0; k < detection->candidates.size(); ++k) {
        const ShoulderCandidate& c = detection->candidates[k];
        gated_[k] = predicted[c.image_side < 0 ? 1 : 0].Mahalanobis2(c.sphere.centre_m) <= options_.filter.gate_chi2;
      }
      pair = ChoosePair(detection->candidates, face_m, up_m, H, options_.pairs, &gated_);
    }
    if (!pair.found) pair = ChoosePair(detection->candidates, face_m, up_m, H, options_.pairs);
    out->pair = pair;
    // A tracked user's shoulders are one rigid pair: a pair much wider or narrower than the
    // user's shoulders, or turned further than a frame allows from the prediction, is two
    // outline points that are not both shoulders (seen side on, the back's or the chest's
    // curve takes the far shoulder's place).
    // A user lost a moment ago is held to the same: the pair found again may turn from the
    // last measured one by what the turn rate allows in the time since.
    const double since_s = time_s - user->last_measured_s;
    const bool recent = user->shoulder[0].initialised() && since_s <= options_.reacquire_memory_s;
    if (pair.found && (tracking || recent)) {
      const Eigen::Vector3d lateral = detection->candidates[static_cast<std::size_t>(pair.left)].sphere.centre_m -
                                      detection->candidates[static_cast<std::size_t>(pair.right)].sphere.centre_m;
      const Eigen::Vector3d reference =
          tracking ? Eigen::Vector3d(predicted[0].position_m() - predicted[1].position_m()) : user->last_lateral_m;
      const double max_turn_deg = tracking ? options_.max_pair_turn_deg
                                           : options_.turn_margin_deg + options_.max_turn_rate_dps * since_s;
      if (!PairFitsTrack(lateral, reference, up_m, user->shoulder_width.width_m(), options_.pair_width_tolerance, max_turn_deg)) {
        pair = ShoulderPair{};
      }
    }
  }

  // The EKFs: measured with the chosen pair, else predicted.
  bool measured = false;
  if (pair.found) {
    const Eigen::Vector3d left = detection->candidates[static_cast<std::size_t>(pair.left)].sphere.centre_m;
    const Eigen::Vector3d right = detection->candidates[static_cast<std::size_t>(pair.right)].sphere.centre_m;
    if (!tracking) {
      user->shoulder[0].Start(time_s, left);
      user->shoulder[1].Start(time_s, right);
      measured = true;
      // Found again after a yaw was reported lately: confirmed before it is believed far off it.
      user->confirm_frames_left = user->has_yaw && time_s - user->last_yaw_time_s <= options_.confirm_memory_s
                                      ? options_.confirm_frames
                                      : 0;
    } else {
      const bool l = user->shoulder[0].Update(time_s, left);
      const bool r = user->shoulder[1].Update(time_s, right);
      measured = l || r;
    }
    // The user's shoulder width from pairs that face the camera (seen at a slant the sphere
    // centres' depth noise makes the separation noisier).
    const Eigen::Vector3d lateral = left - right;
    const double facing = std::abs(lateral.normalized().dot(face_m.normalized()));
    if (measured && facing < std::sin(common::DegToRad(30.0))) {
      user->shoulder_width.Add(lateral.norm());
    }
  } else if (tracking) {
    user->shoulder[0].Predict(time_s);
    user->shoulder[1].Predict(time_s);
  }
  user->missed = measured ? 0 : user->missed + 1;
  if (measured) {
    user->last_measured_s = time_s;
    user->last_lateral_m = user->shoulder[0].position_m() - user->shoulder[1].position_m();
  }
  out->pair_measured = measured;
  // Shoulders lost: a user seen with shoulders a moment ago coasts on the torso alone.
  bool coasting = false;
  if (!Alive(*user) && silhouette.ok && user->has_torso && options_.coast_s > 0.0 &&
      time_s - user->torso_time_s <= options_.coast_s &&
      std::abs(common::RadToDeg(user->last_yaw_rad)) >= options_.coast_min_yaw_deg) {
    coasting = CoastTorso(*user, depth_m, silhouette, out);
  }
  if (!Alive(*user) && !coasting) {
    if (!silhouette.ok) {
      fail(common::Failure::kTooFewPoints, "silhouette: " + silhouette.failure);
    } else {
      fail(common::Failure::kNoPersonFound, "no shoulder pair among " + std::to_string(out->shoulder_candidates) +
                                                " candidates (" + std::to_string(detection->points_tested) +
                                                " outline points in the shoulder bounds)");
    }
    return;
  }
  if (!silhouette.ok) {
    fail(common::Failure::kTooFewPoints, "silhouette: " + silhouette.failure);
    return;
  }

  Eigen::Vector3d left_m = user->shoulder[0].position_m();
  Eigen::Vector3d right_m = user->shoulder[1].position_m();
  if (!coasting &&
      !FitTorso(right_m, left_m, up_m, H, depth_m, silhouette, measured && pair.found ? detection : nullptr, out)) {
    return;
  }

  // Yaw, pitch and roll of the torso in the world.
  const Ellipsoid& torso = out->torso;
  // The front is the side the tracked shoulders face (left to right crossed with up), not
  // the side towards the camera: turned near 90 degrees, the fitted axis swings either side
  // of the line of sight, and facing it to the camera would report the opposite turn.
  Eigen::Vector3d forward = torso.Axis(2);
  const Eigen::Vector3d front = coasting ? user->torso_forward_m : Eigen::Vector3d((left_m - right_m).cross(up_m));
  if (forward.dot(front) < 0.0) forward = -forward;
  Eigen::Vector3d up_axis = torso.Axis(1);
  if (up_axis.dot(up_m) < 0.0) up_axis = -up_axis;
  const Eigen::Vector3d centre_w = T_world_camera * torso.centre_m;
  const Eigen::Vector3d to_camera_w = T_world_camera.translation() - centre_w;
  const double camera_heading = std::atan2(to_camera_w.x(), to_camera_w.z());
  auto heading_of = [&](const Eigen::Vector3d& f) {
    const Eigen::Vector3d f_w = R_wc * f;
    return std::atan2(f_w.x(), f_w.z());
  };
  // Found again nearly turned round from the last yaw (within confirm_turn_deg of the
  // opposite): side on, the back's curve took the far shoulder's place and the pair's left and
  // right are each other's. The pair is read the other way round: its filters swapped, the
  // front the other side.
  if (options_.confirm_swap && user->confirm_frames_left > 0 && !coasting) {
    const double off_deg =
        std::abs(common::RadToDeg(common::WrapAngle(heading_of(forward) - camera_heading - user->last_yaw_rad)));
    if (off_deg >= 180.0 - options_.confirm_turn_deg) {
      std::swap(user->shoulder[0], user->shoulder[1]);
      std::swap(left_m, right_m);
      user->last_lateral_m = -user->last_lateral_m;
      forward = -forward;
    }
  }
  const Eigen::Vector3d up_w = R_wc * up_axis;
  const double heading = heading_of(forward);
  out->torso_heading_world_rad = heading;
  out->torso_yaw_rad = common::WrapAngle(heading - camera_heading);
  const Eigen::Vector3d fh(std::sin(heading), 0.0, std::cos(heading));
  const Eigen::Vector3d lh = Eigen::Vector3d::UnitY().cross(fh);  // the user's left, horizontal
  if (user->confirm_frames_left > 0 && !coasting) {
    const double off_deg = std::abs(common::RadToDeg(common::WrapAngle(out->torso_yaw_rad - user->last_yaw_rad)));
    if (off_deg <= options_.confirm_turn_deg) {
      user->confirm_frames_left = 0;
    } else {
      --user->confirm_frames_left;
      fail(common::Failure::kImplausible, "shoulders found again " + std::to_string(static_cast<int>(off_deg)) +
                                              " deg from the last yaw: confirming over the next frames");
      return;
    }
  }
  if (!user->has_yaw && !coasting && std::abs(common::RadToDeg(out->torso_yaw_rad)) > options_.start_max_yaw_deg) {
    user->missed = options_.max_missed_frames + 1;  // the filters start again from the next pair
    fail(common::Failure::kImplausible, "first seen " + std::to_string(static_cast<int>(common::RadToDeg(out->torso_yaw_rad))) +
                                            " deg from the camera, side on: front and back are not told apart until "
                                            "the user turns towards the camera (start_max_yaw_deg)");
    return;
  }
  if (user->has_yaw) {
    const double turned_deg = std::abs(common::RadToDeg(common::WrapAngle(out->torso_yaw_rad - user->last_yaw_rad)));
    const double dt_s = time_s - user->last_yaw_time_s;
    if (turned_deg > options_.turn_margin_deg + options_.max_turn_rate_dps * dt_s) {
      fail(common::Failure::kImplausible, "torso turned " + std::to_string(static_cast<int>(turned_deg)) + " deg in " +
                                              std::to_string(dt_s) + " s");
      return;
    }
  }
  if (coasting && std::abs(common::RadToDeg(out->torso_yaw_rad)) > options_.coast_max_yaw_deg) {
    fail(common::Failure::kImplausible, "coasting torso turned " +
                                            std::to_string(static_cast<int>(common::RadToDeg(out->torso_yaw_rad))) +
                                            " deg from the camera, beyond coast_max_yaw_deg");
    return;
  }
  user->has_yaw = true;
  user->last_yaw_rad = out->torso_yaw_rad;
  user->last_yaw_time_s = time_s;
  out->torso_pitch_rad = std::atan2(up_w.dot(fh), up_w.y());
  out->torso_roll_rad = std::atan2(-up_w.dot(lh), up_w.y());
  user->coast_torso = torso;
  user->torso_forward_m = forward;
  if (coasting) {
    out->ok = true;  // the torso alone: no shoulders, no arms
    return;
  }
  user->has_torso = true;
  user->torso_time_s = time_s;
  out->shoulder_world_m[0] = T_world_camera * left_m;
  out->shoulder_world_m[1] = T_world_camera * right_m;

  if (options_.arms) {
    // The user's hands among the skin tracker's blobs: classified hands that belong to this face.
    // The segment lengths serve both arms.
    common::Anthropometry body;
    body.height_m = H;
    const common::SegmentLengths lengths = body.Lengths();
    for (int side = 0; side < 2; ++side) {
      const common::BlobClass want = side == 0 ? common::BlobClass::kLeftHand : common::BlobClass::kRightHand;
      const Eigen::Vector3d& shoulder = side == 0 ? left_m : right_m;
      std::optional<SeenHand> hand;
      for (const skin_tracker::ClassifiedBlob& b : *blobs_) {
        if (b.blob_class != want || b.face_track_id != face_blob.track_id) continue;
        const int hx = static_cast<int>(std::lround(b.centre_px.x())), hy = static_cast<int>(std::lround(b.centre_px.y()));
        if (hx < 0 || hy < 0 || hx >= depth_m.cols || hy >= depth_m.rows) continue;
        const double z = MedianDepth(depth_m, hx, hy, 2, &depths_);
        if (!(z > 0.0)) continue;
        // A hand off the user's silhouette, where the silhouette was searched, is another's (or
        // a skin-coloured thing behind the user); below the window, nothing says.
        if (silhouette.window.contains(cv::Point(hx, hy)) && !NearMask(silhouette.mask, hx, hy, kHandOnMaskPx)) continue;
        // A hand beyond the arm's reach of this shoulder is another's, or the other side's; one
        // on the torso's surface (inside its ellipsoid as scaled for the arms' points) is skin
        // colour in the shirt: a hand before the chest stands in front of it.
        const Eigen::Vector3d p = rays_.Point(hx, hy, z);
        if ((p - shoulder).norm() > kHandReach * (lengths.upper_arm_m + lengths.forearm_m + lengths.hand_m)) continue;
        if (torso.K(p) < options_.arm_torso_exclusion * options_.arm_torso_exclusion) continue;
        // The blob's ellipse (two standard deviations) reaching the image's edge.
        const double sx = 2.0 * std::sqrt(std::max(0.0, b.shape_cov_px2(0, 0)));
        const double sy = 2.0 * std::sqrt(std::max(0.0, b.shape_cov_px2(1, 1)));
        const bool cut = b.mean_px.x() - sx < kEdgePx || b.mean_px.y() - sy < kEdgePx ||
                         b.mean_px.x() + sx > depth_m.cols - 1 - kEdgePx || b.mean_px.y() + sy > depth_m.rows - 1 - kEdgePx;
        hand = SeenHand{p, cut, b.merged};
      }
      FitArm(side, shoulder, up_m, H, lengths, hand, face_m, depth_m, silhouette, torso, T_world_camera, out);
    }
  }
  out->ok = true;
}

template <typename Keep>
void TorsoTracker::AppendUserPointsNear(const Eigen::Vector3d& centre_m, double reach_m, int stride, const cv::Mat& depth_m,
                                        const Silhouette& silhouette, Keep keep, std::vector<Eigen::Vector3d>* out) const {
  if (!(centre_m.z() > 0.0)) return;
  const std::optional<Eigen::Vector2d> c = rays_.camera().Project(centre_m);
  if (!c) return;
  // The sphere's image is at most its radius over the depth of its nearest point wide.
  const double r_px = reach_m * rays_.camera().fx_px / std::max(0.3, centre_m.z() - reach_m);
  const int x0 = std::max(0, static_cast<int>(c->x() - r_px)), x1 = std::min(depth_m.cols - 1, static_cast<int>(c->x() + r_px));
  const int y0 = std::max(0, static_cast<int>(c->y() - r_px)), y1 = std::min(depth_m.rows - 1, static_cast<int>(c->y() + r_px));
  for (int y = y0; y <= y1; y += stride) {
    for (int x = x0; x <= x1; x += stride) {
      if (!silhouette.mask.at<std::uint8_t>(y, x)) continue;
      const float z = depth_m.at<float>(y, x);
      if (!(z > 0.0f)) continue;
      const Eigen::Vector3d p = rays_.Point(x, y, z);
      if ((p - centre_m).norm() <= reach_m && keep(p)) out->push_back(p);
    }
  }
}

bool TorsoTracker::FitTorso(const Eigen::Vector3d& right_m, const Eigen::Vector3d& left_m, const Eigen::Vector3d& up_m,
                            double H, const cv::Mat& depth_m, const Silhouette& silhouette,
                            const ShoulderDetection* measured_pair, UserResult* out) {
  const Eigen::Vector3d lateral = (left_m - right_m).normalized();
  const Eigen::Vector3d up = (up_m - up_m.dot(lateral) * lateral).normalized();
  const Eigen::Vector3d forward = lateral.cross(up);
  const Eigen::Vector3d mid = 0.5 * (left_m + right_m);
  Ellipsoid start;
  Eigen::Matrix3d Q;
  Q << lateral, up, forward;
  start.R = Q.transpose();
  start.centre_m = mid - up * (options_.torso_centre_below_shoulders_h * H);
  start.semi_axes_m = Eigen::Vector3d(options_.torso_half_width_h, options_.torso_half_length_h, options_.torso_half_depth_h) * H;

  // The sampling quadrilateral in the image: the torso's width as the camera sees it, from
  // the shoulders (brought inwards off the arms) down. Turned by yaw, the chest's half width a
  // (along `lateral`) and half depth c (along `forward`) project across the line of sight w as
  // sqrt((a w.l)^2 + (c w.f)^2): the shoulder segment facing the camera, the torso's depth side
  // on, where the shoulders overlap in the image and a quad between them would be empty.
  const double inset = options_.torso_sample_inset_h * H, length = options_.torso_sample_length_h * H;
  Eigen::Vector3d across = mid.normalized().cross(up);
  if (across.norm() < 1e-6) across = lateral;
  across.normalize();
  if (across.dot(lateral) < 0.0) across = -across;
  const double half_width = std::max(0.0, 0.5 * (left_m - right_m).norm() - inset);
  const double half_depth = options_.torso_half_depth_h * H;
  const double half_extent = std::hypot(half_width * across.dot(lateral), half_depth * across.dot(forward));
  const Eigen::Vector3d corners[4] = {mid - across * half_extent, mid + across * half_extent,
                                      mid + across * half_extent - up * length, mid - across * half_extent - up * length};
  Eigen::Vector2d quad[4];
  for (int i = 0; i < 4; ++i) {
    const std::optional<Eigen::Vector2d> p = rays_.camera().Project(corners[i]);
    if (!p) {
      out->failure = common::Failure::kTooFewPoints;
      out->detail = "torso behind the camera";
      return false;
    }
    quad[i] = *p;
  }
  Eigen::Vector2d lo = quad[0], hi = quad[0];
  for (const Eigen::Vector2d& q : quad) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const int step = options_.torso_sample_px;
  const int x0 = std::max(0, static_cast<int>(std::floor(lo.x()))), y0 = std::max(0, static_cast<int>(std::floor(lo.y())));
  const int x1 = std::min(depth_m.cols - 1, static_cast<int>(std::ceil(hi.x())));
  const int y1 = std::min(depth_m.rows - 1, static_cast<int>(std::ceil(hi.y())));
  const int gw = x1 >= x0 ? (x1 - x0) / step + 1 : 0, gh = y1 >= y0 ? (y1 - y0) / step + 1 : 0;
  grid_.assign(static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh), -1);
  grid_z_.assign(grid_.size(), 0.0f);
  std::vector<float>& grid_z = grid_z_;
  const std::optional<Eigen::Vector2d> chest = rays_.camera().Project(mid - up * (0.08 * H));
  int seed = -1;
  double seed_d2 = std::numeric_limits<double>::infinity();
  for (int gy = 0; gy < gh; ++gy) {
    for (int gx = 0; gx < gw; ++gx) {
      const int x = x0 + gx * step, y = y0 + gy * step;
      if (!silhouette.mask.at<std::uint8_t>(y, x) || !InsideConvexQuad(quad, Eigen::Vector2d(x, y))) continue;
      const float z = depth_m.at<float>(y, x);
      if (!(z > 0.0f)) continue;
      const int g = gy * gw + gx;
      grid_[static_cast<std::size_t>(g)] = 0;  // a sample, not yet reached
      grid_z[static_cast<std::size_t>(g)] = z;
      if (chest) {
        const double d2 = (Eigen::Vector2d(x, y) - *chest).squaredNorm();
        if (d2 < seed_d2) {
          seed_d2 = d2;
          seed = g;
        }
      }
    }
  }
  // The samples connected to the chest in the image and in depth.
  points_.clear();
  if (seed >= 0) {
    stack_.assign(1, seed);
    grid_[static_cast<std::size_t>(seed)] = 1;
    const double step_scale = std::max(1.0, 0.5 * step);
    while (!stack_.empty()) {
      const int g = stack_.back();
      stack_.pop_back();
      const int gx = g % gw, gy = g / gw;
      const float z = grid_z[static_cast<std::size_t>(g)];
      points_.push_back(rays_.Point(x0 + gx * step, y0 + gy * step, z));
      const double max_dz =
          (options_.silhouette.max_depth_step_m + options_.silhouette.depth_step_per_m2 * z * z) * step_scale;
      const int nx[4] = {gx - 1, gx + 1, gx, gx}, ny[4] = {gy, gy, gy - 1, gy + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= gw || ny[k] >= gh) continue;
        const int n = ny[k] * gw + nx[k];
        if (grid_[static_cast<std::size_t>(n)] != 0) continue;
        if (std::abs(grid_z[static_cast<std::size_t>(n)] - z) > max_dz) continue;
        grid_[static_cast<std::size_t>(n)] = 1;
        stack_.push_back(n);
      }
    }
  }
  out->torso_points = static_cast<int>(points_.size());
  if (out->torso_points < options_.min_torso_points) {
    out->failure = common::Failure::kTooFewPoints;
    out->detail = std::to_string(out->torso_points) + " torso points < min_torso_points " +
                  std::to_string(options_.min_torso_points);
    return false;
  }
  if (options_.torso_with_shoulder_areas && measured_pair) {
    for (const int k : {out->pair.left, out->pair.right}) {
      const ShoulderCandidate& c = measured_pair->candidates[static_cast<std::size_t>(k)];
      const auto begin = measured_pair->area_points_m.begin() + c.first_point;
      points_.insert(points_.end(), begin, begin + c.area_points);
    }
  } else if (options_.torso_with_shoulder_areas) {
    // No pair measured this frame: the surface about each predicted shoulder joint, the user's
    // pixels whose points lie within the shoulder area's radius plus the joint's of it.
    const double reach = (options_.shoulders.shoulder_area_radius_h + options_.shoulders.max_sphere_radius_h) * H;
    for (const Eigen::Vector3d& joint : {left_m, right_m}) {
      AppendUserPointsNear(joint, reach, options_.shoulders.pixel_stride, depth_m, silhouette,
                           [](const Eigen::Vector3d&) { return true; }, &points_);
    }
  }
  torso_points_.assign(points_.begin(), points_.end());
  out->torso_fit = FitEllipsoid(points_, start, options_.torso_fit);
  out->torso = out->torso_fit.ellipsoid;
  return true;
}

bool TorsoTracker::CoastTorso(const User& user, const cv::Mat& depth_m, const Silhouette& silhouette, UserResult* out) {
  const Ellipsoid& last = user.coast_torso;
  const double scale = options_.coast_gate_scale, scale2 = scale * scale;
  points_.clear();
  AppendUserPointsNear(last.centre_m, scale * last.semi_axes_m.maxCoeff(), options_.torso_sample_px, depth_m, silhouette,
                       [&](const Eigen::Vector3d& p) { return last.K(p) <= scale2; }, &points_);
  out->torso_points = static_cast<int>(points_.size());
  if (out->torso_points < options_.min_torso_points) return false;
  torso_points_.assign(points_.begin(), points_.end());
  EllipsoidFitOptions fit = options_.torso_fit;
  fit.rotation_prior_m_per_rad = options_.coast_rotation_prior_m_per_rad;
  out->torso_fit = FitEllipsoid(points_, last, fit);
  out->torso = out->torso_fit.ellipsoid;
  return out->torso_fit.Usable();
}

void TorsoTracker::FitArm(int side, const Eigen::Vector3d& shoulder_m, const Eigen::Vector3d& up_m, double H,
                          const common::SegmentLengths& lengths, const std::optional<SeenHand>& hand,
                          const Eigen::Vector3d& face_m, const cv::Mat& depth_m, const Silhouette& silhouette,
                          const Ellipsoid& torso, const Eigen::Isometry3d& T_world_camera, UserResult* out) {
  const double margin = options_.arm_margin_h * H, radius = options_.arm_radius_h * H;
  const double exclusion2 = options_.arm_torso_exclusion * options_.arm_torso_exclusion;
  // The head: a sphere about the face, pushed back from it by a head radius.
  const double head_radius = 0.5 * lengths.head_m * 1.15;
  const Eigen::Vector3d head_centre = face_m + face_m.normalized() * (0.6 * head_radius);
  const int step = options_.arm_sample_px;

  // The user's points within `reach` of `from`, beyond the torso and the head and the parts
  // in `excluded`.
  auto gather = [&](const Eigen::Vector3d& from, double reach, const Ellipsoid* excluded) {
    points_.clear();
    AppendUserPointsNear(
        from, reach, step, depth_m, silhouette,
        [&](const Eigen::Vector3d& p) {
          return torso.K(p) >= exclusion2 && (p - head_centre).norm() >= head_radius &&
                 !(excluded && excluded->K(p) < exclusion2);
        },
        &points_);
  };
  // Fits a limb part hanging from `from` of the given length, its start along `direction`
  // (unit); returns the far end, or nullopt.
  auto fit_part = [&](const Eigen::Vector3d& from, double length, const Eigen::Vector3d& direction,
                      Ellipsoid* fitted) -> std::optional<Eigen::Vector3d> {
    Ellipsoid start;
    const Eigen::Matrix3d Q = BasisAlong(direction, up_m);
    start.R = Q.transpose();
    start.centre_m = from + direction * (0.5 * length);
    start.semi_axes_m = Eigen::Vector3d(0.5 * length, radius, radius);
    const EllipsoidFitSummary fit = FitEllipsoid(points_, start, options_.arm_fit);
    if (!fit.Usable()) return std::nullopt;
    *fitted = fit.ellipsoid;
    Eigen::Vector3d axis = fitted->Axis(0);
    if (axis.dot(fitted->centre_m - from) < 0.0) axis = -axis;
    return Eigen::Vector3d(fitted->centre_m + axis * fitted->semi_axes_m.x());
  };
  auto mean_direction = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& fallback) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : points_) sum += p - from;
    return sum.norm() > 1e-9 ? Eigen::Vector3d(sum.normalized()) : fallback;
  };

  gather(shoulder_m, lengths.upper_arm_m + margin, nullptr);
  if (static_cast<int>(points_.size()) < options_.min_arm_points) return;
  Eigen::Vector3d toward = -up_m;
  if (hand && (hand->surface_m - shoulder_m).norm() > 1e-6) toward = (hand->surface_m - shoulder_m).normalized();
  Ellipsoid upper;
  const std::optional<Eigen::Vector3d> elbow = fit_part(shoulder_m, lengths.upper_arm_m, mean_direction(shoulder_m, toward), &upper);
  if (!elbow) return;
  // The fit's far end is on the arm's near surface; the joint is a radius behind it.
  const Eigen::Vector3d elbow_axis = BehindSurface(*elbow, radius);
  out->elbow_world_m[side] = T_world_camera * elbow_axis;
  if (hand) {
    // The hand gives the wrist and bounds the elbow (arm_chain.h). A hand cut by the image's
    // edge shows only its wrist's end, where its centre is.
    ArmChainInput chain;
    chain.shoulder_m = shoulder_m;
    chain.elbow_fit_m = elbow_axis;
    chain.wrist_m = WristBehindHand(BehindSurface(hand->surface_m, options_.hand_depth_h * H), elbow_axis,
                                    hand->cut_by_edge ? 0.0 : options_.hand_to_wrist_h * H);
    chain.down = -up_m;
    chain.upper_arm_m = lengths.upper_arm_m;
    chain.forearm_m = lengths.forearm_m;
    chain.forearm_tolerance = options_.forearm_tolerance;
    const ArmChain joints = ChainFromWrist(chain);
    // A merged blob's centre (its track shares a skin component with another's: a hand at the
    // face, hands together, a shirt's skin-coloured stripes) is not sure enough to move the
    // fitted elbow: where the two disagree, the fit stands and the hand is not used.
    if (!(hand->merged && joints.elbow_moved)) {
      out->elbow_world_m[side] = T_world_camera * joints.elbow_m;
      out->wrist_world_m[side] = T_world_camera * joints.wrist_m;
      return;
    }
  }
  // No hand (or one not used): the forearm's ellipsoid, from the elbow on along the upper
  // arm's points' way.
  gather(*elbow, lengths.forearm_m + margin, &upper);
  if (static_cast<int>(points_.size()) < options_.min_arm_points) return;
  Ellipsoid forearm;
  const std::optional<Eigen::Vector3d> wrist =
      fit_part(*elbow, lengths.forearm_m, mean_direction(*elbow, (*elbow - shoulder_m).normalized()), &forearm);
  if (wrist) out->wrist_world_m[side] = T_world_camera * BehindSurface(*wrist, radius);
}

TorsoRgbdEstimator::TorsoRgbdEstimator(const Options& options) : DescribedEstimator(options) {}

void TorsoRgbdEstimator::Reset(const common::Background& background) {
  trackers_.clear();
  empty_frames_ = skin_tracker::EmptyColourFrames(background);
}

common::Estimate TorsoRgbdEstimator::Process(const common::Observation& observation) {
  common::Estimate estimate;
  if (trackers_.size() != observation.cameras.size()) {
    trackers_.clear();
    trackers_.reserve(observation.cameras.size());
    for (std::size_t k = 0; k < observation.cameras.size(); ++k) {
      trackers_.emplace_back(options_);
      trackers_.back().Reset(k < empty_frames_.size() ? empty_frames_[k] : std::vector<cv::Mat>{});
    }
  }
  int rgbd_cameras = 0;
  for (std::size_t k = 0; k < observation.cameras.size(); ++k) {
    const common::CameraObservation& camera = observation.cameras[k];
    if (camera.bgr.empty() || !camera.HasDepth() || camera.IsFisheye()) continue;
    if (camera.bgr.type() != CV_8UC3 || camera.depth_m.type() != CV_32F || camera.bgr.size() != camera.depth_m.size()) {
      estimate.Fail(common::Failure::kBadInput, "camera '" + camera.name +
                                                    "': need CV_8UC3 colour and CV_32F depth of the same size");
      return estimate;
    }
    ++rgbd_cameras;
    const std::vector<UserResult>& users = trackers_[k].Process(
        observation.time_s, camera.bgr, camera.depth_m, std::get<common::PinholeCamera>(camera.model), camera.T_world_camera);
    for (const UserResult& u : users) {
      if (!u.ok) {
        estimate.track_failures.push_back({static_cast<int>(k), u.track_id, u.failure, u.detail});
        continue;
      }
      common::PersonEstimate& person = estimate.AddPerson(static_cast<int>(k), u.track_id);
      person.torso_yaw_rad = u.torso_yaw_rad;
      person.head_px = u.face_px;
      std::array<Eigen::Vector3d, common::kNumJoints> joints;
      joints.fill(kNaNPoint);
      using common::Index;
      using common::Joint;
      joints[Index(Joint::kLShoulder)] = u.shoulder_world_m[0];
      joints[Index(Joint::kRShoulder)] = u.shoulder_world_m[1];
      joints[Index(Joint::kLElbow)] = u.elbow_world_m[0];
      joints[Index(Joint::kRElbow)] = u.elbow_world_m[1];
      joints[Index(Joint::kLWrist)] = u.wrist_world_m[0];
      joints[Index(Joint::kRWrist)] = u.wrist_world_m[1];
      person.joints_world_m = joints;
      person.extra = {{"torso_pitch_deg", common::RadToDeg(u.torso_pitch_rad)},
                      {"torso_roll_deg", common::RadToDeg(u.torso_roll_rad)},
                      {"torso_heading_world_deg", common::RadToDeg(u.torso_heading_world_rad)},
                      {"torso_semi_axis_a_m", u.torso.semi_axes_m.x()},
                      {"torso_semi_axis_b_m", u.torso.semi_axes_m.y()},
                      {"torso_semi_axis_c_m", u.torso.semi_axes_m.z()},
                      {"torso_fit_rms_m", u.torso_fit.rms_m},
                      {"torso_fit_iterations", static_cast<double>(u.torso_fit.iterations)},
                      {"stature_m", u.height_m}};
    }
  }
  if (rgbd_cameras == 0) {
    estimate.Fail(common::Failure::kMissingInput, "no pinhole camera gives both colour and depth");
  } else if (!estimate.people.empty()) {
    estimate.valid = true;
  } else if (!estimate.track_failures.empty()) {
    const common::TrackFailure& first = estimate.track_failures.front();
    estimate.Fail(first.failure, "face " + std::to_string(first.track_id) + ": " + first.detail);
  } else {
    estimate.Fail(common::Failure::kNoPersonFound, "no face among the skin tracker's blobs");
  }
  return estimate;
}

}  // namespace posebench::torso_rgbd
