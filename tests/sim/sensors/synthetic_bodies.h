// Synthetic people for the detector tests (kinect_skeleton_test.cpp, openpose_body25_test.cpp):
// a BodyHistory from common::ForwardKinematics on the Drillis-Contini skeleton, each person's
// pose a function of the frame, seen from one fixed camera. No renderer, no World.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "algorithms/common/anthropometry.h"
#include "algorithms/common/skeleton.h"
#include "sim/ground_truth.h"
#include "sim/sensors/detector_input.h"
#include "tests/testing/synthetic_depth.h"

namespace posebench::sim::synthetic {

using posebench::testing::LookAt;

using PoseAt = std::function<common::BodyPose(int frame)>;

/// Standing at floor position (x, z), facing heading yaw_world_rad (0 = world +Z).
inline common::BodyPose StandingPose(double x_m, double z_m, double yaw_world_rad,
                                     double height_m = 1.75) {
  common::Anthropometry a;
  a.height_m = height_m;
  common::BodyPose pose;
  pose.root_position_m = Eigen::Vector3d(x_m, common::RootHeight(a.Lengths()), z_m);
  pose.root_rotation = Eigen::AngleAxisd(yaw_world_rad, Eigen::Vector3d::UnitY());
  return pose;
}

class SyntheticBodies final : public BodyHistory {
 public:
  SyntheticBodies(std::vector<PoseAt> people, const Eigen::Isometry3d& T_world_camera,
                  double height_m = 1.75)
      : people_(std::move(people)), T_world_camera_(T_world_camera) {
    common::Anthropometry a;
    a.height_m = height_m;
    model_ = common::MakeSkeleton(a.Lengths());
  }

  int NumPeople() const override { return static_cast<int>(people_.size()); }

  BodySample Sample(int person, int frame) const override {
    ++samples;
    return MakeBodySample(common::ForwardKinematics(model_, people_[person](frame)), T_world_camera_);
  }

  /// How many samples were asked for (the memo's cost).
  mutable long samples = 0;

 private:
  std::vector<PoseAt> people_;
  Eigen::Isometry3d T_world_camera_;
  common::SkeletonModel model_;
};

/// A detector frame of one camera at `frame` (no images: nothing occluded).
inline DetectorFrame MakeFrame(const BodyHistory& bodies, const common::CameraModel& model,
                               const Eigen::Isometry3d& T_world_camera, int frame,
                               std::uint64_t seed = 7, double fps = 30.0) {
  DetectorFrame f;
  f.frame_index = frame;
  f.fps = fps;
  f.seed = seed;
  f.camera_index = 0;
  f.model = model;
  f.T_world_camera = T_world_camera;
  f.bodies = &bodies;
  return f;
}

}  // namespace posebench::sim::synthetic
