#include "sim/sensors/openpose_body25.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "algorithms/common/rotation.h"

namespace posebench::sim {

using common::Body25;
using common::EndSite;
using common::Index;
using common::Joint;

namespace {

bool Fail(std::string* error, const char* message) {
  if (error) *error = message;
  return false;
}

constexpr std::array<std::pair<Body25, Body25>, 11> kLeftRight = {{
    {Body25::kLShoulder, Body25::kRShoulder},
    {Body25::kLElbow, Body25::kRElbow},
    {Body25::kLWrist, Body25::kRWrist},
    {Body25::kLHip, Body25::kRHip},
    {Body25::kLKnee, Body25::kRKnee},
    {Body25::kLAnkle, Body25::kRAnkle},
    {Body25::kLEye, Body25::kREye},
    {Body25::kLEar, Body25::kREar},
    {Body25::kLBigToe, Body25::kRBigToe},
    {Body25::kLSmallToe, Body25::kRSmallToe},
    {Body25::kLHeel, Body25::kRHeel},
}};

// A frontal standing person in a unit box (u right, v down, both in [0, 1]), for false people:
// the person's right side is on the image's left.
constexpr std::array<std::array<double, 2>, common::kNumBody25> kStandingTemplate = {{
    {0.50, 0.06},  // Nose
    {0.50, 0.17},  // Neck
    {0.33, 0.18},  // RShoulder
    {0.28, 0.35},  // RElbow
    {0.26, 0.50},  // RWrist
    {0.67, 0.18},  // LShoulder
    {0.72, 0.35},  // LElbow
    {0.74, 0.50},  // LWrist
    {0.50, 0.50},  // MidHip
    {0.42, 0.50},  // RHip
    {0.42, 0.72},  // RKnee
    {0.42, 0.93},  // RAnkle
    {0.58, 0.50},  // LHip
    {0.58, 0.72},  // LKnee
    {0.58, 0.93},  // LAnkle
    {0.47, 0.04},  // REye
    {0.53, 0.04},  // LEye
    {0.44, 0.05},  // REar
    {0.56, 0.05},  // LEar
    {0.60, 0.98},  // LBigToe
    {0.63, 0.97},  // LSmallToe
    {0.57, 0.95},  // LHeel
    {0.40, 0.98},  // RBigToe
    {0.37, 0.97},  // RSmallToe
    {0.43, 0.95},  // RHeel
}};

double AngleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = a.normalized().dot(b.normalized());
  return common::RadToDeg(std::acos(std::clamp(c, -1.0, 1.0)));
}

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

bool OpenPoseBody25Options::IsValid(std::string* error) const {
  const auto probability = [](double v) { return v >= 0.0 && v <= 1.0; };
  if (!(min_person_size_px >= 0.0) || !std::isfinite(min_person_size_px)) {
    return Fail(error, "min_person_size_px must be finite and >= 0");
  }
  if (min_keypoints < 1 || min_keypoints > common::kNumBody25) {
    return Fail(error, "min_keypoints must be in [1, 25]");
  }
  if (!(noise_floor_px >= 0.0) || !(noise_fraction_of_size >= 0.0) ||
      !std::isfinite(noise_floor_px) || !std::isfinite(noise_fraction_of_size)) {
    return Fail(error, "noise_floor_px and noise_fraction_of_size must be finite and >= 0");
  }
  if (!(min_confidence > 0.0) || !(max_confidence >= min_confidence) || !(max_confidence <= 1.0)) {
    return Fail(error, "need 0 < min_confidence <= max_confidence <= 1");
  }
  if (!(self_hidden_confidence_scale > 0.0) || !(self_hidden_confidence_scale <= 1.0)) {
    return Fail(error, "self_hidden_confidence_scale must be in (0, 1]");
  }
  if (!(face_hidden_angle_deg >= 0.0) || !(face_hidden_angle_deg <= 180.0) ||
      !(ear_hidden_angle_deg >= 0.0) || !(ear_hidden_angle_deg <= 180.0)) {
    return Fail(error, "face_hidden_angle_deg and ear_hidden_angle_deg must be in [0, 180]");
  }
  if (!probability(swap_probability_frontal) || !probability(swap_probability_side_on) ||
      !probability(swap_probability_back_facing)) {
    return Fail(error, "swap probabilities must be in [0, 1]");
  }
  if (!(side_on_yaw_deg >= 0.0) || !(back_facing_yaw_deg >= side_on_yaw_deg) ||
      !(back_facing_yaw_deg <= 180.0)) {
    return Fail(error, "need 0 <= side_on_yaw_deg <= back_facing_yaw_deg <= 180");
  }
  if (!(clutter_min_height_m >= 0.0) || !(clutter_max_height_m >= clutter_min_height_m) ||
      !(clutter_min_width_m >= 0.0) || !(clutter_max_width_m >= clutter_min_width_m) ||
      !std::isfinite(clutter_max_height_m) || !std::isfinite(clutter_max_width_m)) {
    return Fail(error, "clutter size ranges need 0 <= min <= max, finite");
  }
  if (!probability(false_person_probability) || !probability(false_keypoint_fraction)) {
    return Fail(error, "false_person_probability and false_keypoint_fraction must be in [0, 1]");
  }
  if (!(false_person_time_s > 0.0) || !std::isfinite(false_person_time_s)) {
    return Fail(error, "false_person_time_s must be > 0");
  }
  if (!(false_min_confidence > 0.0) || !(false_max_confidence >= false_min_confidence) ||
      !(false_max_confidence <= 1.0)) {
    return Fail(error, "need 0 < false_min_confidence <= false_max_confidence <= 1");
  }
  return true;
}

std::vector<common::OptionField> OpenPoseBody25Options::Fields() {
  return {
      {"min_person_size_px", "px", "people smaller than this in the image are missed",
       &min_person_size_px},
      {"min_keypoints", "", "people with fewer detected keypoints are missed", &min_keypoints},
      {"noise_floor_px", "px", "pixel noise sigma that remains for a large person",
       &noise_floor_px},
      {"noise_fraction_of_size", "fraction of person size", "pixel noise sigma per pixel of size",
       &noise_fraction_of_size},
      {"min_confidence", "", "lowest confidence of a visible keypoint", &min_confidence},
      {"max_confidence", "", "highest confidence of a visible keypoint", &max_confidence},
      {"self_hidden_confidence_scale", "factor", "confidence factor for self-occluded keypoints",
       &self_hidden_confidence_scale},
      {"face_hidden_angle_deg", "deg", "face turned further away than this: no nose and eyes",
       &face_hidden_angle_deg},
      {"ear_hidden_angle_deg", "deg", "ear pointing further away than this: missing",
       &ear_hidden_angle_deg},
      {"swap_probability_frontal", "probability", "left/right swap chance per frame, frontal",
       &swap_probability_frontal},
      {"swap_probability_side_on", "probability", "left/right swap chance per frame, side-on",
       &swap_probability_side_on},
      {"swap_probability_back_facing", "probability",
       "left/right swap chance per frame, back-facing", &swap_probability_back_facing},
      {"side_on_yaw_deg", "deg", "|torso yaw| beyond which a person is side-on", &side_on_yaw_deg},
      {"back_facing_yaw_deg", "deg", "|torso yaw| beyond which a person is back-facing",
       &back_facing_yaw_deg},
      {"clutter_min_height_m", "m", "lowest person-like clutter", &clutter_min_height_m},
      {"clutter_max_height_m", "m", "highest person-like clutter", &clutter_max_height_m},
      {"clutter_min_width_m", "m", "narrowest person-like clutter", &clutter_min_width_m},
      {"clutter_max_width_m", "m", "widest person-like clutter", &clutter_max_width_m},
      {"false_person_probability", "probability", "fraction of time clutter is seen as a person",
       &false_person_probability},
      {"false_person_time_s", "s", "correlation time of the false-person process",
       &false_person_time_s},
      {"false_keypoint_fraction", "fraction", "share of a false person's keypoints given",
       &false_keypoint_fraction},
      {"false_min_confidence", "", "lowest confidence of a false person's keypoint",
       &false_min_confidence},
      {"false_max_confidence", "", "highest confidence of a false person's keypoint",
       &false_max_confidence},
  };
}

std::array<Eigen::Vector3d, common::kNumBody25> Body25FromBody(const BodySample& body) {
  const auto joint = [&](Joint j) -> const Eigen::Vector3d& { return body.joints_camera_m[Index(j)]; };
  const auto site = [&](EndSite e) -> const Eigen::Vector3d& {
    return body.end_sites_camera_m[Index(e)];
  };
  std::array<Eigen::Vector3d, common::kNumBody25> k;
  const auto set = [&](Body25 b, const Eigen::Vector3d& p) { k[Index(b)] = p; };
  const Eigen::Vector3d& skullbase = joint(Joint::kSkullbase);
  const double h = (site(EndSite::kSkullTop) - skullbase).norm();
  const auto head = [&](double left, double up, double forward) -> Eigen::Vector3d {
    return skullbase + body.R_camera_head * Eigen::Vector3d(left * h, up * h, forward * h);
  };
  set(Body25::kNose, head(0.0, 0.13, 0.50));
  set(Body25::kLEye, head(0.16, 0.40, 0.42));
  set(Body25::kREye, head(-0.16, 0.40, 0.42));
  set(Body25::kLEar, head(0.38, 0.30, 0.0));
  set(Body25::kREar, head(-0.38, 0.30, 0.0));
  set(Body25::kNeck, 0.5 * (joint(Joint::kLShoulder) + joint(Joint::kRShoulder)));
  set(Body25::kMidHip, 0.5 * (joint(Joint::kLHip) + joint(Joint::kRHip)));
  set(Body25::kLShoulder, joint(Joint::kLShoulder));
  set(Body25::kLElbow, joint(Joint::kLElbow));
  set(Body25::kLWrist, joint(Joint::kLWrist));
  set(Body25::kRShoulder, joint(Joint::kRShoulder));
  set(Body25::kRElbow, joint(Joint::kRElbow));
  set(Body25::kRWrist, joint(Joint::kRWrist));
  set(Body25::kLHip, joint(Joint::kLHip));
  set(Body25::kLKnee, joint(Joint::kLKnee));
  set(Body25::kLAnkle, joint(Joint::kLAnkle));
  set(Body25::kRHip, joint(Joint::kRHip));
  set(Body25::kRKnee, joint(Joint::kRKnee));
  set(Body25::kRAnkle, joint(Joint::kRAnkle));
  set(Body25::kLHeel, site(EndSite::kLHeel));
  set(Body25::kRHeel, site(EndSite::kRHeel));
  const Eigen::Vector3d up = body.R_camera_torso.col(1);
  const auto foot = [&](EndSite toe, EndSite heel, double lateral_sign, Body25 big, Body25 small) {
    Eigen::Vector3d forward = site(toe) - site(heel);
    forward -= forward.dot(up) * up;
    if (forward.norm() < 1e-9) forward = body.R_camera_torso.col(2);
    forward.normalize();
    const Eigen::Vector3d lateral = lateral_sign * up.cross(forward).normalized();
    set(big, site(toe) - 0.02 * lateral);
    set(small, site(toe) + 0.035 * lateral - 0.02 * forward);
  };
  // up x forward is the person's left: lateral for the left foot, medial for the right.
  foot(EndSite::kLToe, EndSite::kLHeel, 1.0, Body25::kLBigToe, Body25::kLSmallToe);
  foot(EndSite::kRToe, EndSite::kRHeel, -1.0, Body25::kRBigToe, Body25::kRSmallToe);
  return k;
}

OpenPoseBody25Model::OpenPoseBody25Model(const OpenPoseBody25Options& options)
    : options_(options) {
  assert(options_.IsValid(nullptr));
}

bool OpenPoseBody25Model::DetectPerson(const DetectorFrame& frame, int p,
                                       common::KeypointDetection* out) const {
  const int f = frame.frame_index;
  const BodySample body = frame.bodies->Sample(p, f);
  const auto points = Body25FromBody(body);

  // Size from every keypoint that projects, in the image or not.
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  int projected = 0;
  for (const Eigen::Vector3d& point : points) {
    const auto uv = common::Project(frame.model, point);
    if (!uv) continue;
    lo = lo.cwiseMin(*uv);
    hi = hi.cwiseMax(*uv);
    ++projected;
  }
  if (projected < 2) return false;
  const double size_px = (hi - lo).maxCoeff();
  if (size_px < options_.min_person_size_px) return false;
  const double sigma_px = options_.noise_floor_px + options_.noise_fraction_of_size * size_px;

  // Face and ears: turned away from the camera means missing, whatever the depth says.
  const Eigen::Vector3d to_camera = -body.joints_camera_m[Index(Joint::kSkullbase)];
  const bool face_hidden =
      AngleBetweenDeg(body.R_camera_head.col(2), to_camera) > options_.face_hidden_angle_deg;
  const bool left_ear_hidden =
      AngleBetweenDeg(body.R_camera_head.col(0), to_camera) > options_.ear_hidden_angle_deg;
  const bool right_ear_hidden =
      AngleBetweenDeg(-body.R_camera_head.col(0), to_camera) > options_.ear_hidden_angle_deg;

  common::Random random = DetectorRandom(frame.seed, "openpose_body25", frame.camera_index, p, f);
  common::KeypointDetection d;
  int found = 0;
  for (int k = 0; k < common::kNumBody25; ++k) {
    // Always the same draws per keypoint, so that one keypoint's fate never shifts another's.
    const double nx = random.Normal(), ny = random.Normal();
    const double c = random.Uniform(options_.min_confidence, options_.max_confidence);
    const auto kp = static_cast<Body25>(k);
    const PointView view = ViewPoint(frame, p, points[k]);
    bool missing = view.visibility == PointVisibility::kOutOfImage ||
                   view.visibility == PointVisibility::kHidden;
    if (kp == Body25::kNose || kp == Body25::kLEye || kp == Body25::kREye) missing |= face_hidden;
    if (kp == Body25::kLEar) missing |= left_ear_hidden;
    if (kp == Body25::kREar) missing |= right_ear_hidden;
    if (missing) {
      d.keypoints_px[k] = Eigen::Vector2d::Zero();
      d.confidence[k] = 0.0;
      continue;
    }
    const bool self_hidden = view.visibility == PointVisibility::kSelfHidden;
    const double sigma = self_hidden ? 2.0 * sigma_px : sigma_px;
    d.keypoints_px[k] = view.pixel_px + sigma * Eigen::Vector2d(nx, ny);
    d.confidence[k] = self_hidden ? c * options_.self_hidden_confidence_scale : c;
    ++found;
  }
  if (found < options_.min_keypoints) return false;

  const double yaw_deg = std::abs(common::RadToDeg(common::WrapAngle(body.torso_yaw_rad)));
  const double swap_probability = yaw_deg > options_.back_facing_yaw_deg
                                      ? options_.swap_probability_back_facing
                                  : yaw_deg > options_.side_on_yaw_deg
                                      ? options_.swap_probability_side_on
                                      : options_.swap_probability_frontal;
  if (random.Uniform() < swap_probability) {
    for (const auto& [l, r] : kLeftRight) {
      std::swap(d.keypoints_px[Index(l)], d.keypoints_px[Index(r)]);
      std::swap(d.confidence[Index(l)], d.confidence[Index(r)]);
    }
  }
  *out = d;
  return true;
}

bool OpenPoseBody25Model::DetectFalsePerson(const DetectorFrame& frame, const ClutterBox& box,
                                            common::KeypointDetection* out) const {
  const Eigen::Vector3d extent = box.max_world_m - box.min_world_m;
  const double width = std::max(extent.x(), extent.z());
  if (!(extent.y() >= options_.clutter_min_height_m && extent.y() <= options_.clutter_max_height_m &&
        width >= options_.clutter_min_width_m && width <= options_.clutter_max_width_m)) {
    return false;
  }
  // The temporally correlated presence: stationary value noise, thresholded so that it is
  // above the threshold false_person_probability of the time.
  const double knot_time = frame.frame_index / frame.fps / options_.false_person_time_s;
  const double knot = std::floor(knot_time);
  const auto k = static_cast<std::int64_t>(knot);
  const double a = DetectorRandom(frame.seed, "openpose_body25.clutter", frame.camera_index,
                                  box.prop_index, k).Normal();
  const double b = DetectorRandom(frame.seed, "openpose_body25.clutter", frame.camera_index,
                                  box.prop_index, k + 1).Normal();
  if (!(NormalCdf(BlendKnots(a, b, knot_time - knot)) < options_.false_person_probability)) {
    return false;
  }

  // The projected box, clipped to the image; every corner must project.
  const Eigen::Isometry3d T_camera_world = frame.T_world_camera.inverse();
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d world((corner & 1) ? box.max_world_m.x() : box.min_world_m.x(),
                                (corner & 2) ? box.max_world_m.y() : box.min_world_m.y(),
                                (corner & 4) ? box.max_world_m.z() : box.min_world_m.z());
    const auto uv = common::Project(frame.model, T_camera_world * world);
    if (!uv) return false;
    lo = lo.cwiseMin(*uv);
    hi = hi.cwiseMax(*uv);
  }
  const double w = common::Width(frame.model), h = common::Height(frame.model);
  lo = lo.cwiseMax(Eigen::Vector2d(-0.5, -0.5));
  hi = hi.cwiseMin(Eigen::Vector2d(w - 0.5, h - 0.5));
  const Eigen::Vector2d size = hi - lo;
  if (!(size.x() > 0.0) || !(size.y() >= options_.min_person_size_px)) return false;

  common::Random random = DetectorRandom(frame.seed, "openpose_body25.false_person",
                                         frame.camera_index, box.prop_index, frame.frame_index);
  const double sigma_px = options_.noise_floor_px + options_.noise_fraction_of_size * size.y();
  common::KeypointDetection d;
  int found = 0;
  for (int i = 0; i < common::kNumBody25; ++i) {
    const bool keep = random.Uniform() < options_.false_keypoint_fraction;
    const double nx = random.Normal(), ny = random.Normal();
    const double c = random.Uniform(options_.false_min_confidence, options_.false_max_confidence);
    if (!keep) continue;
    const Eigen::Vector2d uv =
        lo + Eigen::Vector2d(kStandingTemplate[i][0] * size.x(), kStandingTemplate[i][1] * size.y()) +
        sigma_px * Eigen::Vector2d(nx, ny);
    d.keypoints_px[i] = uv.cwiseMax(Eigen::Vector2d::Zero()).cwiseMin(Eigen::Vector2d(w - 1, h - 1));
    d.confidence[i] = c;
    ++found;
  }
  if (found < options_.min_keypoints) return false;
  *out = d;
  return true;
}

std::vector<common::KeypointDetection> OpenPoseBody25Model::Detect(const DetectorFrame& frame) const {
  assert(frame.bodies != nullptr && frame.fps > 0.0 && frame.frame_index >= 0);
  std::vector<common::KeypointDetection> detections;
  common::KeypointDetection d;
  for (int p = 0; p < frame.bodies->NumPeople(); ++p) {
    if (DetectPerson(frame, p, &d)) detections.push_back(d);
  }
  for (const ClutterBox& box : frame.clutter) {
    if (DetectFalsePerson(frame, box, &d)) detections.push_back(d);
  }
  return detections;
}

}  // namespace posebench::sim
