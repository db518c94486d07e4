#include "algorithms/skin_tracker/blob_classifier.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace posebench::skin_tracker {
namespace {

using common::BlobClass;

constexpr int kFace = static_cast<int>(BlobClass::kFace);
constexpr int kLeft = static_cast<int>(BlobClass::kLeftHand);
constexpr int kRight = static_cast<int>(BlobClass::kRightHand);

// A hand takes any shape and tilt when it moves or holds something (elongation uniform on
// [1, 6], tilt on [0, 90] deg, speed about hand_mean_speed), and half the time it rests,
// compact, upright and as still as a face; so shape, tilt and speed say less about a hand than
// about a face, and location decides.
constexpr double kHandRestingShare = 0.5;
constexpr double kHandElongationDensity = 1.0 / 5.0;
constexpr double kHandTiltDensity = 1.0 / 90.0;
constexpr double kRestingHandElongation = 1.4, kRestingHandElongationSigma = 0.35;
constexpr double kRestingHandTiltSigmaDeg = 25.0;
// A blob above makes this one a hand only if it may be a face itself (a new track's uniform
// belief is 1/3): a raised hand known to be a hand never does, even over a face whose belief
// has gone wrong, so such a face can recover.
constexpr double kMinAboveFaceBelief = 0.2;
// How much farther below its face a hand reaches than to the side: an arm hangs about 3.5
// face heights down, and reaches about 2 face widths out from the face's centre when it
// gestures.
constexpr double kHandDropToReach = 1.6;

double Gaussian(double x, double mean, double sigma) {
  const double z = (x - mean) / sigma;
  return std::exp(-0.5 * z * z) / (sigma * std::sqrt(2.0 * std::numbers::pi));
}

double Exponential(double x, double mean) { return std::exp(-x / mean) / mean; }

// Speeds are measured from a few frames' Kalman velocity and a face does move now and then (a
// nod, a step): each class's speed density is its exponential mixed with a broad one, so that
// no single frame's speed can rule a class out.
double SpeedDensity(double speed, double mean) {
  constexpr double kBroadMean = 6.0, kBroadShare = 0.1;
  return (1.0 - kBroadShare) * Exponential(speed, mean) + kBroadShare * Exponential(speed, kBroadMean);
}

struct Features {
  double elongation = 1.0;
  double tilt_deg = 0.0;
  double speed = 0.0;  ///< diameters per second
  bool top = true;
  bool has_face = false;
  double face_offset = 0.0;  ///< (x - face x) / face diameter
  int under = -1;            ///< under the silhouette: 1 yes, 0 no, -1 not known
};

// Through a gap of up to this many background pixels a run of foreground goes on: a striped
// shirt's pale stripes on a pale wall leave such gaps in the silhouette.
constexpr int kForegroundGapPx = 2;

// Foreground at (y, x), treating pixels outside the image as background.
bool Fg(const cv::Mat& foreground, int y, int x) {
  return y >= 0 && y < foreground.rows && x >= 0 && x < foreground.cols && foreground.at<std::uint8_t>(y, x) != 0;
}

// How far the silhouette goes on from (y, x) in steps of (dy, dx), gaps of kForegroundGapPx
// bridged: the number of steps to its last foreground pixel (0 when (y, x) is its end).
int ForegroundRun(const cv::Mat& foreground, int y, int x, int dy, int dx) {
  int last = 0, gap = 0;
  for (int k = 1;; ++k) {
    const int yy = y + k * dy, xx = x + k * dx;
    if (yy < 0 || yy >= foreground.rows || xx < 0 || xx >= foreground.cols) return last;
    if (Fg(foreground, yy, xx)) {
      last = k;
      gap = 0;
    } else if (++gap > kForegroundGapPx) {
      return last;
    }
  }
}

// The silhouette above a track: the median, over the middle half of its columns, of the
// foreground run straight up from its top pixel in that column (pixels), and the silhouette's
// width on the row above its top at its centre column (pixels; 0 when that is background).
// False without pixels.
struct Above {
  double run_px = 0.0;
  double width_px = 0.0;
};
bool SilhouetteAbove(const BlobTrack& t, const cv::Mat& foreground, Above* out) {
  if (t.pixels.empty()) return false;
  int x_min = t.pixels.front().x, x_max = x_min;
  for (const cv::Point& p : t.pixels) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
  }
  const int width = x_max - x_min + 1;
  const int from = x_min + width / 4, to = x_max - width / 4;  // inclusive
  std::vector<int> top(static_cast<std::size_t>(to - from + 1), foreground.rows);
  for (const cv::Point& p : t.pixels) {
    if (p.x < from || p.x > to) continue;
    int& y = top[static_cast<std::size_t>(p.x - from)];
    y = std::min(y, p.y);
  }
  std::vector<int> runs;
  runs.reserve(top.size());
  for (int x = from; x <= to; ++x) {
    const int y0 = top[static_cast<std::size_t>(x - from)];
    if (y0 >= foreground.rows) continue;
    runs.push_back(ForegroundRun(foreground, y0, x, -1, 0));
  }
  if (runs.empty()) return false;
  std::nth_element(runs.begin(), runs.begin() + static_cast<std::ptrdiff_t>(runs.size() / 2), runs.end());
  out->run_px = runs[runs.size() / 2];
  const int xc = std::clamp(static_cast<int>(std::lround(t.mean_px.x())), from, to);
  const int yw = top[static_cast<std::size_t>(xc - from)] - 1;
  out->width_px = 0.0;
  if (Fg(foreground, yw, xc)) {
    out->width_px = 1 + ForegroundRun(foreground, yw, xc, 0, -1) + ForegroundRun(foreground, yw, xc, 0, 1);
  }
  return true;
}

int ArgMax(const Belief& b) {
  return static_cast<int>(std::max_element(b.begin(), b.end()) - b.begin());
}

}  // namespace

bool BlobClassifierOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!(likelihood_weight > 0.0 && likelihood_weight <= 1.0)) return fail("likelihood_weight must be in (0, 1]");
  if (!(belief_floor >= 0.0 && belief_floor < 1.0)) return fail("belief_floor must be in [0, 1)");
  if (!(face_elongation >= 1.0) || !(face_elongation_sigma > 0.0)) {
    return fail("need face_elongation >= 1 and face_elongation_sigma > 0");
  }
  if (!(face_tilt_sigma_deg > 0.0)) return fail("face_tilt_sigma_deg must be > 0");
  if (!(face_mean_speed > 0.0) || !(hand_mean_speed > 0.0)) return fail("mean speeds must be > 0");
  for (double p : {face_top_probability, hand_top_probability}) {
    if (!(p > 0.0 && p < 1.0)) return fail("top probabilities must be in (0, 1)");
  }
  if (!(under_silhouette_widths > 0.0)) return fail("under_silhouette_widths must be > 0");
  for (double p : {face_under_probability, hand_under_probability}) {
    if (!(p > 0.0 && p < 1.0)) return fail("under probabilities must be in (0, 1)");
  }
  if (!(above_gap_diameters >= 0.0)) return fail("above_gap_diameters must be >= 0");
  if (!(reach_diameters > 0.0) || !(side_scale_diameters > 0.0) || !(hand_face_max_diameters > 0.0)) {
    return fail("reach_diameters, side_scale_diameters and hand_face_max_diameters must be > 0");
  }
  return true;
}

BlobClassifier::BlobClassifier(const BlobClassifierOptions& options) : options_(options) {}

void BlobClassifier::Reset() { beliefs_.clear(); }

Belief BlobClassifier::BeliefOf(int track_id) const {
  const auto it = beliefs_.find(track_id);
  if (it != beliefs_.end()) return it->second;
  return {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
}

common::BlobClass BlobClassifier::ClassOf(int track_id) const {
  return static_cast<BlobClass>(ArgMax(BeliefOf(track_id)));
}

int BlobClassifier::FaceOf(const std::vector<BlobTrack>& tracks, std::size_t hand_index) const {
  const BlobTrack& hand = tracks[hand_index];
  int best = -1;
  double best_distance = 0.0;
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    if (j == hand_index || !tracks[j].Seen() || ClassOf(tracks[j].id) != BlobClass::kFace) continue;
    const Eigen::Vector2d offset = hand.mean_px - tracks[j].mean_px;
    const double face_diameter = Diameter(tracks[j]);
    if (offset.norm() > options_.hand_face_max_diameters * face_diameter) continue;
    // In the face's own diameters, and with a hand's drop below its face counting less than
    // its reach to the side (a hanging arm puts the hand about three face heights down, where
    // the neighbour's face may be nearer in pixels): a near person's large face owns the
    // hands below it, not a far neighbour's small one beside them.
    const double d = std::hypot(offset.x(), offset.y() / kHandDropToReach) / face_diameter;
    if (best < 0 || d < best_distance) {
      best = static_cast<int>(j);
      best_distance = d;
    }
  }
  return best;
}

void BlobClassifier::Update(const std::vector<BlobTrack>& tracks, const cv::Mat& foreground) {
  // Forget ended tracks.
  for (auto it = beliefs_.begin(); it != beliefs_.end();) {
    const bool live = std::any_of(tracks.begin(), tracks.end(), [&](const BlobTrack& t) { return t.id == it->first; });
    it = live ? std::next(it) : beliefs_.erase(it);
  }
  // Features first, from the beliefs as they stood, so the order of tracks does not matter.
  std::vector<Features> features(tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const BlobTrack& t = tracks[i];
    if (!t.Seen()) continue;
    Features& f = features[i];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(t.shape_cov_px2);
    f.elongation = Elongation(t);
    const Eigen::Vector2d axis = eig.eigenvectors().col(1);
    f.tilt_deg = std::acos(std::min(1.0, std::abs(axis.y()))) * 180.0 / std::numbers::pi;
    const double diameter = Diameter(t);
    // Speed relative to the other blobs of its body (those within reach): a walking person's
    // face moves as fast as their hands, but not relative to them.
    Eigen::Vector2d body_velocity = Eigen::Vector2d::Zero();
    int body_blobs = 0;
    for (std::size_t j = 0; j < tracks.size(); ++j) {
      const BlobTrack& o = tracks[j];
      if (j == i || !o.Seen()) continue;
      const double od = Diameter(o);
      const Eigen::Vector2d d = o.mean_px - t.mean_px;
      // Above, as a face is above its own hands: higher by a gap and within reach, and at
      // least as face-like and plausibly a face (a raised hand above its face does not make
      // the face a hand; another person's face level with this one is not above it).
      const bool above = d.y() < -options_.above_gap_diameters * od && std::abs(d.x()) < options_.reach_diameters * od;
      const double above_face = BeliefOf(o.id)[kFace];
      if (above && above_face >= BeliefOf(t.id)[kFace] && above_face >= kMinAboveFaceBelief) f.top = false;
      if (d.norm() < options_.hand_face_max_diameters * std::max(diameter, od)) {
        body_velocity += o.Velocity();
        ++body_blobs;
      }
    }
    const Eigen::Vector2d own = t.Velocity();
    f.speed = (body_blobs > 0 ? own - body_velocity / body_blobs : own).norm() / diameter;
    if (!foreground.empty()) {
      Above above;
      if (SilhouetteAbove(t, foreground, &above)) {
        f.under = above.run_px > options_.under_silhouette_widths * std::max(above.width_px, 1.0) ? 1 : 0;
      }
    }
    const int face = FaceOf(tracks, i);
    if (face >= 0) {
      f.has_face = true;
      f.face_offset = (t.mean_px.x() - tracks[static_cast<std::size_t>(face)].mean_px.x()) /
                      Diameter(tracks[static_cast<std::size_t>(face)]);
    }
  }
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const BlobTrack& t = tracks[i];
    if (!t.Seen()) continue;
    const Features& f = features[i];
    double face = Gaussian(f.elongation, options_.face_elongation, options_.face_elongation_sigma) *
                        2.0 * Gaussian(f.tilt_deg, 0.0, options_.face_tilt_sigma_deg) *
                        SpeedDensity(f.speed, options_.face_mean_speed) *
                        (f.top ? options_.face_top_probability : 1.0 - options_.face_top_probability);
    const double hand_shape =
        kHandRestingShare * Gaussian(f.elongation, kRestingHandElongation, kRestingHandElongationSigma) +
        (1.0 - kHandRestingShare) * kHandElongationDensity;
    const double hand_tilt = kHandRestingShare * 2.0 * Gaussian(f.tilt_deg, 0.0, kRestingHandTiltSigmaDeg) +
                             (1.0 - kHandRestingShare) * kHandTiltDensity;
    const double hand_speed = kHandRestingShare * SpeedDensity(f.speed, options_.face_mean_speed) +
                              (1.0 - kHandRestingShare) * SpeedDensity(f.speed, options_.hand_mean_speed);
    double hand = hand_shape * hand_tilt * hand_speed *
                  (f.top ? options_.hand_top_probability : 1.0 - options_.hand_top_probability);
    if (f.under >= 0) {
      face *= f.under ? options_.face_under_probability : 1.0 - options_.face_under_probability;
      hand *= f.under ? options_.hand_under_probability : 1.0 - options_.hand_under_probability;
    }
    // The person's left hand is on the image's right of their face when they face the camera.
    const double left_share =
        f.has_face ? 1.0 / (1.0 + std::exp(-f.face_offset / options_.side_scale_diameters)) : 0.5;
    Belief likelihood{};
    likelihood[kFace] = face;
    likelihood[kLeft] = hand * left_share;
    likelihood[kRight] = hand * (1.0 - left_share);
    Belief b = BeliefOf(t.id);
    double sum = 0.0;
    for (int c = 0; c < common::kNumBlobClasses; ++c) {
      b[c] *= std::pow(std::max(likelihood[c], 1e-300), options_.likelihood_weight);
      sum += b[c];
    }
    for (int c = 0; c < common::kNumBlobClasses; ++c) {
      b[c] = (1.0 - options_.belief_floor) * (sum > 0.0 ? b[c] / sum : 1.0 / 3.0) + options_.belief_floor / 3.0;
    }
    beliefs_[t.id] = b;
  }
}

}  // namespace posebench::skin_tracker

namespace posebench::skin_tracker {

std::vector<common::OptionField> BlobClassifierOptions::Fields() {
  return {
      {"likelihood_weight", "exponent", "tempering of a frame's likelihoods", &likelihood_weight},
      {"belief_floor", "fraction", "uniform share mixed into every belief each frame", &belief_floor},
      {"face_elongation", "axis ratio", "typical face (with neck) elongation", &face_elongation},
      {"face_elongation_sigma", "axis ratio", "spread of the face elongation", &face_elongation_sigma},
      {"face_tilt_sigma_deg", "deg", "spread of a face's tilt from vertical", &face_tilt_sigma_deg},
      {"face_mean_speed", "diameters/s", "mean speed of a face", &face_mean_speed},
      {"hand_mean_speed", "diameters/s", "mean speed of a hand", &hand_mean_speed},
      {"face_top_probability", "probability", "a face has no skin blob above it", &face_top_probability},
      {"hand_top_probability", "probability", "a hand has no skin blob above it", &hand_top_probability},
      {"reach_diameters", "diameters", "horizontal reach of \"above\"", &reach_diameters},
      {"above_gap_diameters", "diameters", "how much higher \"above\" is", &above_gap_diameters},
      {"side_scale_diameters", "face diameters", "scale of the left / right logistic", &side_scale_diameters},
      {"hand_face_max_diameters", "face diameters", "farthest a hand may be from its face", &hand_face_max_diameters},
      {"under_silhouette_widths", "widths", "foreground run above a blob, in the silhouette's widths there, that puts it under the silhouette", &under_silhouette_widths},
      {"face_under_probability", "probability", "a face is under the silhouette", &face_under_probability},
      {"hand_under_probability", "probability", "a hand is under the silhouette", &hand_under_probability},
  };
}

}  // namespace posebench::skin_tracker
