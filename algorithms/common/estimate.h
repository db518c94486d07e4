// What an estimator says about one frame. Every field is optional: a method fills in what it
// estimates (DESIGN.md, "Interfaces"). Units: metres, radians; frames as named.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/posture.h"
#include "algorithms/common/skeleton.h"

namespace posebench::common {

/// What an estimator can give. An estimator declares its outputs up front, so that the harness
/// scores every frame (a frame where a declared output is missing counts against detection).
enum class Output : std::uint32_t {
  kTorsoYaw = 1u << 0,       ///< Estimate::torso_yaw_rad
  kHeadYaw = 1u << 1,        ///< Estimate::head_yaw_rad
  kJoints = 1u << 2,         ///< Estimate::joints_world_m
  kJointAngles = 1u << 3,    ///< Estimate::dof_rad
  kFloorPosition = 1u << 4,  ///< Estimate::floor_position_world_m
  kPosture = 1u << 5,        ///< Estimate::posture
  kBlobs = 1u << 6,          ///< Estimate::blobs
  kImageJoints = 1u << 7,    ///< PersonEstimate::joints_px
};
using Outputs = std::uint32_t;
constexpr Outputs operator|(Output a, Output b) {
  return static_cast<Outputs>(a) | static_cast<Outputs>(b);
}
constexpr Outputs operator|(Outputs a, Output b) { return a | static_cast<Outputs>(b); }
/// The set holding one output.
constexpr Outputs OutputSet(Output o) { return static_cast<Outputs>(o); }
constexpr bool Has(Outputs set, Output o) { return (set & static_cast<Outputs>(o)) != 0; }
/// Stable lower-case names ("torso_yaw", "head_yaw", "joints", "joint_angles", "floor_position",
/// "posture", "blobs", "image_joints"), used in results files and the external protocol.
const char* OutputName(Output output);
std::optional<Output> OutputFromName(const std::string& name);
inline constexpr Output kAllOutputs[] = {Output::kTorsoYaw, Output::kHeadYaw,
                                         Output::kJoints,   Output::kJointAngles,
                                         Output::kFloorPosition, Output::kPosture,
                                         Output::kBlobs, Output::kImageJoints};

/// Paper 002's blob classes: the three skin classes (section II-A, C), then kObject, a
/// coloured object tracked by colour classes (section II-B: the bottles at a bar). "Left" and
/// "right" are the person's own, not the image's.
enum class BlobClass : std::uint8_t { kFace, kLeftHand, kRightHand, kObject };
/// The skin classes, kFace to kRightHand (values 0 to 2): every per-class skin figure, the skin
/// tracker's beliefs and its confusion matrix count these; kObject is not one of them.
inline constexpr int kNumBlobClasses = 3;
/// Every class, skin classes first.
inline constexpr BlobClass kAllBlobClasses[] = {BlobClass::kFace, BlobClass::kLeftHand, BlobClass::kRightHand,
                                                BlobClass::kObject};
/// Whether a class is one of the three skin classes.
constexpr bool IsSkinBlobClass(BlobClass c) { return static_cast<int>(c) < kNumBlobClasses; }
/// Stable names ("face", "left_hand", "right_hand", "object"), used in results files and the
/// protocol.
const char* BlobClassName(BlobClass blob_class);
std::optional<BlobClass> BlobClassFromName(const std::string& name);

/// A tracked blob (paper 002, section II): a face, hand or coloured object the estimator
/// follows over time. The skin tracker reports blob centres (ellipse centres), so a blob is a
/// point, not a box.
struct TrackedBlob {
  int track_id = 0;      ///< the estimator's identity, stable while it tracks the blob
  int camera_index = 0;  ///< index into Observation::cameras of the image the centre is in
  /// The blob's centre in pixels of image camera_index, OpenCV convention (x right, y down,
  /// (0, 0) the centre of the top-left pixel).
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  /// The class the estimator believes the blob is; a left hand is the person's own left.
  BlobClass blob_class = BlobClass::kFace;
  /// For kObject blobs the index of the estimator's colour class the object belongs to
  /// (paper 002's c1..cN, 0-based, in the estimator's own order); -1 for skin blobs. Not
  /// scored (the truth knows bottles, not the estimator's classes); carried to the results.
  int colour_class = -1;
};

/// Why an estimator gave no estimate for a frame, as Ceres's termination_type says why a solve
/// ended: results count failed frames by it (by FailureName), and Estimate::failure_detail
/// carries this frame's particulars. Kinds several estimators meet belong here; add one when
/// a method meets a new kind, rather than folding it into kOther.
enum class Failure : std::uint8_t {
  kUnspecified,        ///< "no reason given": invalid, and the estimator said no more
  kMissingInput,       ///< "missing input": the frame lacks an image the estimator needs
  kBadInput,           ///< "bad input": an image is not what its camera model says (size, type)
  kNoPersonFound,      ///< "no person found"
  kTooFewPoints,       ///< "too few points": the person, but too few points or pixels to fit
  kOptimiserDiverged,  ///< "optimiser diverged"
  kNotConverged,       ///< "not converged": the iteration limit came before convergence
  kNoEstimate,         ///< "no estimate": nothing for the frame (an estimates file without its line)
  kOther,              ///< "other": an external method's own reason (its text is the detail)
  /// "implausible": the method found an answer and its own consistency test refused it (a
  /// torso that would have turned faster than a person can)
  kImplausible,
};
inline constexpr Failure kAllFailures[] = {
    Failure::kUnspecified,        Failure::kMissingInput, Failure::kBadInput,
    Failure::kNoPersonFound,      Failure::kTooFewPoints, Failure::kOptimiserDiverged,
    Failure::kNotConverged,       Failure::kNoEstimate,   Failure::kOther,
    Failure::kImplausible};
/// The stable lower-case phrase results count failures by ("no person found").
const char* FailureName(Failure failure);
/// "NAME" or "NAME (detail)": how results and reports show one frame's failure.
std::string FailureText(Failure failure, const std::string& detail);

/// One person an estimator found in a frame. Every field but the identity is optional: a
/// method fills in what it estimates.
struct PersonEstimate {
  /// The estimator's identity for the person, stable while it tracks them (the scorer counts
  /// a change as an identity switch). A single-person method may leave it 0.
  int track_id = 0;
  /// The camera that camera-relative fields refer to (index into Observation::cameras).
  int camera_index = 0;
  /// Torso yaw relative to that camera: 0 = facing it, + = the person turned to their own left
  /// (counter-clockwise seen from above), wrapped to (-pi, pi]. Radians.
  std::optional<double> torso_yaw_rad;
  /// Head yaw relative to the same camera, same convention. Radians.
  std::optional<double> head_yaw_rad;
  /// The 17 H-anim joints in the world frame (+Y up, floor Y = 0), metres.
  std::optional<std::array<Eigen::Vector3d, kNumJoints>> joints_world_m;
  /// The 16 articulated DOF (skeleton.h's order, signs and zero pose), radians.
  std::optional<std::array<double, kNumArticulatedDof>> dof_rad;
  /// The person's position on the floor, world frame, metres (y is ignored by the metric).
  std::optional<Eigen::Vector3d> floor_position_world_m;
  std::optional<Posture> posture;
  /// The 17 H-anim joints in image camera_index, pixels (OpenCV convention: (0, 0) is the
  /// centre of the top-left pixel); a joint the method does not give is NaN (a 2D keypoint
  /// detector gives some of them only).
  std::optional<std::array<Eigen::Vector2d, kNumJoints>> joints_px;
  /// Where the head is in image camera_index, pixels (OpenCV convention): how the scorer
  /// matches people for a method that knows nothing in 3D (bench/scoring.h). Not scored.
  std::optional<Eigen::Vector2d> head_px;
  /// A method's own figures for the person that no output holds (paper 000's torso ellipsoid:
  /// its pitch, roll and semi-axes): written to estimates files under "extra" in the order
  /// given (read back in name order), not scored. Names are lower_snake_case with their unit
  /// ("torso_pitch_deg"); values finite.
  std::vector<std::pair<std::string, double>> extra;
};

/// Whether `name` can name an extra figure: lower_snake_case ([a-z][a-z0-9_]*).
bool IsExtraName(const std::string& name);

/// A person the method follows (one of its tracks) that it could not estimate this frame,
/// and why: a tracked face whose user shows no shoulders while another user is estimated.
struct TrackFailure {
  int camera_index = 0;
  int track_id = 0;
  Failure failure = Failure::kUnspecified;
  std::string detail;  ///< this frame's particulars, as Estimate::failure_detail
};

struct Estimate {
  /// False when the method failed this frame; failure says why (Fail sets both). A valid
  /// estimate may hold no people: the method looked and saw nobody. Fields may still be set
  /// on an invalid estimate; the harness ignores them.
  bool valid = false;
  Failure failure = Failure::kUnspecified;  ///< ignored when valid
  /// This frame's particulars of the failure, for people ("3 objects; largest: ..."); empty
  /// when valid: a frame that succeeds builds no string.
  std::string failure_detail;

  /// Marks the estimate failed, with why.
  void Fail(Failure why, std::string detail = {}) {
    valid = false;
    failure = why;
    failure_detail = std::move(detail);
  }

  /// The people found, in any order (the scorer matches them to the true people).
  std::vector<PersonEstimate> people;
  /// Paper 002's skin blobs, of every person (a blob belongs to an image, not a person).
  std::vector<TrackedBlob> blobs;
  /// The tracks the method followed but could not estimate this frame, each with why, valid
  /// frame or not: results count them by kind beside the frames' failures, so that a user
  /// lost among others who are estimated is counted too. A method that follows no tracks
  /// leaves it empty.
  std::vector<TrackFailure> track_failures;

  /// Appends a person seen in camera `camera_index` and returns it (valid until the next
  /// AddPerson).
  PersonEstimate& AddPerson(int camera_index = 0, int track_id = 0) {
    PersonEstimate& p = people.emplace_back();
    p.camera_index = camera_index;
    p.track_id = track_id;
    return p;
  }
};

/// FailureText of an invalid estimate's failure and detail; "" when it is valid.
std::string FailureText(const Estimate& estimate);

}  // namespace posebench::common
