#include "bench/metrics/blobs.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace posebench::bench::metrics {

std::vector<BlobMatch> MatchBlobs(const std::vector<TrueBlob>& truth,
                                  const std::vector<EstimatedBlob>& estimated,
                                  const std::map<int, int>* last_track_of_true_id) {
  struct Candidate {
    double distance_sq;
    int t, e;
  };
  std::vector<Candidate> candidates;
  for (int t = 0; t < static_cast<int>(truth.size()); ++t) {
    const TrueBlob& tb = truth[t];
    const Eigen::Vector2d box_centre = 0.5 * (tb.box_min_px + tb.box_max_px);
    for (int e = 0; e < static_cast<int>(estimated.size()); ++e) {
      if (estimated[e].camera != tb.camera) continue;
      const Eigen::Vector2d& c = estimated[e].centre_px;
      const bool inside = c.x() >= tb.box_min_px.x() && c.x() <= tb.box_max_px.x() &&
                          c.y() >= tb.box_min_px.y() && c.y() <= tb.box_max_px.y();
      if (inside) candidates.push_back({(c - box_centre).squaredNorm(), t, e});
    }
  }
  std::vector<bool> t_used(truth.size(), false), e_used(estimated.size(), false);
  std::vector<BlobMatch> matches;
  if (last_track_of_true_id != nullptr && !last_track_of_true_id->empty()) {
    // Kept correspondences first, in true-blob order (candidates are in it still).
    for (const Candidate& c : candidates) {
      if (t_used[c.t] || e_used[c.e]) continue;
      const auto it = last_track_of_true_id->find(truth[c.t].id);
      if (it == last_track_of_true_id->end() || it->second != estimated[c.e].track_id) continue;
      t_used[c.t] = true;
      e_used[c.e] = true;
      matches.push_back({c.t, c.e});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.distance_sq, a.t, a.e) < std::tie(b.distance_sq, b.t, b.e);
  });
  for (const Candidate& c : candidates) {
    if (t_used[c.t] || e_used[c.e]) continue;
    t_used[c.t] = true;
    e_used[c.e] = true;
    matches.push_back({c.t, c.e});
  }
  return matches;
}

std::vector<BlobMatch> SequenceBlobMatcher::Next(const std::vector<TrueBlob>& truth,
                                                  const std::vector<EstimatedBlob>& estimated) {
  std::vector<BlobMatch> matches = MatchBlobs(truth, estimated, &last_track_of_true_id_);
  for (const BlobMatch& m : matches) {
    const int true_id = truth[m.truth_index].id;
    const int track_id = estimated[m.estimate_index].track_id;
    const auto it = last_track_of_true_id_.find(true_id);
    if (it != last_track_of_true_id_.end() && it->second != track_id) ++identity_switches_;
    last_track_of_true_id_[true_id] = track_id;
  }
  return matches;
}

BlobTrackingSummary BlobTracking(
    const std::vector<std::optional<std::vector<EstimatedBlob>>>& estimated,
    const std::vector<std::vector<TrueBlob>>& truth) {
  POSEBENCH_METRICS_CHECK(estimated.size() == truth.size());
  BlobTrackingSummary s;
  s.frames_total = static_cast<int>(truth.size());
  SequenceBlobMatcher matcher;
  for (std::size_t f = 0; f < truth.size(); ++f) {
    const std::vector<TrueBlob>& tf = truth[f];
    for (std::size_t i = 0; i < tf.size(); ++i) {
      for (std::size_t j = i + 1; j < tf.size(); ++j) POSEBENCH_METRICS_CHECK(tf[i].id != tf[j].id);
      ++s.true_blobs_per_class[static_cast<int>(tf[i].blob_class)];
    }
    s.true_blobs += static_cast<int>(tf.size());
    s.matched_per_frame.push_back(0);
    if (!estimated[f]) continue;
    ++s.frames_with_estimate;
    const std::vector<EstimatedBlob>& ef = *estimated[f];
    s.estimated_blobs += static_cast<int>(ef.size());
    const std::vector<BlobMatch> matches = matcher.Next(tf, ef);
    s.matched_per_frame.back() = static_cast<int>(matches.size());
    for (const BlobMatch& m : matches) {
      const TrueBlob& tb = tf[m.truth_index];
      const EstimatedBlob& eb = ef[m.estimate_index];
      const int tc = static_cast<int>(tb.blob_class);
      const int ec = static_cast<int>(eb.blob_class);
      ++s.matched;
      ++s.matched_per_class[tc];
      ++s.confusion[tc][ec];
      s.correctly_classified += tc == ec ? 1 : 0;
    }
  }
  s.identity_switches = matcher.identity_switches();
  s.missed = s.true_blobs - s.matched;
  s.false_positives = s.estimated_blobs - s.matched;
  s.detection_rate_percent = Percent(s.matched, s.true_blobs);
  s.precision_percent = Percent(s.matched, s.estimated_blobs);
  s.classification_accuracy_percent = Percent(s.correctly_classified, s.matched);
  for (int c = 0; c < kNumBlobClasses; ++c) {
    s.detection_rate_per_class_percent[c] = Percent(s.matched_per_class[c], s.true_blobs_per_class[c]);
  }
  return s;
}

ObjectTrackingSummary ObjectTracking(
    const std::vector<std::optional<std::vector<EstimatedBlob>>>& estimated,
    const std::vector<std::vector<TrueBlob>>& truth) {
  POSEBENCH_METRICS_CHECK(estimated.size() == truth.size());
  ObjectTrackingSummary s;
  std::map<int, ObjectTrackingSummary::PerObject> per_object;  // ordered: ids ascending
  SequenceBlobMatcher matcher;
  for (std::size_t f = 0; f < truth.size(); ++f) {
    const std::vector<TrueBlob>& tf = truth[f];
    for (std::size_t i = 0; i < tf.size(); ++i) {
      for (std::size_t j = i + 1; j < tf.size(); ++j) POSEBENCH_METRICS_CHECK(tf[i].id != tf[j].id);
      ObjectTrackingSummary::PerObject& o = per_object[tf[i].object_id];
      o.object_id = tf[i].object_id;
      ++o.views;
    }
    s.true_views += static_cast<int>(tf.size());
    if (!estimated[f]) continue;
    const std::vector<EstimatedBlob>& ef = *estimated[f];
    s.estimated_blobs += static_cast<int>(ef.size());
    for (const BlobMatch& m : matcher.Next(tf, ef)) {
      ++s.matched;
      ++per_object[tf[m.truth_index].object_id].matched;
    }
  }
  s.identity_switches = matcher.identity_switches();
  s.detection_rate_percent = Percent(s.matched, s.true_views);
  s.precision_percent = Percent(s.matched, s.estimated_blobs);
  for (auto& [id, o] : per_object) {
    o.detection_rate_percent = Percent(o.matched, o.views);
    // Ties keep the lower id.
    if (s.worst_object_id == 0 || o.detection_rate_percent < s.worst_detection_rate_percent) {
      s.worst_detection_rate_percent = o.detection_rate_percent;
      s.worst_object_id = id;
    }
    s.per_object.push_back(o);
  }
  return s;
}

}  // namespace posebench::bench::metrics
