#include "sim/sensors/detector_input.h"

#include <cmath>
#include <variant>

#include "sim/ground_truth.h"

namespace posebench::sim {

BodySample MakeBodySample(const common::SkeletonState& state, const Eigen::Isometry3d& T_world_camera) {
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  BodySample s;
  for (int j = 0; j < common::kNumJoints; ++j) {
    s.joints_camera_m[j] = T_camera_world * state.T_world_joint[j].translation();
  }
  for (int e = 0; e < common::kNumEndSites; ++e) s.end_sites_camera_m[e] = T_camera_world * state.end_site_world_m[e];
  s.R_camera_head = T_camera_world.linear() * state.T_world_joint[common::Index(common::Joint::kSkullbase)].linear();
  s.R_camera_torso = T_camera_world.linear() * state.T_world_joint[common::Index(common::Joint::kVc7)].linear();
  s.torso_yaw_rad = YawRelativeToCamera(common::TorsoYawWorld(state), state.Position(common::Joint::kHumanoidRoot),
                                        T_world_camera.translation());
  return s;
}

PointView ViewPoint(const DetectorFrame& frame, int person_index, const Eigen::Vector3d& p_camera) {
  PointView view;
  const auto uv = common::Project(frame.model, p_camera);
  if (!uv || !std::isfinite(uv->x()) || !std::isfinite(uv->y())) return view;
  const long px = std::lround(uv->x()), py = std::lround(uv->y());
  if (px < 0 || py < 0 || px >= common::Width(frame.model) || py >= common::Height(frame.model)) {
    return view;
  }
  view.pixel_px = *uv;
  view.visibility = PointVisibility::kVisible;
  if (frame.depth_m.empty()) return view;
  const int x = static_cast<int>(px), y = static_cast<int>(py);
  const float d = frame.depth_m.at<float>(y, x);
  if (d <= 0.0f) return view;
  // The ground truth's test; where depth cannot tell (a fish-eye ray near 90 degrees off the
  // axis) only another person's pixel hides the point.
  const std::optional<bool> in_front = SurfaceInFront(frame.model, p_camera, d);
  bool hidden = false;
  if (in_front) {
    hidden = *in_front;
  } else {
    const unsigned id = frame.person_id.empty() ? 0u : frame.person_id.at<std::uint8_t>(y, x);
    hidden = id != 0u && id != static_cast<unsigned>(person_index + 1);
  }
  if (!hidden) return view;
  const bool self = !frame.person_id.empty() &&
                    frame.person_id.at<std::uint8_t>(y, x) == static_cast<unsigned>(person_index + 1);
  view.visibility = self ? PointVisibility::kSelfHidden : PointVisibility::kHidden;
  return view;
}

}  // namespace posebench::sim
