// What the world gives a simulated person detector (sim/sensors/kinect_skeleton.h,
// sim/sensors/openpose_body25.h) for one camera frame. The detectors are sensors of the world,
// like the depth noise: they read the truth (that is what a sensor model is for) and turn it,
// through a documented error model, into what a real detector would have said. Their output
// reaches estimators as an observation channel (common::Detections), never the truth itself.
//
// Determinism: a detector's output for frame f depends only on (scenario seed, camera, f) and
// the world, never on which frames were asked for before: temporal effects (lag, acquisition,
// correlated jitter) are computed from the bodies of earlier frames (BodyHistory), which the
// world evaluates without rendering.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "algorithms/common/camera.h"
#include "algorithms/common/random.h"
#include "algorithms/common/skeleton.h"

namespace posebench::sim {

/// One person's body at one frame, in the camera frame of that frame (OpenCV: x right, y down,
/// z forward; metres). A moving camera (robot, tilting head) has its own pose per frame.
struct BodySample {
  std::array<Eigen::Vector3d, common::kNumJoints> joints_camera_m{};
  std::array<Eigen::Vector3d, common::kNumEndSites> end_sites_camera_m{};
  /// The orientation of the skullbase and vc7 joint frames (body convention: x the person's
  /// left, y up, z forward) in the camera frame: R_camera_joint.
  Eigen::Matrix3d R_camera_head = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R_camera_torso = Eigen::Matrix3d::Identity();
  /// Torso yaw relative to the camera (sim/ground_truth.h's convention), radians.
  double torso_yaw_rad = 0.0;
};

/// The body `state` (world frame, common::ForwardKinematics) as seen from a camera at
/// T_world_camera: joints and end sites mapped into the camera frame, R_camera_head and
/// R_camera_torso from the skullbase and vc7 joint frames, and the torso yaw relative to the
/// camera as the ground truth computes it (sim/ground_truth.h: vc7's heading, seen from
/// humanoid_root). What a BodyHistory gives for one person and frame.
BodySample MakeBodySample(const common::SkeletonState& state, const Eigen::Isometry3d& T_world_camera);

/// The bodies of the scenario's people at any frame up to the current one, as the world
/// evaluates them (motion and camera pose; no rendering). Implemented by the world.
class BodyHistory {
 public:
  virtual ~BodyHistory() = default;
  virtual int NumPeople() const = 0;
  /// Person `person_index` (scenario order) at frame `frame` (0 <= frame <= the current one;
  /// frames before 0 are not asked for), seen from the detector's camera.
  virtual BodySample Sample(int person_index, int frame) const = 0;
};

/// Person-sized clutter a detector may mistake for a person (a coat stand, a plant, a tall
/// lamp): a prop's axis-aligned bounding box in the world frame, metres.
struct ClutterBox {
  Eigen::Vector3d min_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_world_m = Eigen::Vector3d::Zero();
  int prop_index = 0;  ///< scenario order, for seeding per-prop streams
};

/// One camera frame as a detector sees the world.
struct DetectorFrame {
  int frame_index = 0;
  double fps = 15.0;              ///< the scenario's frame rate (frames per second)
  std::uint64_t seed = 1;         ///< the scenario seed
  int camera_index = 0;           ///< scenario order, for seeding per-camera streams
  common::CameraModel model;      ///< the camera's intrinsics
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  /// The exact render of this frame (no sensor noise): z-depth in metres (CV_32F, 0 = nothing)
  /// and person ids (CV_8U, 0 = nobody, i + 1 = person i), for occlusion tests.
  cv::Mat depth_m;
  cv::Mat person_id;
  const BodyHistory* bodies = nullptr;  ///< not owned; valid during the call
  std::vector<ClutterBox> clutter;      ///< person-sized props (may be empty)
};

/// The random stream of one detector draw: a pure function of the scenario seed, the stream's
/// name ("kinect_skeleton.jitter"), the camera, the person (or prop) and a time key (a frame
/// index, or a knot index of a value-noise process), so that any frame's draws can be made
/// without the frames before it. Different names never share numbers.
inline common::Random DetectorRandom(std::uint64_t seed, std::string_view name, int camera_index,
                                     int person_index, std::int64_t time_key) {
  std::uint64_t h = common::HashName(name);
  for (const std::uint64_t v : {static_cast<std::uint64_t>(camera_index),
                                static_cast<std::uint64_t>(person_index),
                                static_cast<std::uint64_t>(time_key)}) {
    std::uint64_t s = h ^ (v * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL);
    h = common::SplitMix64(&s);
  }
  return common::Random(seed, h);
}

/// Stationary value noise: the blend of two independent unit-variance knot values a (at knot k)
/// and b (knot k + 1) at fraction w in [0, 1) between them, with smoothstep weights normalised
/// so that the blend has unit variance everywhere (plain interpolation would halve it midway).
/// The result is continuous in time, correlated over about one knot spacing.
inline double BlendKnots(double a, double b, double w) {
  const double s = w * w * (3.0 - 2.0 * w);
  return ((1.0 - s) * a + s * b) / std::sqrt((1.0 - s) * (1.0 - s) + s * s);
}

/// How a detector sees one 3D point of a person.
enum class PointVisibility : std::uint8_t {
  kOutOfImage,  ///< behind the camera, outside the fish-eye's circle or outside the image
  kHidden,      ///< something else (a prop, another person) is nearer than the point by more
                ///< than sim::kOcclusionToleranceM at its pixel
  kSelfHidden,  ///< the person's own body is nearer by more than that (an arm behind the torso)
  kVisible,
};

struct PointView {
  PointVisibility visibility = PointVisibility::kOutOfImage;
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();  ///< valid unless kOutOfImage
};

/// The occlusion test of the ground truth (sim/ground_truth.cpp, MakePersonView): the point
/// `p_camera` (metres, camera frame) of person `person_index` projects through frame.model (its
/// own projection) to the nearest pixel; it is hidden when the rendered surface there is nearer
/// than the point by more than kOcclusionToleranceM (for a fish-eye, distances along the ray),
/// and then kHidden or kSelfHidden by frame.person_id at that pixel. An empty depth image hides
/// nothing; an empty person_id image makes every hiding kHidden.
PointView ViewPoint(const DetectorFrame& frame, int person_index, const Eigen::Vector3d& p_camera);

}  // namespace posebench::sim
