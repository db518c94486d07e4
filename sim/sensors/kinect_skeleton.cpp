#include "sim/sensors/kinect_skeleton.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "algorithms/common/rotation.h"

namespace posebench::sim {

using common::EndSite;
using common::Index;
using common::Joint;
using common::NiteJoint;

namespace {

bool Fail(std::string* error, const char* message) {
  if (error) *error = message;
  return false;
}

int SecondsToFrames(double seconds, double fps) {
  return static_cast<int>(std::lround(seconds * fps));
}

constexpr std::array<std::pair<NiteJoint, NiteJoint>, 6> kLeftRight = {{
    {NiteJoint::kLeftShoulder, NiteJoint::kRightShoulder},
    {NiteJoint::kLeftElbow, NiteJoint::kRightElbow},
    {NiteJoint::kLeftHand, NiteJoint::kRightHand},
    {NiteJoint::kLeftHip, NiteJoint::kRightHip},
    {NiteJoint::kLeftKnee, NiteJoint::kRightKnee},
    {NiteJoint::kLeftFoot, NiteJoint::kRightFoot},
}};

}  // namespace

bool KinectSkeletonOptions::IsValid(std::string* error) const {
  const auto fraction = [](double v) { return v >= 0.0 && v <= 1.0; };
  if (!fraction(head_fraction) || !fraction(hand_fraction)) {
    return Fail(error, "head_fraction and hand_fraction must be in [0, 1]");
  }
  if (!(min_range_m >= 0.0) || !(max_range_m > min_range_m)) {
    return Fail(error, "need 0 <= min_range_m < max_range_m");
  }
  if (!(acquisition_s >= 0.0) || !(registration_interval_s > 0.0) || !(lost_after_s >= 0.0)) {
    return Fail(error, "need acquisition_s >= 0, registration_interval_s > 0, lost_after_s >= 0");
  }
  if (!fraction(registration_success_probability) || !fraction(unregistrable_probability)) {
    return Fail(error,
                "registration_success_probability and unregistrable_probability must be in [0, 1]");
  }
  if (lag_frames < 0) return Fail(error, "lag_frames must be >= 0");
  if (!std::isfinite(surface_bias_m) || !(correlated_sigma_m >= 0.0) ||
      !(white_sigma_m >= 0.0) || !(depth_sigma_scale >= 0.0) || !(inferred_error_scale >= 1.0) ||
      !std::isfinite(correlated_sigma_m) || !std::isfinite(white_sigma_m) ||
      !std::isfinite(depth_sigma_scale) || !std::isfinite(inferred_error_scale)) {
    return Fail(error,
                "need finite surface_bias_m, correlated_sigma_m >= 0, white_sigma_m >= 0, "
                "depth_sigma_scale >= 0 and inferred_error_scale >= 1");
  }
  if (!(correlated_time_s > 0.0)) return Fail(error, "correlated_time_s must be > 0");
  if (!(side_on_yaw_deg >= 0.0) || !(far_arm_lost_yaw_deg >= side_on_yaw_deg) ||
      !(back_facing_yaw_deg >= far_arm_lost_yaw_deg) || !(back_facing_yaw_deg <= 180.0)) {
    return Fail(error,
                "need 0 <= side_on_yaw_deg <= far_arm_lost_yaw_deg <= back_facing_yaw_deg <= 180");
  }
  return true;
}

std::vector<common::OptionField> KinectSkeletonOptions::Fields() {
  return {
      {"head_fraction", "fraction", "head joint from skullbase (0) to the skull top (1)",
       &head_fraction},
      {"hand_fraction", "fraction", "hand joint from the wrist (0) to the hand tip (1)",
       &hand_fraction},
      {"min_range_m", "m", "nearest torso z-depth that is tracked", &min_range_m},
      {"max_range_m", "m", "farthest torso z-depth that is tracked", &max_range_m},
      {"acquisition_s", "s", "continuous trackable time before the first registration try",
       &acquisition_s},
      {"registration_interval_s", "s", "time between registration tries",
       &registration_interval_s},
      {"registration_success_probability", "probability", "chance that one try registers",
       &registration_success_probability},
      {"unregistrable_probability", "probability",
       "chance that a trackable stretch is never registered", &unregistrable_probability},
      {"lost_after_s", "s", "untrackable time after which the track and user id are lost",
       &lost_after_s},
      {"lag_frames", "frames", "the skeleton is the body of this many frames earlier",
       &lag_frames},
      {"surface_bias_m", "m", "pull of every joint towards the camera along its ray",
       &surface_bias_m},
      {"correlated_sigma_m", "m", "temporally correlated jitter per joint and axis",
       &correlated_sigma_m},
      {"correlated_time_s", "s", "knot spacing (correlation time) of the correlated jitter",
       &correlated_time_s},
      {"depth_sigma_scale", "factor", "correlated jitter along the camera ray, relative",
       &depth_sigma_scale},
      {"white_sigma_m", "m", "white jitter per joint and axis", &white_sigma_m},
      {"inferred_error_scale", "factor", "jitter factor for inferred (0.5) joints",
       &inferred_error_scale},
      {"side_on_yaw_deg", "deg", "|torso yaw| beyond which the far arm is inferred",
       &side_on_yaw_deg},
      {"far_arm_lost_yaw_deg", "deg", "|torso yaw| beyond which the far arm is lost",
       &far_arm_lost_yaw_deg},
      {"back_facing_yaw_deg", "deg", "|torso yaw| beyond which left and right are swapped",
       &back_facing_yaw_deg},
  };
}

std::array<Eigen::Vector3d, common::kNumNiteJoints> NiteJointsFromBody(
    const BodySample& body, const KinectSkeletonOptions& options) {
  const auto joint = [&](Joint j) -> const Eigen::Vector3d& { return body.joints_camera_m[Index(j)]; };
  const auto site = [&](EndSite e) -> const Eigen::Vector3d& {
    return body.end_sites_camera_m[Index(e)];
  };
  std::array<Eigen::Vector3d, common::kNumNiteJoints> n;
  const auto set = [&](NiteJoint j, const Eigen::Vector3d& p) { n[Index(j)] = p; };
  const Eigen::Vector3d neck = 0.5 * (joint(Joint::kLShoulder) + joint(Joint::kRShoulder));
  set(NiteJoint::kHead, joint(Joint::kSkullbase) +
                            options.head_fraction * (site(EndSite::kSkullTop) - joint(Joint::kSkullbase)));
  set(NiteJoint::kNeck, neck);
  set(NiteJoint::kTorso, 0.5 * (neck + joint(Joint::kHumanoidRoot)));
  set(NiteJoint::kLeftShoulder, joint(Joint::kLShoulder));
  set(NiteJoint::kLeftElbow, joint(Joint::kLElbow));
  set(NiteJoint::kLeftHand, joint(Joint::kLWrist) + options.hand_fraction *
                                                        (site(EndSite::kLHandTip) - joint(Joint::kLWrist)));
  set(NiteJoint::kRightShoulder, joint(Joint::kRShoulder));
  set(NiteJoint::kRightElbow, joint(Joint::kRElbow));
  set(NiteJoint::kRightHand, joint(Joint::kRWrist) + options.hand_fraction *
                                                         (site(EndSite::kRHandTip) - joint(Joint::kRWrist)));
  set(NiteJoint::kLeftHip, joint(Joint::kLHip));
  set(NiteJoint::kLeftKnee, joint(Joint::kLKnee));
  set(NiteJoint::kLeftFoot, joint(Joint::kLAnkle));
  set(NiteJoint::kRightHip, joint(Joint::kRHip));
  set(NiteJoint::kRightKnee, joint(Joint::kRKnee));
  set(NiteJoint::kRightFoot, joint(Joint::kRAnkle));
  return n;
}

KinectSkeletonModel::KinectSkeletonModel(const KinectSkeletonOptions& options) : options_(options) {
  assert(options_.IsValid(nullptr));
}

void KinectSkeletonModel::ResetMemoIfChanged(const DetectorFrame& frame) {
  const int people = frame.bodies->NumPeople();
  if (frame.seed == memo_seed_ && frame.camera_index == memo_camera_ && people == memo_people_ &&
      frame.fps == memo_fps_) {
    return;
  }
  states_.clear();
  memo_seed_ = frame.seed;
  memo_camera_ = frame.camera_index;
  memo_people_ = people;
  memo_fps_ = frame.fps;
}

bool KinectSkeletonModel::Trackable(const DetectorFrame& frame, int person, int frame_index) const {
  const BodySample body = frame.bodies->Sample(person, frame_index);
  const Eigen::Vector3d torso = NiteJointsFromBody(body, options_)[Index(NiteJoint::kTorso)];
  if (!(torso.z() >= options_.min_range_m) || !(torso.z() <= options_.max_range_m)) return false;
  const auto uv = common::Project(frame.model, torso);
  if (!uv) return false;
  const long px = std::lround(uv->x()), py = std::lround(uv->y());
  return px >= 0 && py >= 0 && px < common::Width(frame.model) && py < common::Height(frame.model);
}

KinectSkeletonModel::FrameState KinectSkeletonModel::Step(const DetectorFrame& frame,
                                                          const FrameState& previous,
                                                          int f) const {
  const int acquisition_frames = SecondsToFrames(options_.acquisition_s, frame.fps);
  const int interval_frames =
      std::max(1, SecondsToFrames(options_.registration_interval_s, frame.fps));
  FrameState next;
  next.next_user_id = previous.next_user_id;
  next.people.resize(previous.people.size());
  for (int p = 0; p < static_cast<int>(previous.people.size()); ++p) {
    const PersonState& before = previous.people[p];
    PersonState& now = next.people[p];
    const bool registered = before.phase == Phase::kTracked || before.phase == Phase::kHeld;
    if (!Trackable(frame, p, f)) {
      if (registered) {
        now = before;
        now.gap_frames = before.phase == Phase::kHeld ? before.gap_frames + 1 : 1;
        now.phase = now.gap_frames / frame.fps < options_.lost_after_s ? Phase::kHeld : Phase::kAbsent;
        if (now.phase == Phase::kAbsent) now = PersonState{};
      } else {
        now = PersonState{};
      }
      continue;
    }
    if (registered) {
      now = before;
      now.phase = Phase::kTracked;
      now.gap_frames = 0;
      continue;
    }
    if (before.phase == Phase::kAcquiring) {
      now = before;
    } else {
      now.phase = Phase::kAcquiring;
      now.episode_start = f;
      common::Random episode =
          DetectorRandom(frame.seed, "kinect_skeleton.episode", frame.camera_index, p, f);
      now.unregistrable = episode.Uniform() < options_.unregistrable_probability;
    }
    const int elapsed = f - now.episode_start;
    if (now.unregistrable || elapsed < acquisition_frames ||
        (elapsed - acquisition_frames) % interval_frames != 0) {
      continue;
    }
    common::Random attempt =
        DetectorRandom(frame.seed, "kinect_skeleton.registration", frame.camera_index, p, f);
    if (attempt.Uniform() < options_.registration_success_probability) {
      now.phase = Phase::kTracked;
      now.user_id = next.next_user_id++;
    }
  }
  return next;
}

common::SkeletonDetection KinectSkeletonModel::MakeSkeleton(const DetectorFrame& frame, int p,
                                                            int user_id) const {
  const int f = frame.frame_index;
  const BodySample now = frame.bodies->Sample(p, f);
  const BodySample then = options_.lag_frames == 0
                              ? now
                              : frame.bodies->Sample(p, std::max(0, f - options_.lag_frames));
  const auto truth_now = NiteJointsFromBody(now, options_);
  const auto truth_then = NiteJointsFromBody(then, options_);

  // Correlated jitter: unit-variance value noise between the knots around time t.
  const double knot_time = f / frame.fps / options_.correlated_time_s;
  const double knot = std::floor(knot_time);
  const double w = knot_time - knot;
  const auto k = static_cast<std::int64_t>(knot);
  common::Random knot_a = DetectorRandom(frame.seed, "kinect_skeleton.jitter", frame.camera_index, p, k);
  common::Random knot_b =
      DetectorRandom(frame.seed, "kinect_skeleton.jitter", frame.camera_index, p, k + 1);
  common::Random white = DetectorRandom(frame.seed, "kinect_skeleton.white", frame.camera_index, p, f);

  const double yaw_deg = std::abs(common::RadToDeg(common::WrapAngle(now.torso_yaw_rad)));
  const bool back_facing = yaw_deg > options_.back_facing_yaw_deg;
  // yaw > 0: turned to their own left, so their left side is the far one.
  const bool far_is_left = common::WrapAngle(now.torso_yaw_rad) > 0.0;
  const NiteJoint far_shoulder = far_is_left ? NiteJoint::kLeftShoulder : NiteJoint::kRightShoulder;
  const NiteJoint far_elbow = far_is_left ? NiteJoint::kLeftElbow : NiteJoint::kRightElbow;
  const NiteJoint far_hand = far_is_left ? NiteJoint::kLeftHand : NiteJoint::kRightHand;
  const bool arm_inferred = !back_facing && yaw_deg > options_.side_on_yaw_deg;
  const bool arm_lost = !back_facing && yaw_deg > options_.far_arm_lost_yaw_deg;

  common::SkeletonDetection s;
  s.user_id = user_id;
  for (int j = 0; j < common::kNumNiteJoints; ++j) {
    Eigen::Vector3d correlated, noise;
    for (int a = 0; a < 3; ++a) {
      const double ka = knot_a.Normal(), kb = knot_b.Normal();
      correlated[a] = options_.correlated_sigma_m * BlendKnots(ka, kb, w);
      noise[a] = options_.white_sigma_m * white.Normal();
    }
    const Eigen::Vector3d& truth = truth_then[j];
    const double distance = truth.norm();
    const Eigen::Vector3d ray = distance > 1e-9 ? Eigen::Vector3d(truth / distance) : Eigen::Vector3d::UnitZ();
    correlated += (options_.depth_sigma_scale - 1.0) * correlated.dot(ray) * ray;

    double confidence = 1.0;
    double scale = 1.0;
    const PointView view = ViewPoint(frame, p, truth_now[j]);
    if (view.visibility == PointVisibility::kOutOfImage) {
      confidence = 0.0;
    } else if (view.visibility == PointVisibility::kHidden) {
      confidence = 0.5;
      scale = options_.inferred_error_scale;
    }
    const auto joint = static_cast<NiteJoint>(j);
    if ((joint == far_elbow || joint == far_hand) && arm_inferred) {
      confidence = std::min(confidence, arm_lost ? 0.0 : 0.5);
      scale = options_.inferred_error_scale;
    }
    if (joint == far_shoulder && arm_lost) {
      confidence = std::min(confidence, 0.5);
      scale = options_.inferred_error_scale;
    }
    s.joints_camera_m[j] = truth - options_.surface_bias_m * ray + scale * (correlated + noise);
    s.confidence[j] = confidence;
  }
  if (back_facing) {
    for (const auto& [l, r] : kLeftRight) {
      std::swap(s.joints_camera_m[Index(l)], s.joints_camera_m[Index(r)]);
      std::swap(s.confidence[Index(l)], s.confidence[Index(r)]);
    }
  }
  return s;
}

std::vector<common::SkeletonDetection> KinectSkeletonModel::Detect(const DetectorFrame& frame) {
  assert(frame.bodies != nullptr && frame.fps > 0.0 && frame.frame_index >= 0);
  ResetMemoIfChanged(frame);
  const int people = frame.bodies->NumPeople();
  while (static_cast<int>(states_.size()) <= frame.frame_index) {
    const int f = static_cast<int>(states_.size());
    FrameState before;
    if (f == 0) {
      before.people.resize(people);
    } else {
      before = states_.back();
    }
    states_.push_back(Step(frame, before, f));
  }
  std::vector<common::SkeletonDetection> detections;
  const FrameState& state = states_[frame.frame_index];
  for (int p = 0; p < people; ++p) {
    if (state.people[p].phase != Phase::kTracked) continue;
    detections.push_back(MakeSkeleton(frame, p, state.people[p].user_id));
  }
  return detections;
}

}  // namespace posebench::sim
