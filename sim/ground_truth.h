// Exact ground truth for one person in one frame, and its view from each camera.
//
// Everything here comes from the simulator's own state (the pose that drove the skinning and
// the rendered depth and labels); only the harness may read it, never an estimator.
//
// Yaw angles are about world +Y, radians, wrapped to (-pi, pi]. A yaw "relative to the camera"
// is 0 when the body part faces the camera (its forward direction, projected on the floor,
// points at the camera centre) and grows as the person turns to their own left
// (counter-clockwise seen from above).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "algorithms/common/camera.h"
#include "algorithms/common/posture.h"
#include "algorithms/common/skeleton.h"

namespace posebench::sim {

using common::Posture;
using common::PostureName;

/// What a camera saw of one person.
struct PersonView {
  std::array<Eigen::Vector3d, common::kNumJoints> joints_camera_m;  ///< OpenCV camera frame
  std::array<Eigen::Vector2d, common::kNumJoints> joints_px;        ///< valid where in_view
  std::array<bool, common::kNumJoints> in_view{};   ///< projects inside the image
  /// In view and not hidden: the rendered surface at the joint's pixel is no more than
  /// kOcclusionToleranceM in front of the joint (the joint lies inside its own limb).
  std::array<bool, common::kNumJoints> visible{};
  double torso_yaw_rad = 0.0;  ///< relative to this camera
  double head_yaw_rad = 0.0;   ///< relative to this camera
  /// The face's visible surface (ear to ear, chin to brow) when the face is towards the camera
  /// (within 90 degrees), within the head's pixels; empty otherwise.
  cv::Rect face_box;
  cv::Rect left_hand_box;      ///< bounding box of the visible hand pixels (empty if none)
  cv::Rect right_hand_box;
  int mask_pixels = 0;         ///< pixels labelled with this person's id
};

/// Half the depth of a torso: how far in front of a joint its own surface may be.
inline constexpr double kOcclusionToleranceM = 0.15;

/// The occlusion test of the ground truth and of the simulated detectors: whether the rendered
/// surface at a point's pixel lies more than kOcclusionToleranceM in front of the point.
/// p_camera is in the OpenCV camera frame; depth_m is the exact z-depth at its pixel (0 =
/// nothing rendered: nothing in front). nullopt where depth cannot tell: a fish-eye ray within
/// about 3 degrees of 90 off the axis, where z is near 0; the caller decides by the labels.
std::optional<bool> SurfaceInFront(const common::CameraModel& camera, const Eigen::Vector3d& p_camera,
                                   float depth_m);

struct PersonTruth {
  int person_id = 0;
  common::BodyPose pose;  ///< root pose and every DOF (the 16 articulated ones first)
  std::array<Eigen::Vector3d, common::kNumJoints> joints_world_m;
  std::array<Eigen::Vector3d, common::kNumEndSites> end_sites_world_m;
  double torso_yaw_world_rad = 0.0;  ///< vc7 forward, 0 = facing world +Z, + towards +X
  double head_yaw_world_rad = 0.0;   ///< skullbase forward
  Eigen::Vector2d floor_xz_m = Eigen::Vector2d::Zero();  ///< humanoid_root over the floor
  Posture posture = Posture::kStanding;
  std::vector<PersonView> views;  ///< one per camera, in scenario order
};

/// What a camera saw of one object (a bottle): its visible pixels in the object-id image, so
/// people and other props in front of it are honoured.
struct ObjectView {
  cv::Rect box;            ///< bounding box of the visible pixels (empty if none)
  int visible_pixels = 0;  ///< pixels labelled with the object's id
};

/// One tracked object in one frame. The objects are the scenario's props of kind bottle (paper
/// 002's coloured bottles), in scenario order; other props have none.
struct ObjectTruth {
  /// Stable over the sequence: 1 + the object's index among the scenario's bottles, the value
  /// its pixels carry in the object-id image (RenderedFrame::object_id); at most 255 objects.
  int object_id = 0;
  int prop_index = 0;           ///< index in Scenario::props
  std::string kind = "bottle";  ///< the prop's kind
  /// Whether the prop is in the empty-scene frames (PropSpec::in_empty_scene): a tracker that
  /// learns its background from them cannot tell such an object from the background, so the
  /// harness scores only objects that are not (bench/scoring.h).
  bool in_empty_scene = true;
  /// The prop's frame in the world at this frame (its base centre; sim/scene/props.h).
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
  int held_by = 0;              ///< person_id of the person holding it; 0 = standing
  std::vector<ObjectView> views;  ///< one per camera, in scenario order
};

/// Every object's view from one camera, from its object-id image (CV_8U; 0 = none): per object
/// (objects[k].object_id), the box and count of its pixels, into objects[k].views[camera].
/// views must already have a slot for `camera`.
void MakeObjectViews(const cv::Mat& object_id, int camera, std::vector<ObjectTruth>* objects);

/// Body-only quantities (no camera): joints, yaws, floor position, posture.
/// standing_root_height_m is humanoid_root's height in the zero pose (posture thresholds).
PersonTruth MakePersonTruth(int person_id, const common::BodyPose& pose,
                            const common::SkeletonState& state, double standing_root_height_m);

/// Heading of a world direction about +Y (0 = +Z, + towards +X).
double HeadingRad(const Eigen::Vector3d& direction_world);

/// The yaw of a forward direction relative to the direction from `position` to the camera.
double YawRelativeToCamera(double forward_yaw_world_rad, const Eigen::Vector3d& position_world,
                           const Eigen::Vector3d& camera_center_world);

/// The view of one person from one camera, using that camera's rendered depth (CV_32F metres,
/// z along the optical axis), part labels (CV_8U, common::Segment) and person ids (CV_8U).
PersonView MakePersonView(const PersonTruth& truth, const common::SkeletonState& state,
                          const common::CameraModel& camera,
                          const Eigen::Isometry3d& T_world_camera, const cv::Mat& depth_m,
                          const cv::Mat& part_id, const cv::Mat& person_id);

}  // namespace posebench::sim
