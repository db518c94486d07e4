#include "algorithms/skin_tracker/skin_tracker.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

namespace posebench::skin_tracker {
namespace {

// A face must have been seen this many frames before its pixels teach the skin model: a new
// track's first beliefs rest on too little.
constexpr int kMinFramesForEvidence = 5;

}  // namespace

bool Options::IsValid(std::string* error) const {
  auto nested = [&](bool ok, const char* prefix) {
    if (!ok && error) *error = prefix + *error;
    return ok;
  };
  if (!nested(background.IsValid(error), "background.") || !nested(colour.IsValid(error), "colour.") ||
      !nested(detection.IsValid(error), "detection.") || !nested(tracking.IsValid(error), "tracking.") ||
      !nested(classifier.IsValid(error), "classifier.") || !nested(objects.IsValid(error), "objects.") ||
      !nested(object_detection.IsValid(error), "object_detection.") ||
      !nested(object_tracking.IsValid(error), "object_tracking.")) {
    return false;
  }
  if (!(confident_face_belief > 0.0 && confident_face_belief <= 1.0)) {
    if (error) *error = "confident_face_belief must be in (0, 1]";
    return false;
  }
  if (!(skin_first_probability > 0.0 && skin_first_probability <= 1.0)) {
    if (error) *error = "skin_first_probability must be in (0, 1]";
    return false;
  }
  if (min_frames_reported < 1) {
    if (error) *error = "min_frames_reported must be >= 1";
    return false;
  }
  if (!(forearm_elongation >= 1.0)) {
    if (error) *error = "forearm_elongation must be >= 1";
    return false;
  }
  return true;
}

std::vector<common::OptionField> Options::Fields() {
  std::vector<common::OptionField> fields = {
      {"confident_face_belief", "probability", "face belief at which a face teaches the skin model", &confident_face_belief},
      {"min_frames_reported", "frames", "frames a track is seen before it is reported", &min_frames_reported},
      {"forearm_elongation", "axis ratio", "hand blobs longer than this report their far end", &forearm_elongation},
      {"track_objects", "", "track the bar's colour-class objects (bottles) beside the skin", &track_objects},
      {"skin_first_probability", "probability", "P(skin) at which a pixel stays skin before the object classes compete", &skin_first_probability},
  };
  common::AppendOptionFields("background.", background.Fields(), &fields);
  common::AppendOptionFields("colour.", colour.Fields(), &fields);
  common::AppendOptionFields("detection.", detection.Fields(), &fields);
  common::AppendOptionFields("tracking.", tracking.Fields(), &fields);
  common::AppendOptionFields("classifier.", classifier.Fields(), &fields);
  common::AppendOptionFields("objects.", objects.Fields(), &fields);
  common::AppendOptionFields("object_detection.", object_detection.Fields(), &fields);
  common::AppendOptionFields("object_tracking.", object_tracking.Fields(), &fields);
  return fields;
}

Eigen::Vector2d ChestBelow(const BlobTrack& face) {
  return face.mean_px + Eigen::Vector2d(0.0, kChestBelowFaceDiameters * Diameter(face));
}

Eigen::Vector2d HandCentre(const BlobTrack& track, const Eigen::Vector2d* chest_px) {
  if (track.pixels.empty()) return track.Centre();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(track.shape_cov_px2);
  Eigen::Vector2d axis = eig.eigenvectors().col(1);
  const double sigma = std::sqrt(std::max(eig.eigenvalues()(1), 0.0));
  const bool towards_plus = chest_px ? (track.mean_px - *chest_px).dot(axis) >= 0.0 : axis.y() >= 0.0;
  if (!towards_plus) axis = -axis;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (const cv::Point& p : track.pixels) {
    const Eigen::Vector2d d(p.x - track.mean_px.x(), p.y - track.mean_px.y());
    if (d.dot(axis) > sigma) {
      sum += Eigen::Vector2d(p.x, p.y);
      ++n;
    }
  }
  return n > 0 ? Eigen::Vector2d(sum / n) : track.mean_px;
}

SkinTracker::SkinTracker(const Options& options)
    : options_(options),
      background_(options.background),
      colour_(options.colour),
      tracker_(options.tracking),
      classifier_(options.classifier),
      object_colours_(options.objects) {
  if (options_.track_objects) {
    for (int k = 0; k < object_colours_.NumObjectClasses(); ++k) {
      object_trackers_.emplace_back(options_.object_tracking, (k + 1) * kObjectTrackIdStride);
    }
  }
}

void SkinTracker::Reset(const std::vector<cv::Mat>& empty_frames) {
  background_.Learn(empty_frames);
  colour_.Reset();
  tracker_.Reset();
  classifier_.Reset();
  for (BlobTracker& t : object_trackers_) t.Reset();
}

const SkinFrame& SkinTracker::Process(double time_s, const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  background_.Apply(bgr, &foreground_);
  probability_.create(bgr.size(), CV_8U);
  bins_.create(bgr.size(), CV_16S);
  // P(skin | c) as 8-bit, per colour cell.
  std::array<std::uint8_t, kNumColourBins> lut{};
  for (int i = 0; i < kNumColourBins; ++i) {
    lut[static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>(std::lround(std::clamp(colour_.Probability(i), 0.0f, 1.0f) * 255.0f));
  }
  const int min_sum = TrainedMinSum();
  const int low = static_cast<int>(std::ceil(options_.detection.low_threshold * 255.0 - 1e-9));
  frame_ = SkinFrame{};
  for (int y = 0; y < bgr.rows; ++y) {
    const auto* in = bgr.ptr<cv::Vec3b>(y);
    const auto* fg = foreground_.ptr<std::uint8_t>(y);
    auto* p = probability_.ptr<std::uint8_t>(y);
    auto* bin = bins_.ptr<std::int16_t>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      p[x] = 0;
      bin[x] = -1;
      if (fg[x] == 0) continue;
      ++frame_.foreground_px;
      const int b = ColourBin(in[x][0], in[x][1], in[x][2], min_sum);
      if (b < 0) continue;
      bin[x] = static_cast<std::int16_t>(b);
      p[x] = lut[static_cast<std::size_t>(b)];
      if (p[x] >= low) ++frame_.skin_px;
    }
  }
  if (!object_trackers_.empty()) {
    // Eq. (1)-(2) with skin competing, and skin first: a pixel probably skin (P(skin) at
    // least skin_first_probability) stays skin, so that no object class eats into a face
    // (dark skin and amber glass share colours, and a face with holes loses its head pose);
    // of the rest, objects take what is more probably theirs than other foreground, and
    // leave the skin image.
    const int skin_first = static_cast<int>(std::ceil(options_.skin_first_probability * 255.0 - 1e-9));
    cv::threshold(probability_, skin_first_, skin_first - 1, 255, cv::THRESH_BINARY);
    object_colours_.ClassPosteriors(bgr, foreground_, &object_posteriors_, skin_first_);
    ClearObjectPixels(object_posteriors_.labels, &probability_);
  }
  DetectBlobs(probability_, options_.detection, &blobs_);
  tracker_.Track(time_s, blobs_);
  classifier_.Update(tracker_.tracks(), foreground_);
  // Pieces of one object merge; a face and the hand in front of it, or two faces, do not.
  tracker_.MergeTogether(time_s, [&](const BlobTrack& a, const BlobTrack& b) {
    const Belief ba = classifier_.BeliefOf(a.id), bb = classifier_.BeliefOf(b.id);
    const double confident = options_.confident_face_belief;
    const auto max_of = [](const Belief& x) { return *std::max_element(x.begin(), x.end()); };
    const bool a_face = classifier_.ClassOf(a.id) == common::BlobClass::kFace;
    const bool b_face = classifier_.ClassOf(b.id) == common::BlobClass::kFace;
    return max_of(ba) >= confident && max_of(bb) >= confident && (a_face || b_face);
  });

  // Online evidence (section II-D), "from tracks classified as facial tracks with high
  // confidence": around each such face (its box, widened by half on every side) the face's
  // pixels are skin and the rest of the foreground (hair, collar, the wall behind a shadow)
  // is not; blobs of confident hands are skin but not a face and are left out. Sampling
  // around the faces only keeps other people, whose faces are not yet confident, and far
  // clothes out of a sample they do not belong to.
  const std::vector<BlobTrack>& tracks = tracker_.tracks();
  foreground_counts_.fill(0.0f);
  face_counts_.fill(0.0f);
  std::vector<char> hand_blob(blobs_.blobs.size(), 0);
  std::vector<const BlobTrack*> faces;
  for (const BlobTrack& t : tracks) {
    if (!t.Seen() || t.frames_seen < kMinFramesForEvidence || t.blob < 0) continue;
    const double face = classifier_.BeliefOf(t.id)[static_cast<int>(common::BlobClass::kFace)];
    if (face >= options_.confident_face_belief) faces.push_back(&t);
    if (1.0 - face >= options_.confident_face_belief) hand_blob[static_cast<std::size_t>(t.blob)] = 1;
  }
  for (const BlobTrack* face : faces) {
    const cv::Rect box = blobs_.blobs[static_cast<std::size_t>(face->blob)].box;
    const cv::Rect window =
        cv::Rect(box.x - box.width / 2, box.y - box.height / 2, 2 * box.width, 2 * box.height) &
        cv::Rect(0, 0, bgr.cols, bgr.rows);
    for (int y = window.y; y < window.y + window.height; ++y) {
      const auto* bin = bins_.ptr<std::int16_t>(y);
      const auto* label = blobs_.labels.ptr<int>(y);
      for (int x = window.x; x < window.x + window.width; ++x) {
        if (bin[x] < 0) continue;  // background, or too dark to have a colour
        const int blob = label[x] - 1;
        if (blob >= 0 && blob != face->blob && hand_blob[static_cast<std::size_t>(blob)]) continue;
        foreground_counts_[static_cast<std::size_t>(bin[x])] += 1.0f;
        if (blob == face->blob) face_counts_[static_cast<std::size_t>(bin[x])] += 1.0f;
      }
    }
  }
  colour_.Update(foreground_counts_, face_counts_);

  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const BlobTrack& t = tracks[i];
    if (!t.Seen() || t.frames_seen < options_.min_frames_reported) continue;
    ClassifiedBlob b;
    b.track_id = t.id;
    b.belief = classifier_.BeliefOf(t.id);
    b.blob_class = classifier_.ClassOf(t.id);
    b.mean_px = t.mean_px;
    b.shape_cov_px2 = t.shape_cov_px2;
    b.merged = t.shares_blob;
    b.area_px = static_cast<int>(t.pixels.size());
    b.centre_px = t.Centre();
    if (b.blob_class != common::BlobClass::kFace) {
      const int face = classifier_.FaceOf(tracks, i);
      Eigen::Vector2d chest;
      const Eigen::Vector2d* chest_px = nullptr;
      if (face >= 0) {
        b.face_track_id = tracks[static_cast<std::size_t>(face)].id;
        chest = ChestBelow(tracks[static_cast<std::size_t>(face)]);
        chest_px = &chest;
      }
      if (Elongation(t) > options_.forearm_elongation) b.centre_px = HandCentre(t, chest_px);
    }
    frame_.blobs.push_back(b);
  }
  for (std::size_t k = 0; k < object_trackers_.size(); ++k) {
    object_posteriors_.posterior[k].convertTo(object_probability_, CV_8U, 255.0);
    DetectBlobs(object_probability_, options_.object_detection, &object_blobs_);
    BlobTracker& objects = object_trackers_[k];
    objects.Track(time_s, object_blobs_);
    objects.MergeTogether(time_s);  // a bottle broken by a hand around it is one bottle
    for (const BlobTrack& t : objects.tracks()) {
      if (!t.Seen() || t.frames_seen < options_.min_frames_reported) continue;
      ClassifiedBlob& b = frame_.blobs.emplace_back();
      b.track_id = t.id;
      b.blob_class = common::BlobClass::kObject;
      b.colour_class = static_cast<int>(k);
      b.mean_px = t.mean_px;
      b.shape_cov_px2 = t.shape_cov_px2;
      b.merged = t.shares_blob;
      b.area_px = static_cast<int>(t.pixels.size());
      b.centre_px = t.Centre();
    }
  }
  return frame_;
}

SkinTrackerEstimator::SkinTrackerEstimator(const Options& options) : DescribedEstimator(options) {}

std::vector<std::vector<cv::Mat>> EmptyColourFrames(const common::Background& background) {
  std::vector<std::vector<cv::Mat>> out;
  for (const std::vector<common::CameraObservation>& frames : background.cameras) {
    std::vector<cv::Mat>& images = out.emplace_back();
    for (const common::CameraObservation& f : frames) {
      if (!f.bgr.empty() && f.bgr.type() == CV_8UC3) images.push_back(f.bgr);
    }
  }
  return out;
}

void SkinTrackerEstimator::Reset(const common::Background& background) {
  trackers_.clear();
  empty_frames_ = EmptyColourFrames(background);
}

common::Estimate SkinTrackerEstimator::Process(const common::Observation& observation) {
  common::Estimate estimate;
  if (trackers_.size() != observation.cameras.size()) {
    trackers_.clear();
    for (std::size_t k = 0; k < observation.cameras.size(); ++k) {
      trackers_.emplace_back(options_);
      trackers_.back().Reset(k < empty_frames_.size() ? empty_frames_[k] : std::vector<cv::Mat>{});
    }
  }
  int colour_cameras = 0, foreground_px = 0, skin_px = 0;
  for (std::size_t k = 0; k < observation.cameras.size(); ++k) {
    const common::CameraObservation& camera = observation.cameras[k];
    if (camera.bgr.empty()) continue;
    if (camera.bgr.type() != CV_8UC3) {
      estimate.Fail(common::Failure::kBadInput, "camera '" + camera.name + "': colour image is not CV_8UC3");
      return estimate;
    }
    ++colour_cameras;
    const SkinFrame& frame = trackers_[k].Process(observation.time_s, camera.bgr);
    foreground_px += frame.foreground_px;
    skin_px += frame.skin_px;
    const int camera_index = static_cast<int>(k);
    for (const ClassifiedBlob& b : frame.blobs) {
      common::TrackedBlob& out = estimate.blobs.emplace_back();
      out.track_id = b.track_id;
      out.camera_index = camera_index;
      out.centre_px = b.centre_px;
      out.blob_class = b.blob_class;
      out.colour_class = b.colour_class;
      if (b.blob_class == common::BlobClass::kFace) {
        estimate.AddPerson(camera_index, b.track_id).head_px = b.centre_px;
      }
    }
  }
  if (colour_cameras == 0) {
    estimate.Fail(common::Failure::kMissingInput, "no camera gives a colour image");
  } else if (estimate.blobs.empty()) {
    estimate.Fail(common::Failure::kNoPersonFound,
                  "no skin blob: " + std::to_string(foreground_px) + " foreground pixels, " +
                      std::to_string(skin_px) + " of them skin-coloured");
  } else {
    estimate.valid = true;
  }
  return estimate;
}

}  // namespace posebench::skin_tracker
