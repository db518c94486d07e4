// The Kinect v1 skeleton tracker (OpenNI / NiTE, 15 joints) as a sensor of the world.
//
// NiTE is not run: its output is made from the true body (sim::BodyHistory) through the error
// model below, so that an estimator that starts from a NiTE skeleton (paper 001's initialiser,
// paper 000's OpenNI comparison) sees what NiTE would have given, and never the truth itself.
//
// The error model, each part set by KinectSkeletonOptions:
//  - Joints. NiteJointsFromBody: the 15 NiTE joints placed on the true skeleton (see there).
//  - Lag. The skeleton is the body of lag_frames frames earlier (NiTE's temporal filtering).
//  - Surface bias. Every joint is pulled towards the camera along its ray by surface_bias_m:
//    Shotton et al. (CVPR 2011) propose joints from surface pixels pushed back into the body by
//    a learned offset, and some of the offset remains.
//  - Jitter. Per joint and axis, temporally correlated value noise (knots every
//    correlated_time_s, so frame f needs no earlier frame) with correlated_sigma_m, its
//    component along the camera ray scaled by depth_sigma_scale, plus white noise white_sigma_m.
//  - Confidence (NiTE's 0 / 0.5 / 1). A joint hidden behind another person or a prop at its
//    pixel (sim::ViewPoint, the ground truth's occlusion test) is inferred: 0.5, its jitter
//    times inferred_error_scale. Its own body hiding it does not count (NiTE's per-pixel body
//    part classification infers self-occluded parts from the silhouette), except for the
//    side-on rule. A joint outside the image gets 0.
//  - Side-on people. Beyond side_on_yaw_deg of torso yaw the far-side elbow and hand are
//    inferred (0.5, larger error); beyond far_arm_lost_yaw_deg they are lost (0) and the far
//    shoulder is inferred. The far side is the person's left for yaw > 0 (turned to their own
//    left, their right side faces the camera).
//  - Back-facing people (|yaw| > back_facing_yaw_deg). NiTE assumes a frontal user: left and
//    right are swapped, so the skeleton looks as if it faced the camera.
//  - Tracking. A person is trackable in a frame when NiTE's torso joint is within
//    [min_range_m, max_range_m] of z-depth and projects into the image. No skeleton is given
//    for an untrackable frame. A person must be trackable continuously for acquisition_s
//    before NiTE tries to register them; it then tries every registration_interval_s, each
//    try succeeding with registration_success_probability, unless the whole episode (one
//    continuous trackable stretch) was drawn unregistrable (unregistrable_probability). A
//    registered user keeps their user_id through gaps shorter than lost_after_s; a longer gap
//    ends the track, and the next registration gives a new user_id. User ids count from 1 in
//    the order of registration (frame, then person index).
//
// Determinism. Detect's output for frame f is a pure function of (frame.seed,
// frame.camera_index, f), the options and the BodyHistory: every random draw comes from a
// sim::DetectorRandom stream keyed by (seed, name, camera, person, frame or knot), and the
// tracking state of frame f is the result of scanning frames 0..f, which the model memoises
// (so that consecutive calls cost O(1) each) without letting the call order change anything.
//
// Frames: positions in the OpenCV camera frame of the detector's camera (x right, y down, z
// forward), metres; the lagged skeleton is in the camera frame of its own (earlier) frame.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/detections.h"
#include "algorithms/common/option_fields.h"
#include "sim/sensors/detector_input.h"

namespace posebench::sim {

/// Set by name as kinect_skeleton.NAME in a camera's detector options. Angles in degrees
/// (people type them), everything else SI.
struct KinectSkeletonOptions {
  // --- Where NiTE's joints sit on the true skeleton (NiteJointsFromBody).
  /// NiTE's head joint between skullbase (0) and the top of the skull (1): the head's centre.
  /// Assumed (NiTE draws the head joint in the middle of the head).
  double head_fraction = 0.5;
  /// NiTE's hand joint between the wrist (0) and the hand tip (1): the palm. Assumed.
  double hand_fraction = 0.4;

  // --- Range and tracking.
  /// Nearest and farthest z-depth of the torso joint that NiTE tracks, metres. Kinect v1
  /// default-mode depth range 0.8-4.0 m (Microsoft Kinect for Windows SDK documentation, from
  /// memory; issue 9 says "about 0.8-4 m").
  double min_range_m = 0.8;
  double max_range_m = 4.0;
  /// Seconds a person must be trackable without a break before the first registration try.
  /// Assumed: NiTE 1.5 / 2 auto-calibration needs about a second of a visible user (from
  /// memory); paper 000 only says OpenNI "needs to register and track the user for a number of
  /// frames or seconds".
  double acquisition_s = 1.0;
  /// Seconds between registration tries while a trackable person is not yet registered.
  /// Assumed.
  double registration_interval_s = 1.0;
  /// Probability that one registration try succeeds. Tuned to paper 000 Table 1 through the
  /// harness (scenarios/paper000.yaml, six 28 s sequences like the paper's ~5000 frames in
  /// six): OpenNI's DP averages 68.56 % over the sequences it registered at all (88, 25, 84,
  /// 77 %), a mean delay of about 9 s of 28; the mean delay is acquisition_s + interval
  /// (1 - p) / p, 9 s at p = 0.11 (0.3, the first guess, gave DP 86-96 %), and the geometric
  /// spread of the delay gives both a case-1-like and a case-2-like sequence.
  double registration_success_probability = 0.11;
  /// Probability that a trackable episode is never registered (NiTE "couldn't effectively cope
  /// with the initialization problem"). Paper 000 Table 1: 2 of 6 sequences with DP 0 %.
  double unregistrable_probability = 0.33;
  /// A registered user who is untrackable for less than this keeps their track and user_id,
  /// seconds. Assumed.
  double lost_after_s = 0.5;

  // --- Error model.
  /// The skeleton is the body of this many frames earlier (0 = no lag). Assumed: NiTE's
  /// default joint smoothing delays the joints by about a frame.
  int lag_frames = 1;
  /// Pull of every joint towards the camera along its ray, metres. Assumed: Shotton et al.
  /// (CVPR 2011) push surface proposals back by a learned per-joint offset (0.039 m, from
  /// memory); a residual of 2 cm is left towards the surface.
  double surface_bias_m = 0.02;
  /// Temporally correlated jitter per joint and camera axis, standard deviation in metres.
  /// Tuned (with depth_sigma_scale) so that the shoulders' torso yaw error is near paper 000
  /// Table 1's OpenNI figures (mean 10.15 deg, std 7.48 deg): shoulder depth error about
  /// 8 cm, which gives a zero-mean yaw error of about 13 deg standard deviation, whose
  /// absolute value has mean about 10 and std about 7.7 deg (a half-normal's ratio of mean to
  /// std, 1.32, is Table 1's, 1.36). The unit test on synthetic paper-000 scenes measures it.
  double correlated_sigma_m = 0.04;
  /// Knot spacing of the correlated jitter, seconds (its correlation time). Assumed.
  double correlated_time_s = 0.5;
  /// Factor on the correlated jitter's component along the camera ray: a depth camera's joints
  /// are less certain in depth than across the image. Tuned with correlated_sigma_m; assumed.
  double depth_sigma_scale = 2.0;
  /// White (frame-to-frame) jitter per joint and axis, metres. Assumed: about a centimetre of
  /// frame-to-frame jitter of NiTE joints (from memory).
  double white_sigma_m = 0.01;
  /// Factor on both jitters for inferred (0.5) joints. Assumed.
  double inferred_error_scale = 3.0;

  // --- Orientation effects, |torso yaw| relative to the camera, degrees.
  /// Beyond this the far-side elbow and hand are inferred (0.5). Assumed; paper 000's users
  /// rotate up to about 60 deg with OpenNI still reporting the arms.
  double side_on_yaw_deg = 65.0;
  /// Beyond this the far-side elbow and hand are lost (0) and the far shoulder inferred.
  /// Assumed.
  double far_arm_lost_yaw_deg = 80.0;
  /// Beyond this the person is taken as facing the camera: left and right swapped. Assumed
  /// (issue 9: "about 120 deg").
  double back_facing_yaw_deg = 120.0;

  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// NiTE's 15 joints on the true body, noise-free, in the sample's camera frame:
///   head      skullbase + head_fraction (skull top - skullbase)
///   neck      the shoulders' midpoint (NiTE's neck sits between the shoulder joints)
///   torso     midway between the neck and humanoid_root (the pelvis centre): mid-trunk
///   shoulders, elbows, hips, knees: the joints themselves
///   hands     wrist + hand_fraction (hand tip - wrist)
///   feet      the ankles
std::array<Eigen::Vector3d, common::kNumNiteJoints> NiteJointsFromBody(
    const BodySample& body, const KinectSkeletonOptions& options);

/// One detector for one camera of one scenario run. Not thread-safe (Detect memoises).
class KinectSkeletonModel final {
 public:
  /// options must be valid (IsValid); checked by assertion.
  explicit KinectSkeletonModel(const KinectSkeletonOptions& options);

  /// The users NiTE reports in this frame, in person-index order. frame.bodies must be set;
  /// depth_m / person_id may be empty (then nothing is occluded). The memo is kept while seed,
  /// camera_index, fps and the number of people stay the same; the BodyHistory must describe
  /// the same motion in every call.
  std::vector<common::SkeletonDetection> Detect(const DetectorFrame& frame);

  const KinectSkeletonOptions& options() const { return options_; }

 private:
  enum class Phase : std::uint8_t { kAbsent, kAcquiring, kTracked, kHeld };
  struct PersonState {
    Phase phase = Phase::kAbsent;
    bool unregistrable = false;
    int episode_start = 0;  ///< first frame of the current trackable stretch (kAcquiring)
    int gap_frames = 0;     ///< untrackable frames so far (kHeld)
    int user_id = 0;        ///< kTracked / kHeld
  };
  struct FrameState {
    std::vector<PersonState> people;
    int next_user_id = 1;
  };

  void ResetMemoIfChanged(const DetectorFrame& frame);
  bool Trackable(const DetectorFrame& frame, int person, int frame_index) const;
  FrameState Step(const DetectorFrame& frame, const FrameState& previous, int frame_index) const;
  common::SkeletonDetection MakeSkeleton(const DetectorFrame& frame, int person, int user_id) const;

  KinectSkeletonOptions options_;
  // The memo: states_[f] is the tracking state after frame f, for every f < states_.size().
  std::vector<FrameState> states_;
  std::uint64_t memo_seed_ = 0;
  int memo_camera_ = -1;
  int memo_people_ = -1;
  double memo_fps_ = 0.0;
};

}  // namespace posebench::sim
