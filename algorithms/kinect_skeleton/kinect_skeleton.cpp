#include "algorithms/kinect_skeleton/kinect_skeleton.h"

namespace posebench::kinect_skeleton {

using common::Joint;
using common::NiteJoint;

bool Options::IsValid(std::string* error) const {
  if (!(skullbase_fraction >= 0.0 && skullbase_fraction <= 1.0)) {
    if (error) *error = "skullbase_fraction: expected a fraction in [0, 1]";
    return false;
  }
  if (!(min_shoulder_confidence >= 0.0 && min_shoulder_confidence <= 1.0)) {
    if (error) *error = "min_shoulder_confidence: expected a confidence in [0, 1]";
    return false;
  }
  return true;
}

std::vector<common::OptionField> Options::Fields() {
  return {
      {"skullbase_fraction", "fraction", "skullbase between NiTE's neck (0) and head (1)", &skullbase_fraction},
      {"min_shoulder_confidence", "NiTE confidence", "both shoulders at least this confident to report a user",
       &min_shoulder_confidence},
  };
}

KinectSkeletonEstimator::KinectSkeletonEstimator(const Options& options) : DescribedEstimator(options) {}

void KinectSkeletonEstimator::Reset(const common::Background&) {}

common::Estimate KinectSkeletonEstimator::Process(const common::Observation& observation) {
  common::Estimate estimate;
  int camera = -1;
  for (std::size_t i = 0; i < observation.cameras.size() && camera < 0; ++i) {
    if (observation.cameras[i].detections.kinect_skeleton) camera = static_cast<int>(i);
  }
  if (camera < 0) {
    estimate.Fail(common::Failure::kMissingInput, "no camera with a kinect_skeleton detector");
    return estimate;
  }
  const common::CameraObservation& c = observation.cameras[static_cast<std::size_t>(camera)];
  const Eigen::Isometry3d& T = c.T_world_camera;
  const Eigen::Vector3d up_camera = T.linear().transpose() * Eigen::Vector3d::UnitY();
  for (const common::SkeletonDetection& user : *c.detections.kinect_skeleton) {
    const double l = user.confidence[common::Index(NiteJoint::kLeftShoulder)];
    const double r = user.confidence[common::Index(NiteJoint::kRightShoulder)];
    if (!(l >= options_.min_shoulder_confidence && r >= options_.min_shoulder_confidence)) continue;
    const std::optional<double> yaw = common::NiteTorsoYawRad(user, up_camera);
    if (!yaw) continue;
    auto at = [&](NiteJoint j) -> Eigen::Vector3d { return T * user.joints_camera_m[common::Index(j)]; };
    std::array<Eigen::Vector3d, common::kNumJoints> joints;
    const Eigen::Vector3d hips = 0.5 * (at(NiteJoint::kLeftHip) + at(NiteJoint::kRightHip));
    joints[common::Index(Joint::kHumanoidRoot)] = hips;
    joints[common::Index(Joint::kSacroiliac)] = hips;
    joints[common::Index(Joint::kVl5)] = at(NiteJoint::kTorso);
    joints[common::Index(Joint::kVc7)] = at(NiteJoint::kNeck);
    joints[common::Index(Joint::kSkullbase)] =
        at(NiteJoint::kNeck) + options_.skullbase_fraction * (at(NiteJoint::kHead) - at(NiteJoint::kNeck));
    joints[common::Index(Joint::kLHip)] = at(NiteJoint::kLeftHip);
    joints[common::Index(Joint::kLKnee)] = at(NiteJoint::kLeftKnee);
    joints[common::Index(Joint::kLAnkle)] = at(NiteJoint::kLeftFoot);
    joints[common::Index(Joint::kRHip)] = at(NiteJoint::kRightHip);
    joints[common::Index(Joint::kRKnee)] = at(NiteJoint::kRightKnee);
    joints[common::Index(Joint::kRAnkle)] = at(NiteJoint::kRightFoot);
    joints[common::Index(Joint::kLShoulder)] = at(NiteJoint::kLeftShoulder);
    joints[common::Index(Joint::kLElbow)] = at(NiteJoint::kLeftElbow);
    joints[common::Index(Joint::kLWrist)] = at(NiteJoint::kLeftHand);
    joints[common::Index(Joint::kRShoulder)] = at(NiteJoint::kRightShoulder);
    joints[common::Index(Joint::kRElbow)] = at(NiteJoint::kRightElbow);
    joints[common::Index(Joint::kRWrist)] = at(NiteJoint::kRightHand);
    common::PersonEstimate& person = estimate.AddPerson(camera, user.user_id);
    person.torso_yaw_rad = *yaw;
    person.joints_world_m = joints;
    const Eigen::Vector3d torso = at(NiteJoint::kTorso);
    person.floor_position_world_m = Eigen::Vector3d(torso.x(), 0.0, torso.z());
  }
  // NiTE tracking nobody is an answer, not a failure: a valid estimate with no people.
  estimate.valid = true;
  return estimate;
}

}  // namespace posebench::kinect_skeleton
