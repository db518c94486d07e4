#include "algorithms/face_pose_lsm/face_pose_lsm.h"

#include "algorithms/common/rotation.h"

namespace posebench::face_pose_lsm {

FacePoseLsmEstimator::FacePoseLsmEstimator(const Options& options) : DescribedEstimator(options) {}

void FacePoseLsmEstimator::Reset(const common::Background& background) {
  cameras_.clear();
  empty_frames_ = skin_tracker::EmptyColourFrames(background);
}

common::Estimate FacePoseLsmEstimator::Process(const common::Observation& observation) {
  common::Estimate estimate;
  if (cameras_.size() != observation.cameras.size()) {
    cameras_.clear();
    cameras_.reserve(observation.cameras.size());
    for (std::size_t k = 0; k < observation.cameras.size(); ++k) {
      cameras_.emplace_back(options_);
      cameras_.back().skin.Reset(k < empty_frames_.size() ? empty_frames_[k] : std::vector<cv::Mat>{});
    }
  }
  int colour_cameras = 0, skin_blobs = 0;
  const FaceResult* first_failure = nullptr;
  std::vector<FaceObservation> found;
  for (std::size_t k = 0; k < observation.cameras.size(); ++k) {
    const common::CameraObservation& camera = observation.cameras[k];
    if (camera.bgr.empty()) continue;
    if (camera.bgr.type() != CV_8UC3) {
      estimate.Fail(common::Failure::kBadInput, "camera '" + camera.name + "': colour image is not CV_8UC3");
      return estimate;
    }
    ++colour_cameras;
    CameraState& state = cameras_[k];
    const skin_tracker::SkinFrame& frame = state.skin.Process(observation.time_s, camera.bgr);
    found.clear();
    for (const skin_tracker::ClassifiedBlob& b : frame.blobs) {
      if (b.blob_class == common::BlobClass::kObject) continue;  // bottles have no face
      ++skin_blobs;
      found.push_back({b.track_id, b.mean_px, b.shape_cov_px2, b.blob_class == common::BlobClass::kFace});
    }
    const std::vector<FaceResult>& results =
        state.faces.Update(observation.time_s, camera.bgr, state.skin.foreground(), camera.model, camera.T_world_camera, found);
    for (const FaceResult& r : results) {
      if (!r.reported) continue;  // followed, not reported
      if (!r.has_yaw) {
        if (!first_failure) first_failure = &r;
        continue;
      }
      common::PersonEstimate& person = estimate.AddPerson(static_cast<int>(k), r.track_id);
      person.head_yaw_rad = common::WrapAngle(r.yaw_rad);
      person.head_px = r.centre_px;
    }
  }
  if (colour_cameras == 0) {
    estimate.Fail(common::Failure::kMissingInput, "no camera gives a colour image");
  } else if (!estimate.people.empty()) {
    estimate.valid = true;
  } else if (first_failure) {
    estimate.Fail(first_failure->failure, "face " + std::to_string(first_failure->track_id) + ": " + first_failure->detail);
  } else {
    estimate.Fail(common::Failure::kNoPersonFound, "no face among " + std::to_string(skin_blobs) + " skin blobs");
  }
  return estimate;
}

}  // namespace posebench::face_pose_lsm
