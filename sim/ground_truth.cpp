#include "sim/ground_truth.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <cmath>
#include <numbers>

#include "algorithms/common/rotation.h"

namespace posebench::sim {

using common::Index;
using common::Joint;

double HeadingRad(const Eigen::Vector3d& d) { return std::atan2(d.x(), d.z()); }

double YawRelativeToCamera(double forward_yaw, const Eigen::Vector3d& position,
                           const Eigen::Vector3d& camera_center) {
  const double to_camera = HeadingRad(camera_center - position);
  // Headings grow towards +X, which is counter-clockwise seen from above (+Y): the same sense
  // as a turn to the person's own left (skeleton.h: twist + about +Y).
  return common::WrapAngle(forward_yaw - to_camera);
}

PersonTruth MakePersonTruth(int person_id, const common::BodyPose& pose,
                            const common::SkeletonState& state, double standing_root_height_m) {
  PersonTruth t;
  t.person_id = person_id;
  t.pose = pose;
  for (int j = 0; j < common::kNumJoints; ++j) t.joints_world_m[j] = state.T_world_joint[j].translation();
  t.end_sites_world_m = state.end_site_world_m;
  t.torso_yaw_world_rad = common::TorsoYawWorld(state);
  t.head_yaw_world_rad =
      HeadingRad(state.T_world_joint[Index(Joint::kSkullbase)].linear() * Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d root = state.Position(Joint::kHumanoidRoot);
  t.floor_xz_m = Eigen::Vector2d(root.x(), root.z());
  // Posture from geometry, so that it holds for BVH motion too: lying when the trunk is far
  // from vertical and the pelvis low; sitting when the pelvis is well below standing height.
  const Eigen::Vector3d trunk = (state.Position(Joint::kVc7) - root).normalized();
  const double tilt = std::acos(std::clamp(trunk.y(), -1.0, 1.0));
  const double height = root.y();
  if (tilt > common::DegToRad(55) && height < 0.5 * standing_root_height_m) {
    t.posture = Posture::kLying;
  } else if (height < 0.8 * standing_root_height_m) {
    t.posture = Posture::kSitting;
  } else {
    t.posture = Posture::kStanding;
  }
  return t;
}

namespace {

// Bounding boxes of a few parts of one person, and the person's pixel count, in one pass over
// the label images (no temporaries: this runs for every person, camera and frame).
struct LabelStats {
  struct Box {
    int x0 = INT32_MAX, y0 = INT32_MAX, x1 = -1, y1 = -1;
    void Add(int x, int y) {
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x);
      y1 = std::max(y1, y);
    }
    cv::Rect Rect() const { return x1 < 0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1); }
  };
  int pixels = 0;
  Box head, left_hand, right_hand;
};

LabelStats ScanLabels(const cv::Mat& part_id, const cv::Mat& person_id, std::uint8_t person) {
  LabelStats st;
  const auto head = static_cast<std::uint8_t>(Index(common::Segment::kHead));
  const auto lhand = static_cast<std::uint8_t>(Index(common::Segment::kLHand));
  const auto rhand = static_cast<std::uint8_t>(Index(common::Segment::kRHand));
  for (int y = 0; y < person_id.rows; ++y) {
    const std::uint8_t* pp = part_id.ptr<std::uint8_t>(y);
    const std::uint8_t* pi = person_id.ptr<std::uint8_t>(y);
    for (int x = 0; x < person_id.cols; ++x) {
      if (pi[x] != person) continue;
      ++st.pixels;
      if (pp[x] == head) {
        st.head.Add(x, y);
      } else if (pp[x] == lhand) {
        st.left_hand.Add(x, y);
      } else if (pp[x] == rhand) {
        st.right_hand.Add(x, y);
      }
    }
  }
  return st;
}

}  // namespace

std::optional<bool> SurfaceInFront(const common::CameraModel& camera, const Eigen::Vector3d& p_camera,
                                   float depth_m) {
  if (std::holds_alternative<common::PinholeCamera>(camera)) {
    return depth_m != 0.0f && depth_m < p_camera.z() - kOcclusionToleranceM;
  }
  // Fish-eye depth is z along the optical axis; compare distances along the ray.
  const double distance = p_camera.norm();
  const double cos_axis = p_camera.z() / distance;
  if (std::abs(cos_axis) < 0.05) return std::nullopt;
  return depth_m != 0.0f && depth_m / cos_axis < distance - kOcclusionToleranceM;
}

PersonView MakePersonView(const PersonTruth& truth, const common::SkeletonState& state,
                          const common::CameraModel& camera,
                          const Eigen::Isometry3d& T_world_camera, const cv::Mat& depth_m,
                          const cv::Mat& part_id, const cv::Mat& person_id) {
  PersonView v;
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  const int w = common::Width(camera), h = common::Height(camera);
  for (int j = 0; j < common::kNumJoints; ++j) {
    const Eigen::Vector3d pc = T_camera_world * truth.joints_world_m[j];
    v.joints_camera_m[j] = pc;
    v.joints_px[j] = Eigen::Vector2d(-1, -1);
    const auto uv = common::Project(camera, pc);
    if (!uv) continue;
    const int px = static_cast<int>(std::lround(uv->x()));
    const int py = static_cast<int>(std::lround(uv->y()));
    if (px < 0 || py < 0 || px >= w || py >= h) continue;
    v.joints_px[j] = *uv;
    v.in_view[j] = true;
    if (depth_m.empty()) continue;
    const std::optional<bool> in_front = SurfaceInFront(camera, pc, depth_m.at<float>(py, px));
    v.visible[j] = in_front ? !*in_front : person_id.at<std::uint8_t>(py, px) == truth.person_id;
  }
  const Eigen::Vector3d cam = T_world_camera.translation();
  const Eigen::Vector3d root = truth.joints_world_m[Index(Joint::kHumanoidRoot)];
  v.torso_yaw_rad = YawRelativeToCamera(truth.torso_yaw_world_rad, root, cam);
  const Eigen::Vector3d head = truth.joints_world_m[Index(Joint::kSkullbase)];
  v.head_yaw_rad = YawRelativeToCamera(truth.head_yaw_world_rad, head, cam);

  if (part_id.empty() || person_id.empty()) return v;
  const LabelStats labels = ScanLabels(part_id, person_id, static_cast<std::uint8_t>(truth.person_id));
  v.mask_pixels = labels.pixels;
  v.left_hand_box = labels.left_hand.Rect();
  v.right_hand_box = labels.right_hand.Rect();
  // Face: the head pixels, kept only when the face is towards the camera (within 90 degrees)
  // and restricted to the projection of the face's surface: the front half of the head, from
  // ear to ear and chin to brow, as much of it as faces the camera. (A flat rectangle in front
  // of the skull, which this was, shrinks with the cosine of the yaw: at 60 degrees it held
  // only the nose side, not the cheek and temple that a turned face still shows.)
  const Eigen::Isometry3d& T_head = state.T_world_joint[Index(Joint::kSkullbase)];
  const Eigen::Vector3d forward = T_head.linear() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d to_cam = (cam - T_head.translation()).normalized();
  if (forward.dot(to_cam) > 0.0) {
    const cv::Rect head_box = labels.head.Rect();
    if (head_box.area() > 0) {
      // Chin to brow along the head's own up axis bounds the face vertically.
      const Eigen::Vector3d top = truth.end_sites_world_m[Index(common::EndSite::kSkullTop)];
      const double head_h = (top - T_head.translation()).norm();
      const Eigen::Vector3d up = T_head.linear() * Eigen::Vector3d::UnitY();
      const Eigen::Vector3d left = T_head.linear() * Eigen::Vector3d::UnitX();
      // The face's surface: a half elliptic cylinder about the head's up axis through the skull
      // base, reaching kFaceDepth head heights forward (the nose) and kFaceHalfWidth to either
      // side (the ears), from kChin to kBrow head heights along the up axis. Its points whose
      // outward normal faces the camera bound the face.
      constexpr double kFaceDepth = 0.45, kFaceHalfWidth = 0.55, kChin = -0.35, kBrow = 0.75;
      constexpr int kAround = 18;  // 10 degree steps from ear to ear
      int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
      bool any = false;
      for (int k = 0; k <= kAround; ++k) {
        const double phi = std::numbers::pi * (static_cast<double>(k) / kAround - 0.5);
        const Eigen::Vector3d radial = forward * (kFaceDepth * head_h * std::cos(phi)) +
                                       left * (kFaceHalfWidth * head_h * std::sin(phi));
        const Eigen::Vector3d normal = forward * (std::cos(phi) / kFaceDepth) + left * (std::sin(phi) / kFaceHalfWidth);
        for (double a : {kChin, kBrow}) {
          const Eigen::Vector3d p = T_head.translation() + up * (a * head_h) + radial;
          if (normal.dot(cam - p) <= 0.0) continue;  // the far side of the face
          const auto uv = common::Project(camera, T_camera_world * p);
          if (!uv) continue;
          any = true;
          x0 = std::min(x0, static_cast<int>(std::floor(uv->x())));
          y0 = std::min(y0, static_cast<int>(std::floor(uv->y())));
          x1 = std::max(x1, static_cast<int>(std::ceil(uv->x())));
          y1 = std::max(y1, static_cast<int>(std::ceil(uv->y())));
        }
      }
      if (any) v.face_box = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1) & head_box;
    }
  }
  return v;
}

void MakeObjectViews(const cv::Mat& object_id, int camera, std::vector<ObjectTruth>* objects) {
  assert(object_id.type() == CV_8U);
  // One pass for every id: per label value, count and extent.
  std::array<int, 256> count{};
  std::array<int, 256> x0, y0, x1, y1;
  x0.fill(object_id.cols);
  y0.fill(object_id.rows);
  x1.fill(-1);
  y1.fill(-1);
  for (int y = 0; y < object_id.rows; ++y) {
    const std::uint8_t* row = object_id.ptr<std::uint8_t>(y);
    for (int x = 0; x < object_id.cols; ++x) {
      const int id = row[x];
      if (id == 0) continue;
      ++count[id];
      x0[id] = std::min(x0[id], x);
      x1[id] = std::max(x1[id], x);
      y0[id] = std::min(y0[id], y);
      y1[id] = std::max(y1[id], y);
    }
  }
  for (ObjectTruth& o : *objects) {
    assert(o.object_id > 0 && o.object_id < 256);
    assert(camera >= 0 && camera < static_cast<int>(o.views.size()));
    ObjectView& v = o.views[static_cast<std::size_t>(camera)];
    const int id = o.object_id;
    v.visible_pixels = count[id];
    v.box = count[id] > 0 ? cv::Rect(x0[id], y0[id], x1[id] - x0[id] + 1, y1[id] - y0[id] + 1) : cv::Rect();
  }
}

}  // namespace posebench::sim
