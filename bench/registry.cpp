#include "bench/registry.h"

#include <algorithm>
#include <cassert>

#include "algorithms/face_pose_lsm/face_pose_lsm.h"
#include "algorithms/floor_centroid/floor_centroid.h"
#include "algorithms/kinect_skeleton/kinect_skeleton.h"
#include "algorithms/openpose_body25/openpose_body25.h"
#include "algorithms/skin_tracker/skin_tracker.h"
#include "algorithms/torso_pca/torso_pca.h"
#include "algorithms/torso_rgbd/torso_rgbd.h"

namespace posebench::bench {

namespace {

// Every built-in estimator: one line per folder of algorithms/ (algorithms/README.md).
std::vector<EstimatorInfo> BuiltInEstimators() {
  return {
      MakeEstimatorInfo<face_pose_lsm::FacePoseLsmEstimator>(),
      MakeEstimatorInfo<floor_centroid::FloorCentroidEstimator>(),
      MakeEstimatorInfo<kinect_skeleton::KinectSkeletonEstimator>(),
      MakeEstimatorInfo<openpose_body25::OpenPoseBody25Estimator>(),
      MakeEstimatorInfo<skin_tracker::SkinTrackerEstimator>(),
      MakeEstimatorInfo<torso_pca::TorsoPcaEstimator>(),
      MakeEstimatorInfo<torso_rgbd::TorsoRgbdEstimator>(),
  };
}

bool ByName(const EstimatorInfo& a, const EstimatorInfo& b) { return a.name < b.name; }

std::vector<EstimatorInfo>& Registry() {
  static std::vector<EstimatorInfo> registry = [] {
    std::vector<EstimatorInfo> v = BuiltInEstimators();
    std::sort(v.begin(), v.end(), ByName);
    return v;
  }();
  return registry;
}

std::string InputList(common::Inputs inputs) {
  std::string s;
  for (common::Input i : common::kAllInputs) {
    if (common::Has(inputs, i)) s += (s.empty() ? "" : ", ") + std::string(common::InputName(i));
  }
  return s.empty() ? "-" : s;
}

std::string OutputList(common::Outputs outputs) {
  std::string s;
  for (common::Output o : common::kAllOutputs) {
    if (common::Has(outputs, o)) s += (s.empty() ? "" : ", ") + std::string(common::OutputName(o));
  }
  return s.empty() ? "-" : s;
}

}  // namespace

const std::vector<EstimatorInfo>& Estimators() { return Registry(); }

const EstimatorInfo* FindEstimator(const std::string& name) {
  for (const auto& e : Estimators()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::string EstimatorNames() {
  std::string s;
  for (const auto& e : Estimators()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

std::string EstimatorsMarkdownTable() {
  std::string table = "| name | needs | gives | what |\n| --- | --- | --- | --- |\n";
  for (const auto& e : Estimators()) {
    table += "| `" + e.name + "` | " + InputList(e.needs) + " | " + OutputList(e.gives) + " | " +
             e.description + " |\n";
  }
  return table;
}

ScopedEstimatorRegistration::ScopedEstimatorRegistration(EstimatorInfo info) : name_(info.name) {
  assert(!FindEstimator(name_) && "an estimator of that name is registered already");
  std::vector<EstimatorInfo>& registry = Registry();
  registry.insert(std::upper_bound(registry.begin(), registry.end(), info, ByName), std::move(info));
}

ScopedEstimatorRegistration::~ScopedEstimatorRegistration() {
  std::vector<EstimatorInfo>& registry = Registry();
  registry.erase(std::remove_if(registry.begin(), registry.end(),
                                [this](const EstimatorInfo& e) { return e.name == name_; }),
                 registry.end());
}

}  // namespace posebench::bench
