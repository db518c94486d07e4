// Paper 000: model-based 3D torso pose from RGB-D with no initialisation phase (with the torso
// section of paper 002, II-E). Per tracked face, independently for every user in view:
//
//  1. Faces come from paper 002's skin tracker (algorithms/skin_tracker, the library
//     SkinTracker, one per colour camera, its background learnt from the camera's empty-scene
//     frames): its blobs classified as faces (section 2.1).
//  2. The user's height H from the face, "assuming that the user is entering the scene in
//     upright position": the face centroid's height above the floor over face_height_fraction,
//     the median of the track's first height_frames frames, then held.
//  3. Agent segmentation (silhouette.h): depth thresholding and connected components seeded at
//     the face centroid, the outline refined by a cubic spline.
//  4. Shoulders (shoulders.h): curvature analysis (neck, acromial and axillary points), paper
//     002's tangent-line and normal tests against the face, the 2D shoulder areas, their 3D
//     points and bounded least-squares spheres; the pair that best fits the anthropometry.
//  5. Each shoulder followed by an extended Kalman filter (shoulder_filter.h).
//  6. The torso (primitives.h): points sampled below the shoulders, kept when they are the
//     user's and connected to the chest in the image and in depth; an ellipsoid fitted to them
//     by the ray pseudo-distance and the adaptive-step search, from the strong initial guess
//     the shoulders and H give. Its forward axis gives the torso yaw relative to the camera.
//  7. The arms ("towards arm tracking"): an upper-arm ellipsoid fitted the same way to the
//     user's points beyond each shoulder, outside the torso's ellipsoid, steered by the user's
//     hand blob from the skin tracker; its far end is the elbow. With the hand blob seen, the
//     wrist is behind the hand and the segment lengths bound the elbow (arm_chain.h); without
//     it, a forearm ellipsoid from the elbow on gives the wrist.
//
// Output per user: a person with the face's track id, torso_yaw_rad, joints_world_m (the
// shoulders, elbows and wrists it found; the other joints NaN: not given), head_px (the face
// centre) and, in `extra`, the torso ellipsoid's full orientation and size. A user whose frame
// fails is not reported and the frame's failure names the first one's reason.
//
// Frames: the camera's OpenCV frame (x right, y down, z forward) inside; the world frame (+Y up,
// floor Y = 0) through the observation's T_world_camera for heights and for the outputs.
// Metres, radians.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/common/anthropometry.h"
#include "algorithms/common/estimator.h"
#include "algorithms/skin_tracker/skin_tracker.h"
#include "algorithms/torso_rgbd/camera_rays.h"
#include "algorithms/torso_rgbd/primitives.h"
#include "algorithms/torso_rgbd/shoulder_filter.h"
#include "algorithms/torso_rgbd/shoulders.h"
#include "algorithms/torso_rgbd/silhouette.h"

namespace posebench::torso_rgbd {

/// Set by name as torso_rgbd.NAME (`posebench run --set`, a suite's options); the skin
/// tracker's as torso_rgbd.skin.NAME.
struct Options {
  skin_tracker::Options skin;
  SilhouetteOptions silhouette;
  ShoulderDetectionOptions shoulders;
  PairScoringOptions pairs;
  ShoulderFilterOptions filter;
  /// The torso's fit: rotation steps start small, since the shoulders' start is good to a
  /// few degrees and a torso is not an ellipsoid (larger first steps trade yaw for shape).
  EllipsoidFitOptions torso_fit = [] {
    EllipsoidFitOptions o;
    o.rotation_step_rad = 0.02;
    return o;
  }();
  EllipsoidFitOptions arm_fit;

  /// The face centroid's height above the floor as a fraction of stature H (the middle of the
  /// face, between chin at 0.87 H and brow at 0.95 H in Drillis-Contini's proportions).
  double face_height_fraction = 0.91;
  /// H is the median of the per-frame estimates of a face track's first height_frames frames.
  int height_frames = 10;
  /// Heights outside [min_height_m, max_height_m] are not a standing user's (a seated one, a
  /// face that is a hand): the user is not estimated until one in range is seen. Metres.
  double min_height_m = 1.2;
  double max_height_m = 2.2;
  /// A face blob's centre lies at most this below the top of its silhouette (above the face
  /// only the head: the crown is about 0.09 H above the face's centre, and a hand raised over
  /// the head adds to that); one lower is a hand at the chest that the skin tracker took for
  /// a face, with its user's head above it. Fraction of H.
  double max_face_below_top_h = 0.22;
  /// One user, one face: a face blob on the silhouette of another face whose face belief (the
  /// skin tracker's) is higher by more than this is the user's hand beside their face. Users
  /// side by side whose silhouettes touch are both believed faces and both kept.
  double face_belief_margin = 0.15;
  /// The image window the silhouette is searched in, around the face: half_width_h of H to
  /// each side, above_h above and below_h below the face centre (the upper body with the arms
  /// raised; not the legs nor the floor). Fractions of H.
  double window_half_width_h = 0.6;
  double window_above_h = 0.5;
  double window_below_h = 0.5;

  /// A tracked user's predicted chest seeds the silhouette as well as the face, when a pixel
  /// near its projection has a depth within this of the prediction's (the joints' depth, behind
  /// the chest's surface by up to its half depth, plus a frame's motion). Metres.
  double body_seed_tolerance_m = 0.25;

  /// The torso ellipsoid's start: semi-axes (half width, half length, half depth) and its
  /// centre below the shoulders' midpoint. Fractions of H (the avatar's chest: 0.35 H wide,
  /// 0.13 H deep; shoulders to hips 0.29 H).
  double torso_half_width_h = 0.095;
  double torso_half_length_h = 0.17;
  double torso_half_depth_h = 0.065;
  double torso_centre_below_shoulders_h = 0.14;
  /// Torso points: sampled every torso_sample_px pixels in the image quadrilateral from the
  /// shoulders (brought torso_sample_inset_h of H inwards, off the arms) down
  /// torso_sample_length_h of H; kept when they are the user's and connected to the chest
  /// through neighbours whose depths step by at most the silhouette's step.
  double torso_sample_length_h = 0.24;
  double torso_sample_inset_h = 0.03;
  int torso_sample_px = 4;
  /// Fewest torso points for a fit.
  int min_torso_points = 30;
  /// The shoulders' surface joins the torso points: the upper torso out to the acromia, which
  /// holds the ellipsoid's width and yaw where the chest alone is too flat to. The measured
  /// pair's 2D shoulder areas; without one, the user's points about each predicted joint.
  bool torso_with_shoulder_areas = true;

  /// Arms (upper arm and forearm ellipsoids, elbows and wrists).
  bool arms = true;
  /// An arm part's points are the user's, beyond the torso ellipsoid scaled by this (K above
  /// its square), within its length (plus a margin of arm_margin_h of H) of the joint it hangs
  /// from; the parts' semi-axes start at half their Drillis-Contini length and arm_radius_h of H.
  double arm_torso_exclusion = 1.15;
  double arm_margin_h = 0.03;
  double arm_radius_h = 0.025;
  int arm_sample_px = 3;
  int min_arm_points = 15;
  /// The hand (arm_chain.h): the skin tracker's hand blob of this side (its centre_px: the
  /// blob's, or with a bare forearm its far end's), within reach of the shoulder, gives the
  /// wrist, hand_to_wrist_h of H back from the centre towards the elbow; one cut by the
  /// image's edge shows only its wrist's end, and is the wrist. The skin it sees lies
  /// hand_depth_h of H in front of the hand's axis (arm_radius_h: the arm's). An elbow whose
  /// distance from that wrist differs from the forearm's length by more than
  /// forearm_tolerance of it is moved to the nearest place where both lengths hold; a merged
  /// hand blob's (one sharing its skin component with another track) does not move it, and the
  /// forearm's ellipsoid gives that wrist instead.
  /// Measured on the six test cases (ADE, mean of the cases and sides): the forearm's
  /// ellipsoid alone gave wrists 0.27 m and elbows 0.15 m. hand_to_wrist_h 0.03: wrists
  /// 0.078, elbows 0.092; 0.045 (about 0.4 of the hand's length, the palm's centre): 0.071,
  /// 0.092; 0.06: 0.073, 0.096. forearm_tolerance 0.25 instead of 0.35: the same.
  double hand_to_wrist_h = 0.045;
  double hand_depth_h = 0.012;
  double forearm_tolerance = 0.35;

  /// Plausibility (not in the paper): a user's torso yaw may differ from the last one reported
  /// by at most turn_margin_deg plus max_turn_rate_dps times the time since; a larger change
  /// is refused ("implausible"). Seen side on, a user's shoulders overlap in the image and the
  /// pair can come out swapped, which turns the torso by 150 degrees in a frame. A person
  /// turning in place to face a robot turns at up to about 90 deg/s (the motion clips' turns
  /// peak at 84); faster turns are refused for a few frames until the gate has caught up.
  /// Measured on the six test cases: 300 deg/s gives sigma_E 8.2 deg, 200 7.0, 150 6.1, 120
  /// 5.7, with DP within 0.1 point.
  double max_turn_rate_dps = 120.0;
  double turn_margin_deg = 20.0;
  /// Frames a user's shoulders are predicted without a measured pair before the user is no
  /// longer reported (the EKF carries a shoulder through a few frames of occlusion).
  int max_missed_frames = 6;
  /// A tracked user's pair is refused when its width differs from the user's shoulder width
  /// by more than this fraction of it, or its horizontal direction turns by more than
  /// max_pair_turn_deg from the predicted pair's.
  double pair_width_tolerance = 0.2;
  double max_pair_turn_deg = 30.0;
  /// The user's shoulder width is the median of the first width_seed_pairs pairs that face
  /// the camera, then their running mean: one wrong pair (a user turning as they walk in) must
  /// not set the width that every later pair is held to.
  int width_seed_pairs = 5;
  /// A user whose filters were lost at most this long ago is found again only by a pair of
  /// the user's width turned from the last measured one by at most turn_margin_deg plus
  /// max_turn_rate_dps times the time since. Seconds.
  double reacquire_memory_s = 1.0;
  /// A user whose shoulders are found again within confirm_memory_s of the last yaw reported,
  /// and whose new yaw is more than confirm_turn_deg off it, is confirmed first: the next
  /// confirm_frames frames are not reported ("implausible") unless their yaw comes back within
  /// confirm_turn_deg of the last one. Side on, the back's curve can pass for the far
  /// shoulder, and the pair found turning back is wrong. (Restarting the filters when such a
  /// track is not measured was measured and dropped: with two users it took the other's
  /// shoulders, 2 -> 8 identity switches on the CI cut.)
  int confirm_frames = 3;
  double confirm_turn_deg = 45.0;
  double confirm_memory_s = 3.0;
  /// A user found again within confirm_turn_deg of turned round from the last yaw is read with
  /// the pair's left and right swapped (filters too), so facing the other way: side on, the
  /// back's curve takes the far shoulder's place and the pair comes out mirrored.
  bool confirm_swap = true;
  /// A user's first yaw further than this from the camera is refused ("implausible") and the
  /// shoulder filters start again next frame: seen side on, the first pair is as often the
  /// back's curve as the far shoulder, and a track started on it reports the user turned the
  /// other way round, about 180 deg off, for as long as the gates hold it (a customer walking
  /// in side on at 65-80 deg was reported at -120 to -170). The user is estimated from the
  /// first frame that shows them turned towards the camera. The refused pair still counts as
  /// the last measured one for reacquire_memory_s (a pair found again within it may turn from
  /// it only as far as the turn rate allows): freeing the next pair from it was measured and
  /// dropped (two_users yaw mean/std 3.7/7.0 -> 6.9/21.5 deg, the flips back). Degrees; 180
  /// switches it off.
  double start_max_yaw_deg = 60.0;
  /// Coasting (not in the paper): turned side on, the far shoulder is hidden and the outline
  /// has no pair, but the torso's surface still shows how it is turned. A user whose shoulders
  /// are lost within coast_s of the last frame they were reported with them, last turned at
  /// least coast_min_yaw_deg, has the torso ellipsoid fitted alone from the last one, to the
  /// user's points inside it scaled by coast_gate_scale; the frame gives the torso's yaw but no
  /// shoulders. 0 s = never. Seconds, degrees, a scale.
  double coast_s = 2.0;
  double coast_min_yaw_deg = 60.0;
  /// A coasting torso turned further than this from the camera is refused ("implausible"):
  /// the user's face is in view, so the user faces the camera to within about 90 degrees and
  /// a fit that has swung past that has drifted.
  double coast_max_yaw_deg = 100.0;
  double coast_gate_scale = 1.3;
  /// The coasting fit's rotation prior (EllipsoidFitOptions::rotation_prior_m_per_rad): side
  /// on, the torso's one visible side and the arm along it leave its turn loose, and the fit
  /// runs off by tens of degrees within a few frames; a turn from the last torso costs every
  /// point this many metres per radian (0.05: 10 degrees cost as much as 9 mm at every point,
  /// about the depth noise at 2 m). Metres per radian.
  double coast_rotation_prior_m_per_rad = 0.05;
  /// A track classified as a face stays one through this many frames the skin tracker
  /// classifies otherwise (a face turned to the side shows less of its shape).
  int face_memory_frames = 30;
  /// ... plus as many frames as the track was classified a face, up to this many: evidence
  /// gathered facing the camera outlasts a turn to the side, where the face in profile shows
  /// little of a face's shape and the skin tracker's belief falls (its geometry is still
  /// checked every frame: the top of its silhouette, one face per silhouette).
  int face_memory_max_frames = 300;

  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// What the tracker found for one user (face track) in a frame.
struct UserResult {
  int track_id = 0;  ///< the skin tracker's face track id
  bool ok = false;
  common::Failure failure = common::Failure::kUnspecified;
  std::string detail;  ///< why not ok
  Eigen::Vector2d face_px = Eigen::Vector2d::Zero();
  double height_m = 0.0;
  /// Torso yaw relative to the camera (PersonEstimate's convention). Radians.
  double torso_yaw_rad = 0.0;
  /// The fitted torso, camera frame; its axes: 0 the user's right-to-left, 1 up, 2 forward.
  Ellipsoid torso;
  EllipsoidFitSummary torso_fit;
  int torso_points = 0;
  int shoulder_candidates = 0;
  ShoulderPair pair;           ///< this frame's chosen pair (indices into the detection's candidates)
  bool pair_measured = false;  ///< this frame's pair reached the filters (else predicted)
  /// Joints in the world frame; NaN where not found (elbows and wrists need the arms).
  Eigen::Vector3d shoulder_world_m[2];  ///< 0 the user's left, 1 right
  Eigen::Vector3d elbow_world_m[2];
  Eigen::Vector3d wrist_world_m[2];
  /// The torso's orientation in the world: yaw (heading of its forward axis, about +Y from
  /// +Z), pitch (forward lean, + towards the front) and roll (+ to the user's left), radians.
  double torso_heading_world_rad = 0.0, torso_pitch_rad = 0.0, torso_roll_rad = 0.0;
};

/// Whether a shoulder pair (its left - right, camera frame, metres) may be a tracked user's:
/// its width within width_tolerance (a fraction) of shoulder_width_m (not checked while that
/// is 0: unknown), and its direction in the horizontal plane (perpendicular to `up`, unit)
/// turned by at most max_turn_deg from reference_m's (the prediction's left - right).
bool PairFitsTrack(const Eigen::Vector3d& lateral_m, const Eigen::Vector3d& reference_m, const Eigen::Vector3d& up,
                   double shoulder_width_m, double width_tolerance, double max_turn_deg);

/// One camera's tracker (the library). Not thread-safe.
class TorsoTracker {
 public:
  explicit TorsoTracker(const Options& options);
  /// A new sequence: the skin tracker learns its background from the camera's empty-scene
  /// colour frames; every user is forgotten.
  void Reset(const std::vector<cv::Mat>& empty_frames);
  /// One RGB-D frame at time_s (seconds, increasing): bgr CV_8UC3, depth_m CV_32F registered
  /// to it, the camera's intrinsics and T_world_camera. One result per face track seen.
  const std::vector<UserResult>& Process(double time_s, const cv::Mat& bgr, const cv::Mat& depth_m,
                                         const common::PinholeCamera& camera,
                                         const Eigen::Isometry3d& T_world_camera);
  const skin_tracker::SkinTracker& skin() const { return skin_; }
  /// The last user's silhouette and shoulder detection (for tests and pictures); empty ones
  /// before the first user.
  const Silhouette& last_silhouette() const;
  const ShoulderDetection& last_detection() const;
  /// The last torso fit's points, camera frame, metres.
  const std::vector<Eigen::Vector3d>& last_torso_points() const { return torso_points_; }
  /// The skin tracker's blobs of the last frame (empty before the first).
  const std::vector<skin_tracker::ClassifiedBlob>& last_blobs() const;

 private:
  struct User {
    std::vector<double> height_samples;
    double height_m = 0.0;
    bool height_fixed = false;
    ShoulderFilter shoulder[2];  ///< the user's 0 left, 1 right
    int confirm_frames_left = 0;  ///< frames of confirmation still to come (Options::confirm_frames)
    int missed = 0;              ///< consecutive frames without a pair that reached the filters
    double last_measured_s = 0.0;  ///< when a pair last reached the filters
    Eigen::Vector3d last_lateral_m = Eigen::Vector3d::Zero();  ///< left - right when last measured
    ShoulderWidth shoulder_width;  ///< from the pairs facing the camera; 0 before enough
    /// The last torso reported (coasting frames included), its front, and when a torso was
    /// last reported with shoulders.
    bool has_torso = false;
    Ellipsoid coast_torso;
    Eigen::Vector3d torso_forward_m = Eigen::Vector3d::UnitZ();
    double torso_time_s = 0.0;
    bool has_yaw = false;  ///< a yaw was reported: last_yaw_rad at last_yaw_time_s
    double last_yaw_rad = 0.0, last_yaw_time_s = 0.0;
    int last_seen_frame = -1;
    User(const ShoulderFilterOptions& o, const common::PinholeCamera& k, int width_seed_pairs)
        : shoulder{ShoulderFilter(o, k), ShoulderFilter(o, k)}, shoulder_width(width_seed_pairs) {}
  };
  // The user's filters carry on: started, and a pair measured within max_missed_frames.
  bool Alive(const User& user) const;
  void ProcessUser(double time_s, const skin_tracker::ClassifiedBlob& face, const cv::Mat& depth_m,
                   const Eigen::Isometry3d& T_world_camera, User* user, UserResult* out);
  bool FitTorso(const Eigen::Vector3d& right_m, const Eigen::Vector3d& left_m, const Eigen::Vector3d& up_m,
                double height_m, const cv::Mat& depth_m, const Silhouette& silhouette,
                const ShoulderDetection* measured_pair, UserResult* out);
  // Fits the torso alone from the user's last one (see Options::coast_s); false when too few
  // of the user's points lie inside it.
  bool CoastTorso(const User& user, const cv::Mat& depth_m, const Silhouette& silhouette, UserResult* out);
  // A hand blob of the user's: its centre's surface point (camera frame, metres), whether the
  // blob reaches the image's edge (cut: its centre is not the hand's), and whether its track
  // shares its skin component with another's (the skin tracker's `merged`).
  struct SeenHand {
    Eigen::Vector3d surface_m = Eigen::Vector3d::Zero();
    bool cut_by_edge = false;
    bool merged = false;
  };
  // lengths: the user's segment lengths (the anthropometric table at height_m).
  void FitArm(int side, const Eigen::Vector3d& shoulder_m, const Eigen::Vector3d& up_m, double height_m,
              const common::SegmentLengths& lengths, const std::optional<SeenHand>& hand, const Eigen::Vector3d& face_m, const cv::Mat& depth_m,
              const Silhouette& silhouette,
              const Ellipsoid& torso, const Eigen::Isometry3d& T_world_camera, UserResult* out);

  // Appends the 3D points of the user's pixels (every stride-th) within reach_m of centre_m
  // that `keep` accepts.
  template <typename Keep>
  void AppendUserPointsNear(const Eigen::Vector3d& centre_m, double reach_m, int stride, const cv::Mat& depth_m,
                            const Silhouette& silhouette, Keep keep, std::vector<Eigen::Vector3d>* out) const;

  Options options_;
  skin_tracker::SkinTracker skin_;
  SilhouetteExtractor silhouettes_;
  ShoulderDetector detector_;
  CameraRays rays_;
  std::map<int, User> users_;
  struct FaceHistory {
    int last_frame = 0;   ///< the last frame the track was classified a face
    int face_frames = 0;  ///< frames it was classified a face
  };
  std::map<int, FaceHistory> face_frames_;  ///< by track id
  // The track is taken for a face this frame (classified one recently enough).
  bool RememberedFace(int track_id) const;
  std::vector<UserResult> results_;
  int frame_ = 0;
  const Silhouette* last_silhouette_ = nullptr;
  const ShoulderDetection* last_detection_ = nullptr;
  const std::vector<skin_tracker::ClassifiedBlob>* blobs_ = nullptr;
  std::vector<Eigen::Vector3d> points_, torso_points_;
  // Per-frame buffers, reused: depths about a face or hand, the torso grid and its depths.
  std::vector<float> depths_, grid_z_;
  std::vector<int> grid_, stack_;
  std::vector<bool> gated_;
};

class TorsoRgbdEstimator final : public common::DescribedEstimator<TorsoRgbdEstimator, Options> {
 public:
  static constexpr common::EstimatorDescriptor kDescriptor{
      .name = "torso_rgbd",
      .description = "paper 000: torso yaw and shoulders from RGB-D with no initialisation (skin tracker's "
                     "faces, depth silhouette, curvature shoulders, sphere fits, EKF, pseudo-distance "
                     "ellipsoid), arm ellipsoids",
      .paper = "000",
      .needs = common::Input::kRgb | common::Input::kDepth | common::Input::kEmptyScene,
      .gives = common::Output::kTorsoYaw | common::Output::kJoints,
  };

  explicit TorsoRgbdEstimator(const Options& options);
  void Reset(const common::Background& background) override;
  common::Estimate Process(const common::Observation& observation) override;

 private:
  std::vector<TorsoTracker> trackers_;  ///< one per camera, by index
  std::vector<std::vector<cv::Mat>> empty_frames_;
};

}  // namespace posebench::torso_rgbd
