#include "algorithms/openpose_body25/openpose_body25.h"

#include <limits>

namespace posebench::openpose_body25 {

using common::Body25;
using common::Joint;

bool Options::IsValid(std::string* error) const {
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0)) {
    if (error) *error = "min_confidence: expected a confidence in [0, 1]";
    return false;
  }
  if (min_keypoints < 1 || min_keypoints > common::kNumBody25) {
    if (error) *error = "min_keypoints: expected 1 to 25";
    return false;
  }
  return true;
}

std::vector<common::OptionField> Options::Fields() {
  return {
      {"min_confidence", "OpenPose confidence", "keypoints below this are not given", &min_confidence},
      {"min_keypoints", "keypoints", "fewest given keypoints for a person", &min_keypoints},
  };
}

OpenPoseBody25Estimator::OpenPoseBody25Estimator(const Options& options) : DescribedEstimator(options) {}

void OpenPoseBody25Estimator::Reset(const common::Background&) {}

namespace {

// H-anim joint <- BODY_25 keypoint, for the joints that have one.
constexpr std::pair<Joint, Body25> kJointKeypoints[] = {
    {Joint::kHumanoidRoot, Body25::kMidHip},   {Joint::kVc7, Body25::kNeck},
    {Joint::kLShoulder, Body25::kLShoulder},   {Joint::kLElbow, Body25::kLElbow},
    {Joint::kLWrist, Body25::kLWrist},         {Joint::kRShoulder, Body25::kRShoulder},
    {Joint::kRElbow, Body25::kRElbow},         {Joint::kRWrist, Body25::kRWrist},
    {Joint::kLHip, Body25::kLHip},             {Joint::kLKnee, Body25::kLKnee},
    {Joint::kLAnkle, Body25::kLAnkle},         {Joint::kRHip, Body25::kRHip},
    {Joint::kRKnee, Body25::kRKnee},           {Joint::kRAnkle, Body25::kRAnkle},
};

}  // namespace

common::Estimate OpenPoseBody25Estimator::Process(const common::Observation& observation) {
  common::Estimate estimate;
  int camera = -1;
  for (std::size_t i = 0; i < observation.cameras.size() && camera < 0; ++i) {
    if (observation.cameras[i].detections.openpose_body25) camera = static_cast<int>(i);
  }
  if (camera < 0) {
    estimate.Fail(common::Failure::kMissingInput, "no camera with an openpose_body25 detector");
    return estimate;
  }
  for (const common::KeypointDetection& person : *observation.cameras[static_cast<std::size_t>(camera)].detections.openpose_body25) {
    auto given = [&](Body25 k) { return person.confidence[common::Index(k)] >= options_.min_confidence && person.confidence[common::Index(k)] > 0.0; };
    auto at = [&](Body25 k) { return person.keypoints_px[common::Index(k)]; };
    int count = 0;
    for (int k = 0; k < common::kNumBody25; ++k) count += given(static_cast<Body25>(k));
    if (count < options_.min_keypoints) continue;
    std::array<Eigen::Vector2d, common::kNumJoints> joints;
    joints.fill(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
    for (const auto& [joint, keypoint] : kJointKeypoints) {
      if (given(keypoint)) joints[common::Index(joint)] = at(keypoint);
    }
    common::PersonEstimate& p = estimate.AddPerson(camera, 0);
    p.joints_px = joints;
    if (given(Body25::kLEar) && given(Body25::kREar)) {
      p.head_px = 0.5 * (at(Body25::kLEar) + at(Body25::kREar));
    } else if (given(Body25::kNose)) {
      p.head_px = at(Body25::kNose);
    } else if (given(Body25::kLEye) && given(Body25::kREye)) {
      p.head_px = 0.5 * (at(Body25::kLEye) + at(Body25::kREye));
    } else if (given(Body25::kNeck)) {
      p.head_px = at(Body25::kNeck);
    }
  }
  // OpenPose finding nobody is an answer, not a failure.
  estimate.valid = true;
  return estimate;
}

}  // namespace posebench::openpose_body25
