#include "algorithms/common/estimator.h"

namespace posebench::common {

const char* OutputName(Output output) {
  switch (output) {
    case Output::kTorsoYaw: return "torso_yaw";
    case Output::kHeadYaw: return "head_yaw";
    case Output::kJoints: return "joints";
    case Output::kJointAngles: return "joint_angles";
    case Output::kFloorPosition: return "floor_position";
    case Output::kPosture: return "posture";
    case Output::kBlobs: return "blobs";
    case Output::kImageJoints: return "image_joints";
  }
  return "unknown";
}

std::optional<Output> OutputFromName(const std::string& name) {
  for (Output o : kAllOutputs) {
    if (name == OutputName(o)) return o;
  }
  return std::nullopt;
}

const char* BlobClassName(BlobClass blob_class) {
  switch (blob_class) {
    case BlobClass::kFace: return "face";
    case BlobClass::kLeftHand: return "left_hand";
    case BlobClass::kRightHand: return "right_hand";
    case BlobClass::kObject: return "object";
  }
  return "unknown";
}

std::optional<BlobClass> BlobClassFromName(const std::string& name) {
  for (const BlobClass blob_class : kAllBlobClasses) {
    if (name == BlobClassName(blob_class)) return blob_class;
  }
  return std::nullopt;
}

const char* FailureName(Failure failure) {
  switch (failure) {
    case Failure::kUnspecified: return "no reason given";
    case Failure::kMissingInput: return "missing input";
    case Failure::kBadInput: return "bad input";
    case Failure::kNoPersonFound: return "no person found";
    case Failure::kTooFewPoints: return "too few points";
    case Failure::kOptimiserDiverged: return "optimiser diverged";
    case Failure::kNotConverged: return "not converged";
    case Failure::kNoEstimate: return "no estimate";
    case Failure::kOther: return "other";
    case Failure::kImplausible: return "implausible";
  }
  return "unknown";
}

std::string FailureText(Failure failure, const std::string& detail) {
  std::string text = FailureName(failure);
  if (!detail.empty()) text += " (" + detail + ")";
  return text;
}

bool IsExtraName(const std::string& name) {
  if (name.empty() || name[0] < 'a' || name[0] > 'z') return false;
  for (const char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

std::string FailureText(const Estimate& estimate) {
  return estimate.valid ? std::string() : FailureText(estimate.failure, estimate.failure_detail);
}

const char* InputName(Input input) {
  switch (input) {
    case Input::kRgb: return "rgb";
    case Input::kDepth: return "depth";
    case Input::kFisheye: return "fisheye";
    case Input::kMultiView: return "multi_view";
    case Input::kKinectSkeleton: return kKinectSkeletonName;
    case Input::kOpenPoseBody25: return kOpenPoseBody25Name;
    case Input::kEmptyScene: return "empty_scene";
  }
  return "unknown";
}

std::string MissingInputs(Inputs inputs, const Observation& observation, const Background* background) {
  bool rgb = false, depth = false, fisheye = false, kinect = false, openpose = false;
  for (const CameraObservation& c : observation.cameras) {
    rgb = rgb || !c.bgr.empty();
    depth = depth || c.HasDepth();
    fisheye = fisheye || (c.IsFisheye() && !c.bgr.empty());
    kinect = kinect || c.detections.kinect_skeleton.has_value();
    openpose = openpose || c.detections.openpose_body25.has_value();
  }
  std::string missing;
  auto need = [&](Input i, bool have, const char* what) {
    if (Has(inputs, i) && !have) missing += (missing.empty() ? "" : ", ") + std::string(what);
  };
  need(Input::kRgb, rgb, "a colour image");
  need(Input::kDepth, depth, "a depth image");
  need(Input::kFisheye, fisheye, "a fish-eye camera");
  need(Input::kMultiView, observation.cameras.size() >= 2, "two or more cameras");
  need(Input::kKinectSkeleton, kinect, "a kinect_skeleton detector");
  need(Input::kOpenPoseBody25, openpose, "an openpose_body25 detector");
  bool empty_scene = false;
  if (background != nullptr) {
    for (const std::vector<CameraObservation>& frames : background->cameras) {
      for (const CameraObservation& f : frames) empty_scene = empty_scene || !f.bgr.empty();
    }
  }
  need(Input::kEmptyScene, empty_scene, "empty-scene colour frames (background_frames)");
  return missing.empty() ? "" : "needs " + missing;
}

}  // namespace posebench::common
