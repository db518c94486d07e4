// Writes the seeds that exist in the repository only as code: the BVH rigs the retargeting tests
// build (tests/sim/motion/bvh_fixtures.h, one file per naming scheme, with the test poses) and
// an estimates file with every output, and a kinect_skeleton line and an OpenPose keypoints file,
// through the library's own writers. scripts/fuzz.sh runs it into its work folder; the other
// seeds are the repository's files themselves.
//   write_seeds BVH_DIR ESTIMATES_DIR DETECTIONS_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "bench/estimate_json.h"
#include "sim/sequence/detections_json.h"
#include "tests/sim/motion/bvh_fixtures.h"

namespace fs = std::filesystem;
namespace fx = posebench::sim::bvh_fixtures;
namespace common = posebench::common;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: write_seeds BVH_DIR ESTIMATES_DIR DETECTIONS_DIR\n");
    return 2;
  }
  const fs::path bvh_dir = argv[1], est_dir = argv[2], det_dir = argv[3];
  fs::create_directories(bvh_dir);
  fs::create_directories(est_dir);
  fs::create_directories(det_dir);
  {
    common::SkeletonDetection user;
    user.user_id = 2;
    for (int j = 0; j < common::kNumNiteJoints; ++j) {
      user.joints_camera_m[j] = Eigen::Vector3d(0.01 * j - 0.1, 0.3 - 0.05 * j, 2.5 + 0.001 * j);
      user.confidence[j] = j % 3 == 0 ? 0.5 : 1.0;
    }
    std::ofstream(det_dir / "kinect_skeleton_line.json", std::ios::binary)
        << posebench::sim::KinectSkeletonLine(7, {user, user});
    common::KeypointDetection person;
    for (int k = 0; k < common::kNumBody25; ++k) {
      person.keypoints_px[k] = Eigen::Vector2d(300.5 + k, 100.25 + 11 * k);
      person.confidence[k] = k % 5 == 0 ? 0.0 : 0.7;
    }
    std::ofstream(det_dir / posebench::sim::OpenPoseFileName(7), std::ios::binary)
        << posebench::sim::OpenPoseKeypointsText({person});
  }
  std::vector<fx::Fixture> rigs = fx::AllBuiltinSchemeRigs();
  rigs.push_back(fx::BlenderRig());
  for (const fx::Fixture& rig : rigs) {
    std::ofstream(bvh_dir / ("fixture_" + rig.file), std::ios::binary) << rig.Bvh(fx::TestPoses());
  }

  posebench::bench::EstimatesFile file;
  file.estimator = "seed_all_outputs";
  for (common::Output o : common::kAllOutputs) file.outputs |= static_cast<common::Outputs>(o);
  file.frames.resize(4);
  common::Estimate e;
  e.valid = true;
  common::PersonEstimate& person = e.AddPerson(0);
  person.torso_yaw_rad = 0.25;
  person.head_yaw_rad = -3.0;
  std::array<Eigen::Vector3d, common::kNumJoints> joints;
  for (int j = 0; j < common::kNumJoints; ++j) joints[j] = Eigen::Vector3d(0.01 * j, 1.0 + 0.02 * j, -0.5);
  person.joints_world_m = joints;
  std::array<double, common::kNumArticulatedDof> dof{};
  for (int d = 0; d < common::kNumArticulatedDof; ++d) dof[d] = 0.05 * d;
  person.dof_rad = dof;
  person.floor_position_world_m = Eigen::Vector3d(0.3, 0.0, -1.2);
  person.posture = common::Posture::kSitting;
  e.blobs = {{1, 0, Eigen::Vector2d(320.5, 100.25), common::BlobClass::kFace},
             {2, 0, Eigen::Vector2d(200, 300), common::BlobClass::kLeftHand}};
  file.frames[0] = e;
  common::Estimate miss;  // a line with "valid": false
  miss.valid = false;
  file.frames[1] = miss;
  // Two tracked people: the "people" form of a line.
  common::Estimate two = e;
  two.blobs.clear();
  two.people[0].track_id = 4;
  two.people.push_back(two.people[0]);
  two.people[1].track_id = 9;
  two.people[1].head_px = Eigen::Vector2d(310.0, 95.5);
  file.frames[2] = two;
  e.blobs.clear();
  e.people[0].posture = common::Posture::kLying;
  file.frames[3] = e;
  std::string error;
  if (!posebench::bench::WriteEstimatesFile((est_dir / "all_outputs.jsonl").string(), file, &error)) {
    std::fprintf(stderr, "write_seeds: %s\n", error.c_str());
    return 1;
  }
  return 0;
}
