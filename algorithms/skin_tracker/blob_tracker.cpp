#include "algorithms/skin_tracker/blob_tracker.h"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

namespace posebench::skin_tracker {

bool BlobDetectionOptions::IsValid(std::string* error) const {
  if (!(low_threshold > 0.0 && low_threshold <= high_threshold && high_threshold <= 1.0)) {
    if (error) *error = "need 0 < low_threshold <= high_threshold <= 1";
    return false;
  }
  if (min_blob_area_px < 1) {
    if (error) *error = "min_blob_area_px must be >= 1";
    return false;
  }
  if (open_radius_px < 0 || open_radius_px > 10) {
    if (error) *error = "open_radius_px must be in [0, 10]";
    return false;
  }
  if (close_radius_px < 0 || close_radius_px > 10) {
    if (error) *error = "close_radius_px must be in [0, 10]";
    return false;
  }
  return true;
}

bool BlobTrackerOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (hypotheses_per_track < 4) return fail("hypotheses_per_track must be >= 4");
  if (cell_px < 1 || cell_px > 32) return fail("cell_px must be in [1, 32]");
  if (!(kernel_sigma_px > 0.0) || !(max_kernel_sigma_px >= kernel_sigma_px)) {
    return fail("need 0 < kernel_sigma_px <= max_kernel_sigma_px");
  }
  if (!(support_fraction > 0.0 && support_fraction < 1.0)) return fail("support_fraction must be in (0, 1)");
  if (!(acceleration_sigma_px_s2 >= 0.0)) return fail("acceleration_sigma_px_s2 must be >= 0");
  if (!(measurement_sigma_px > 0.0)) return fail("measurement_sigma_px must be > 0");
  if (!(initial_speed_sigma_px_s >= 0.0)) return fail("initial_speed_sigma_px_s must be >= 0");
  if (min_new_track_px < 1 || min_support_px < 1) return fail("min_new_track_px and min_support_px must be >= 1");
  if (!(max_coast_s >= 0.0)) return fail("max_coast_s must be >= 0");
  if (!(reacquire_gate_sigma >= 0.0) || !(attach_gate_sigma >= 0.0)) {
    return fail("reacquire_gate_sigma and attach_gate_sigma must be >= 0");
  }
  if (!(merge_after_s >= 0.0) || !(merge_max_relative_speed >= 0.0)) {
    return fail("merge_after_s and merge_max_relative_speed must be >= 0");
  }
  return true;
}

void DetectBlobs(const cv::Mat& probability, const BlobDetectionOptions& options, SkinBlobs* out) {
  CV_Assert(probability.type() == CV_8U);
  const auto lo = static_cast<int>(std::ceil(options.low_threshold * 255.0 - 1e-9));
  const auto hi = static_cast<int>(std::ceil(options.high_threshold * 255.0 - 1e-9));
  cv::Mat low;
  cv::compare(probability, std::max(lo, 1) - 0.5, low, cv::CMP_GT);

  if (options.close_radius_px > 0) {
    // Closing joins a blob that noise or a shadowed fold broke into pieces.
    const int k = 2 * options.close_radius_px + 1;
    cv::morphologyEx(low, low, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }
  if (options.open_radius_px > 0) {
    const int k = 2 * options.open_radius_px + 1;
    cv::morphologyEx(low, low, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }
  cv::Mat stats, centroids;
  const int n = cv::connectedComponentsWithStats(low, out->labels, stats, centroids, 8, CV_32S);
  // The strongest pixel of each component decides whether it has a seed.
  std::vector<int> strongest(static_cast<std::size_t>(n), 0);
  for (int y = 0; y < probability.rows; ++y) {
    const auto* p = probability.ptr<std::uint8_t>(y);
    const auto* l = out->labels.ptr<int>(y);
    for (int x = 0; x < probability.cols; ++x) {
      if (l[x] > 0) strongest[static_cast<std::size_t>(l[x])] = std::max<int>(strongest[static_cast<std::size_t>(l[x])], p[x]);
    }
  }
  std::vector<int> blob_of(static_cast<std::size_t>(n), -1);
  out->blobs.clear();
  int total = 0;
  for (int k = 1; k < n; ++k) {
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (area < options.min_blob_area_px || strongest[static_cast<std::size_t>(k)] < hi) continue;
    SkinBlobs::Blob b;
    b.area_px = area;
    b.box = cv::Rect(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                     stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
    b.centroid_px = Eigen::Vector2d(centroids.at<double>(k, 0), centroids.at<double>(k, 1));
    b.first = total;
    total += area;
    blob_of[static_cast<std::size_t>(k)] = static_cast<int>(out->blobs.size());
    out->blobs.push_back(b);
  }
  out->pixels.resize(static_cast<std::size_t>(total));
  std::vector<int> next(out->blobs.size());
  for (std::size_t b = 0; b < out->blobs.size(); ++b) next[b] = out->blobs[b].first;
  for (int y = 0; y < probability.rows; ++y) {
    auto* l = out->labels.ptr<int>(y);
    for (int x = 0; x < probability.cols; ++x) {
      if (l[x] == 0) continue;
      const int b = blob_of[static_cast<std::size_t>(l[x])];
      l[x] = b + 1;
      if (b >= 0) out->pixels[static_cast<std::size_t>(next[static_cast<std::size_t>(b)]++)] = cv::Point(x, y);
    }
  }
}

double Diameter(const BlobTrack& track) {
  const double area = track.Seen() ? static_cast<double>(track.pixels.size())
                                   : 4.0 * std::numbers::pi * std::sqrt(std::max(track.shape_cov_px2.determinant(), 1e-6));
  return std::max(1.0, 2.0 * std::sqrt(area / std::numbers::pi));
}

double Elongation(const BlobTrack& track) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(track.shape_cov_px2);
  const double minor = std::max(eig.eigenvalues()(0), 1e-6), major = std::max(eig.eigenvalues()(1), minor);
  return std::sqrt(major / minor);
}

void PixelMoments(const std::vector<cv::Point>& pixels, Eigen::Vector2d* mean, Eigen::Matrix2d* cov) {
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (const cv::Point& p : pixels) {
    sx += p.x;
    sy += p.y;
    sxx += static_cast<double>(p.x) * p.x;
    syy += static_cast<double>(p.y) * p.y;
    sxy += static_cast<double>(p.x) * p.y;
  }
  const double n = std::max<double>(1.0, static_cast<double>(pixels.size()));
  *mean = Eigen::Vector2d(sx / n, sy / n);
  (*cov)(0, 0) = std::max(sxx / n - mean->x() * mean->x(), 0.0) + 1.0 / 12.0;
  (*cov)(1, 1) = std::max(syy / n - mean->y() * mean->y(), 0.0) + 1.0 / 12.0;
  (*cov)(0, 1) = (*cov)(1, 0) = sxy / n - mean->x() * mean->y();
}

namespace {

// New hypotheses: an even spread over the track's pixels (raster order), relative to their mean.
void Resample(int hypotheses, BlobTrack* t) {
  const std::size_t n = t->pixels.size();
  const std::size_t m = std::min<std::size_t>(n, static_cast<std::size_t>(hypotheses));
  t->hypotheses_px.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const cv::Point& p = t->pixels[((2 * k + 1) * n) / (2 * m)];
    t->hypotheses_px[k] = Eigen::Vector2f(static_cast<float>(p.x - t->mean_px.x()),
                                          static_cast<float>(p.y - t->mean_px.y()));
  }
}

}  // namespace

BlobTracker::BlobTracker(const BlobTrackerOptions& options, int first_id)
    : options_(options), first_id_(first_id), next_id_(first_id) {}

void BlobTracker::Reset() {
  tracks_.clear();
  next_id_ = first_id_;
  last_time_s_ = 0.0;
  started_ = false;
}

void BlobTracker::Predict(double dt_s) {
  if (dt_s <= 0.0) return;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt_s;
  // White acceleration noise (discrete constant-velocity model).
  const double q = options_.acceleration_sigma_px_s2 * options_.acceleration_sigma_px_s2;
  const double dt2 = dt_s * dt_s, dt3 = dt2 * dt_s, dt4 = dt3 * dt_s;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  for (int a = 0; a < 2; ++a) {
    Q(a, a) = q * dt4 / 4.0;
    Q(a, a + 2) = Q(a + 2, a) = q * dt3 / 2.0;
    Q(a + 2, a + 2) = q * dt2;
  }
  for (BlobTrack& t : tracks_) {
    t.state = F * t.state;
    t.covariance = F * t.covariance * F.transpose() + Q;
  }
}

void BlobTracker::BuildSupport(const SkinBlobs& blobs) {
  const int cell = options_.cell_px;
  const cv::Size grid((blobs.labels.cols + cell - 1) / cell, (blobs.labels.rows + cell - 1) / cell);
  best_density_.create(grid, CV_32F);
  best_density_.setTo(0.0f);
  owner_.create(grid, CV_16S);
  owner_.setTo(-1);
  for (std::size_t ti = 0; ti < tracks_.size(); ++ti) {
    const BlobTrack& t = tracks_[ti];
    if (t.hypotheses_px.empty()) continue;
    const double position_var = 0.5 * (t.covariance(0, 0) + t.covariance(1, 1));
    // Capped: a track coasting for long has a position uncertainty the size of the image, and
    // a density that wide claims everything (and costs a blur of the whole image).
    const double sigma_cells =
        std::min(std::sqrt(options_.kernel_sigma_px * options_.kernel_sigma_px + position_var),
                 options_.max_kernel_sigma_px) / cell;
    const Eigen::Vector2d c = t.Centre();
    float x0 = std::numeric_limits<float>::max(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const Eigen::Vector2f& h : t.hypotheses_px) {
      x0 = std::min(x0, h.x());
      y0 = std::min(y0, h.y());
      x1 = std::max(x1, h.x());
      y1 = std::max(y1, h.y());
    }
    const int radius = static_cast<int>(std::ceil(3.0 * sigma_cells)) + 1;
    const cv::Rect roi_unclipped(
        static_cast<int>(std::floor((c.x() + x0 + 0.5) / cell)) - radius,
        static_cast<int>(std::floor((c.y() + y0 + 0.5) / cell)) - radius,
        static_cast<int>(std::ceil((x1 - x0) / cell)) + 2 * radius + 1,
        static_cast<int>(std::ceil((y1 - y0) / cell)) + 2 * radius + 1);
    const cv::Rect roi = roi_unclipped & cv::Rect(0, 0, grid.width, grid.height);
    if (roi.area() == 0) continue;
    // Splat over the unclipped box so that hypotheses just outside the image still spread in.
    splat_.create(roi_unclipped.size(), CV_32F);
    splat_.setTo(0.0f);
    for (const Eigen::Vector2f& h : t.hypotheses_px) {
      const int gx = static_cast<int>(std::floor((c.x() + h.x() + 0.5) / cell)) - roi_unclipped.x;
      const int gy = static_cast<int>(std::floor((c.y() + h.y() + 0.5) / cell)) - roi_unclipped.y;
      if (gx >= 0 && gy >= 0 && gx < splat_.cols && gy < splat_.rows) splat_.at<float>(gy, gx) += 1.0f;
    }
    const int k = 2 * static_cast<int>(std::ceil(3.0 * sigma_cells)) + 1;
    cv::GaussianBlur(splat_, splat_, cv::Size(k, k), sigma_cells, sigma_cells, cv::BORDER_CONSTANT);
    double peak = 0.0;
    cv::minMaxLoc(splat_, nullptr, &peak);
    if (peak <= 0.0) continue;
    // Normalised by the hypotheses: densities of tracks of any size compare.
    const float scale = 1.0f / static_cast<float>(t.hypotheses_px.size());
    const auto threshold = static_cast<float>(options_.support_fraction * peak);
    for (int y = roi.y; y < roi.y + roi.height; ++y) {
      const float* s = splat_.ptr<float>(y - roi_unclipped.y) - roi_unclipped.x;
      float* best = best_density_.ptr<float>(y);
      std::int16_t* own = owner_.ptr<std::int16_t>(y);
      for (int x = roi.x; x < roi.x + roi.width; ++x) {
        if (s[x] < threshold) continue;
        const float d = s[x] * scale;
        if (d > best[x]) {
          best[x] = d;
          own[x] = static_cast<std::int16_t>(ti);
        }
      }
    }
  }
}

void BlobTracker::UpdateTrack(BlobTrack* t, double time_s) {
  // Merged with another track, the pixels it got are its propagated shape cut out of a shared
  // blob: they say where it is, not what shape it has. Resampling them would grow the shape by
  // the density's fringe every frame until it swallowed its partner, so the shape is carried
  // unchanged through the merge and renewed once the track is alone again.
  Eigen::Matrix2d cov;
  PixelMoments(t->pixels, &t->mean_px, &cov);
  Eigen::Vector2d measured = t->mean_px;
  if (t->shares_blob) {
    // Its visible part is where its density won: the centroid of the hypotheses that landed
    // there is where that part should be if the prediction were right, so the pixels'
    // centroid minus it is the prediction's error, free of the occluder's bias.
    const int cell = options_.cell_px;
    const auto index = static_cast<std::int16_t>(t - tracks_.data());
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (const Eigen::Vector2f& h : t->hypotheses_px) {
      const Eigen::Vector2d p = t->Centre() + h.cast<double>();
      const int gx = static_cast<int>(std::floor((p.x() + 0.5) / cell));
      const int gy = static_cast<int>(std::floor((p.y() + 0.5) / cell));
      if (gx < 0 || gy < 0 || gx >= owner_.cols || gy >= owner_.rows || owner_.at<std::int16_t>(gy, gx) != index) continue;
      sum += p;
      ++n;
    }
    if (n > 0) measured = t->Centre() + (t->mean_px - sum / n);
  } else {
    t->shape_cov_px2 = cov;
  }
  // Kalman update with the centroid of the track's pixels.
  const double r = options_.measurement_sigma_px * options_.measurement_sigma_px;
  const Eigen::Matrix2d S = t->covariance.topLeftCorner<2, 2>() + r * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 4, 2> K = t->covariance.leftCols<2>() * S.inverse();
  t->state += K * (measured - t->state.head<2>());
  t->covariance = (Eigen::Matrix4d::Identity() - K * Eigen::Matrix<double, 2, 4>::Identity()) * t->covariance;
  if (!t->shares_blob) Resample(options_.hypotheses_per_track, t);
  ++t->frames_seen;
  t->last_seen_s = time_s;
}

void BlobTracker::MergeTogether(double time_s, const std::function<bool(const BlobTrack&, const BlobTrack&)>& keep_apart) {
  std::vector<bool> absorbed(tracks_.size(), false);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    BlobTrack& t = tracks_[i];
    if (!t.Seen() || !t.shares_blob || absorbed[i]) {
      t.merge_partner_id = 0;
      continue;
    }
    // The partner: the biggest other track seen on the same main blob.
    int partner = -1;
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
      if (j == i || absorbed[j] || !tracks_[j].Seen() || tracks_[j].blob != t.blob) continue;
      if (partner < 0 || tracks_[j].pixels.size() > tracks_[static_cast<std::size_t>(partner)].pixels.size()) {
        partner = static_cast<int>(j);
      }
    }
    if (partner < 0) {
      t.merge_partner_id = 0;
      continue;
    }
    BlobTrack& p = tracks_[static_cast<std::size_t>(partner)];
    const bool together = (t.Velocity() - p.Velocity()).norm() < options_.merge_max_relative_speed * Diameter(t);
    if (!together || t.merge_partner_id != p.id) {
      t.merge_partner_id = together ? p.id : 0;
      t.merge_since_s = time_s;
      continue;
    }
    if (time_s - t.merge_since_s < options_.merge_after_s) continue;
    if (keep_apart && keep_apart(t, p)) continue;
    // The older track (the smaller id) absorbs the younger.
    BlobTrack& keep = t.id < p.id ? t : p;
    BlobTrack& gone = t.id < p.id ? p : t;
    keep.pixels.insert(keep.pixels.end(), gone.pixels.begin(), gone.pixels.end());
    PixelMoments(keep.pixels, &keep.mean_px, &keep.shape_cov_px2);
    keep.state.head<2>() = keep.mean_px;
    Resample(options_.hypotheses_per_track, &keep);
    keep.merge_partner_id = 0;
    gone.pixels.clear();
    absorbed[static_cast<std::size_t>(&gone - tracks_.data())] = true;
  }
  std::size_t k = 0;
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(), [&](const BlobTrack&) { return absorbed[k++]; }),
                tracks_.end());
}

BlobTrack BlobTracker::NewTrack(const std::vector<cv::Point>& pixels, int blob, double time_s) {
  BlobTrack t;
  t.id = next_id_++;
  t.blob = blob;
  t.pixels = pixels;
  PixelMoments(t.pixels, &t.mean_px, &t.shape_cov_px2);
  t.state << t.mean_px, 0.0, 0.0;
  const double r = options_.measurement_sigma_px * options_.measurement_sigma_px;
  const double v = options_.initial_speed_sigma_px_s * options_.initial_speed_sigma_px_s;
  t.covariance = Eigen::Vector4d(r, r, v, v).asDiagonal();
  Resample(options_.hypotheses_per_track, &t);
  t.frames_seen = 1;
  t.last_seen_s = time_s;
  return t;
}

void BlobTracker::Track(double time_s, const SkinBlobs& blobs) {
  Predict(started_ ? time_s - last_time_s_ : 0.0);
  started_ = true;
  last_time_s_ = time_s;
  BuildSupport(blobs);

  const int cell = options_.cell_px;
  const std::size_t num_tracks = tracks_.size();
  const std::size_t num_blobs = blobs.blobs.size();
  // Owner of every blob pixel, then each track keeps the blob where it owns most.
  std::vector<int> owner(blobs.pixels.size(), -1);
  std::vector<int> owned(num_tracks * num_blobs, 0);
  for (std::size_t b = 0; b < num_blobs; ++b) {
    const SkinBlobs::Blob& blob = blobs.blobs[b];
    for (int i = blob.first; i < blob.first + blob.area_px; ++i) {
      const cv::Point& p = blobs.pixels[static_cast<std::size_t>(i)];
      const int o = owner_.at<std::int16_t>(p.y / cell, p.x / cell);
      owner[static_cast<std::size_t>(i)] = o;
      if (o >= 0) ++owned[static_cast<std::size_t>(o) * num_blobs + b];
    }
  }
  // Every track keeps each blob it owns pixels of: a hand whose skin breaks into two
  // components for a frame stays one track. Its main blob is the one it owns most of.
  for (std::size_t t = 0; t < num_tracks; ++t) {
    int best = 0;
    tracks_[t].blob = -1;
    for (std::size_t b = 0; b < num_blobs; ++b) {
      if (owned[t * num_blobs + b] > best) {
        best = owned[t * num_blobs + b];
        tracks_[t].blob = static_cast<int>(b);
      }
    }
    tracks_[t].pixels.clear();
    tracks_[t].shares_blob = false;
  }
  std::vector<BlobTrack> started;
  std::vector<int> owners;
  std::vector<cv::Point> unowned;
  std::vector<Eigen::Matrix2d> inv_shape;
  for (std::size_t b = 0; b < num_blobs; ++b) {
    const SkinBlobs::Blob& blob = blobs.blobs[b];
    // The blob's owners: the tracks whose main blob it is, and those that own most of it (a
    // piece of their object broken off). A track's fringe reaching into a neighbour's blob
    // does not make it an owner there.
    owners.clear();
    for (std::size_t t = 0; t < num_tracks; ++t) {
      const int n = owned[t * num_blobs + b];
      if (n > 0 && (tracks_[t].blob == static_cast<int>(b) || 2 * n > blob.area_px)) owners.push_back(static_cast<int>(t));
    }
    if (owners.empty()) {
      // Before it starts a track: a track no blob supports this frame (it moved faster than
      // its prediction, or reappears from behind something) whose predicted ellipse, widened
      // by its uncertainty, holds the blob's centre takes it whole.
      // And a blob inside a track's own ellipse is a piece of that object that came loose
      // (a cheek apart from the chin for a frame, a collar's edge), not a new object.
      int nearest = -1;
      double nearest_m = std::numeric_limits<double>::infinity();
      for (std::size_t t = 0; t < num_tracks; ++t) {
        const BlobTrack& tr = tracks_[t];
        const bool unsupported = tr.pixels.empty() && tr.blob < 0;
        const double gate_sigma = unsupported ? options_.reacquire_gate_sigma : options_.attach_gate_sigma;
        const Eigen::Matrix2d gate = tr.shape_cov_px2 + tr.covariance.topLeftCorner<2, 2>();
        const Eigen::Vector2d d = blob.centroid_px - tr.Centre();
        const double m = d.dot(gate.inverse() * d);
        if (m < gate_sigma * gate_sigma && m < nearest_m) {
          nearest_m = m;
          nearest = static_cast<int>(t);
        }
      }
      if (nearest >= 0) {
        BlobTrack& tr = tracks_[static_cast<std::size_t>(nearest)];
        tr.pixels.insert(tr.pixels.end(), blobs.pixels.begin() + blob.first, blobs.pixels.begin() + blob.first + blob.area_px);
        if (tr.blob < 0) tr.blob = static_cast<int>(b);
        continue;
      }
      unowned.assign(blobs.pixels.begin() + blob.first, blobs.pixels.begin() + blob.first + blob.area_px);
      if (blob.area_px >= options_.min_new_track_px) started.push_back(NewTrack(unowned, static_cast<int>(b), time_s));
      continue;
    }
    if (owners.size() > 1) {
      for (int t : owners) tracks_[static_cast<std::size_t>(t)].shares_blob = true;
    }
    // Inverse shape covariances (inflated by the position uncertainty) for the nearest-track
    // rule of the pixels no track's support reaches.
    inv_shape.clear();
    for (int t : owners) {
      const BlobTrack& tr = tracks_[static_cast<std::size_t>(t)];
      inv_shape.push_back((tr.shape_cov_px2 + tr.covariance.topLeftCorner<2, 2>()).inverse());
    }
    for (int i = blob.first; i < blob.first + blob.area_px; ++i) {
      const cv::Point& p = blobs.pixels[static_cast<std::size_t>(i)];
      int o = owner[static_cast<std::size_t>(i)];
      if (o >= 0 && std::find(owners.begin(), owners.end(), o) == owners.end()) o = -1;
      if (o < 0) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < owners.size(); ++k) {
          const BlobTrack& tr = tracks_[static_cast<std::size_t>(owners[k])];
          const Eigen::Vector2d d = Eigen::Vector2d(p.x, p.y) - tr.Centre();
          const double m = d.dot(inv_shape[k] * d);
          if (m < best) {
            best = m;
            o = owners[k];
          }
        }
      }
      tracks_[static_cast<std::size_t>(o)].pixels.push_back(p);
    }
  }
  for (BlobTrack& t : tracks_) {
    if (static_cast<int>(t.pixels.size()) >= options_.min_support_px) {
      UpdateTrack(&t, time_s);
    } else {
      t.pixels.clear();
      t.blob = -1;
      t.shares_blob = false;
    }
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const BlobTrack& t) { return time_s - t.last_seen_s > options_.max_coast_s; }),
                tracks_.end());
  for (BlobTrack& t : started) tracks_.push_back(std::move(t));
}

}  // namespace posebench::skin_tracker

namespace posebench::skin_tracker {

std::vector<common::OptionField> BlobDetectionOptions::Fields() {
  return {
      {"high_threshold", "probability", "hysteresis: a blob's seed pixels", &high_threshold},
      {"low_threshold", "probability", "hysteresis: the pixels a blob grows over", &low_threshold},
      {"min_blob_area_px", "px", "smallest blob", &min_blob_area_px},
      {"close_radius_px", "px", "radius of the closing that joins broken blobs (0: none)", &close_radius_px},
      {"open_radius_px", "px", "radius of the opening that removes thin lines before the closing (0: none)", &open_radius_px},
  };
}

std::vector<common::OptionField> BlobTrackerOptions::Fields() {
  return {
      {"hypotheses_per_track", "", "pixel hypotheses a track carries", &hypotheses_per_track},
      {"cell_px", "px", "cell of the association's density grid", &cell_px},
      {"kernel_sigma_px", "px", "density kernel width without motion uncertainty", &kernel_sigma_px},
      {"max_kernel_sigma_px", "px", "widest density kernel, however uncertain the track", &max_kernel_sigma_px},
      {"support_fraction", "fraction of peak", "lowest density that supports a track", &support_fraction},
      {"acceleration_sigma_px_s2", "px/s^2", "Kalman process noise (acceleration)", &acceleration_sigma_px_s2},
      {"measurement_sigma_px", "px", "Kalman measurement noise of a blob centroid", &measurement_sigma_px},
      {"initial_speed_sigma_px_s", "px/s", "speed uncertainty of a new track", &initial_speed_sigma_px_s},
      {"min_new_track_px", "px", "fewest pixels that start a track", &min_new_track_px},
      {"min_support_px", "px", "fewest pixels for a track to count as seen", &min_support_px},
      {"max_coast_s", "s", "how long a track without pixels is kept", &max_coast_s},
      {"reacquire_gate_sigma", "sigma", "an unsupported track takes a blob whose centre is this close", &reacquire_gate_sigma},
      {"attach_gate_sigma", "sigma", "a track takes a loose blob whose centre is this deep in its ellipse", &attach_gate_sigma},
      {"merge_after_s", "s", "tracks sharing a blob and moving together this long become one", &merge_after_s},
      {"merge_max_relative_speed", "diameters/s", "\"moving together\": relative speed below this", &merge_max_relative_speed},
  };
}

}  // namespace posebench::skin_tracker
