// Where estimate and ground truth meet (DESIGN.md: "the harness is the only place"): a scorer
// collects, frame by frame, one estimator's estimates and the truth of every person, and turns
// them into per-frame figures and the named summary figures of bench/metrics.
//
// People. A true person is "present" in a frame when ANY camera the estimator was given
// (Observation::cameras: every camera of the sequence) sees at least one of their pixels,
// whichever camera an estimate names: an estimate cannot drop a hard frame from DP by naming a
// camera that shows nobody. Likewise a joint is scored where any of those cameras sees it.
// Every frame, the valid estimate's people are matched to the present true people
// (bench/metrics/people_tracking.h: CLEAR MOT's kept correspondences, then an optimal
// assignment) on
//   - the floor: the estimate's floor position, or else its humanoid_root joint, against the
//     true humanoid_root over the floor, within floor_gate_m;
//   - else the image: its head_px against the true skullbase pixel in the camera it names,
//     or else the median distance of its image joints to the true ones in view, within
//     image_gate_fraction of the true person's height in that image (for a method that knows
//     nothing in 3D);
//   - else, having no position at all, it matches only when exactly one true person is present
//     (a single-person method that gives, say, only a torso yaw keeps its meaning).
// Each matched pair is scored like a single-person estimate; a present person without a match
// counts against DP (a miss); an estimated person without one is a false detection. The
// camera a person estimate names (PersonEstimate::camera_index) is only the frame that
// camera-relative outputs (torso and head yaw) are scored in, and it must exist: an estimate
// naming a camera index outside the sequence's cameras is refused (Add fails), as
// posebench eval refuses an estimates file that does. Error figures are over matched pairs
// (papers 000, 001, 003, 004); DP, and "detection." and "tracking." figures, over the present
// people of every frame. With one person this is the single-person scoring of before: DP over
// the frames with the person present, errors over the frames with an estimate.
// Image joints (PersonEstimate::joints_px, a 2D keypoint detector's) are scored in the camera
// the estimate names, over the joints it gives that camera sees: PCK at image_pck_fraction of
// the true person's height in that image, and the pixel error.
// Torso and head yaw are scored only while the person is upright (standing or sitting): the
// forward direction of a lying body points at the ceiling and its yaw is not defined.
//
// Blobs (paper 002, bench/metrics/blobs.h) are matched on their own: the truth is the face,
// left-hand and right-hand boxes of EVERY person in every camera (empty boxes skipped), and the
// estimate is the valid estimate's skin blobs (kFace, kLeftHand, kRightHand; object blobs
// are left out, so the skin figures do not depend on them). Blob figures are over all frames:
// a person out of view simply has no true blobs, and a frame without a valid estimate leaves
// its true blobs missed.
//
// Objects (paper 002, section II-B: the coloured bottles; metrics::ObjectTracking) are scored
// for an estimator that gives blobs on a sequence with objects put out after the empty scene
// (sim::ObjectTruth::in_empty_scene false: one in the empty-scene frames is background to a
// tracker that learns its background from them, and is not scored). The truth is each such
// object in each camera where at least min_object_pixels of it are visible (the box of its
// visible pixels), the estimate the valid estimate's kObject blobs; figures "objects.*"
// (detection rate over visible object views, the least-tracked object's rate, precision,
// identity switches), absent on every other sequence.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "algorithms/common/estimate.h"
#include "bench/metrics/angles.h"
#include "bench/metrics/blobs.h"
#include "bench/metrics/head_pose.h"
#include "bench/metrics/people_tracking.h"
#include "sim/ground_truth.h"

namespace posebench::bench {

/// A summary figure. Every figure that a regression check holds has a direction.
struct Figure {
  std::string name;  ///< "OUTPUT.figure_unit", e.g. "torso_yaw.mean_error_deg"
  double value = 0;  ///< NaN when there was nothing to compute it over
  std::string unit;  ///< "deg", "m", "%", "fraction"
  bool lower_is_better = true;
};

struct ScoringOptions {
  /// Paper 002's head-pose success threshold, degrees: an estimate succeeds when its yaw error
  /// is at most this. 15, paper 002's issue's criterion ("error under 15 degrees";
  /// bench/metrics/head_pose.h, kDefaultHeadPoseSuccessThresholdDeg).
  double head_success_threshold_deg = metrics::kDefaultHeadPoseSuccessThresholdDeg;
  /// mAP / PCK threshold of paper 001, metres.
  double joint_threshold_m = 0.1;
  /// Gate for matching people on the floor: an estimated and a true person further apart than
  /// this are different people. 1 m, the ground-plane threshold of the CLEAR MOT evaluations
  /// of people tracking (Bernardin and Stiefelhagen 2008 use 500 mm on the floor for single
  /// persons; multi-person floor benchmarks such as MOTChallenge's 3D task use 1 m), about
  /// the spacing of two people side by side. Metres.
  double floor_gate_m = 1.0;
  /// Gate for matching people in the image, as a fraction of the true person's height in that
  /// image (the vertical extent of their joints in view, at least 20 pixels): 0.2 is about a
  /// head's height, a half-width of a body. Dimensionless.
  double image_gate_fraction = 0.2;
  /// PCK threshold for image joints, as a fraction of the true person's height in the image
  /// (as the gate): 0.05 of a 1.75 m person is about 9 cm, half a head's height, the scale of
  /// PCKh@0.5 (Andriluka et al. 2014, MPII). Dimensionless.
  double image_pck_fraction = 0.05;
  /// The sequence's frame rate, frames per second: per-minute figures (blob identity switches
  /// per person and minute, paper 002's "at most one per person per minute"). The runner sets
  /// it from the sequence.
  double fps = 15.0;
  /// An object view counts as visible (to be found) with at least this many visible pixels:
  /// 60, the smallest blob paper 002's tracker keeps (skin_tracker's min_blob_area_px at
  /// 640x480, an 8 x 8 patch): a bottle showing fewer pixels (a sliver past a hand or a head)
  /// is not there to find for a blob tracker, and counting it would score occlusion, not
  /// tracking. A bottle in full view from the bar's Kinect has about 1000-2000.
  int min_object_pixels = 60;
  bool IsValid(std::string* error) const;
};

class SequenceScorer {
 public:
  SequenceScorer(common::Outputs outputs, const ScoringOptions& options = {});
  /// One frame, in order. estimate is nullopt when the estimator gave nothing; an invalid
  /// estimate counts the same, with its reason. people is the frame's truth (scenario order,
  /// one view per camera); num_cameras is how many cameras the estimator was given. Returns
  /// false, adding nothing, when a valid estimate (or one of its blobs) names a camera index
  /// outside [0, num_cameras): error then says which frame and index.
  bool Add(int frame_index, const std::optional<common::Estimate>& estimate,
           const std::vector<sim::PersonTruth>& people, int num_cameras, std::string* error);
  /// The same with the frame's objects (sim::WorldFrame::objects; one view per camera), for
  /// the object figures.
  bool Add(int frame_index, const std::optional<common::Estimate>& estimate,
           const std::vector<sim::PersonTruth>& people, const std::vector<sim::ObjectTruth>& objects,
           int num_cameras, std::string* error);

  int frames() const { return static_cast<int>(frames_.size()); }
  /// Named summary figures, in a fixed order.
  std::vector<Figure> Summary() const;
  /// Why frames had no valid estimate: FailureName (with " (person not in view)" for frames
  /// without anyone present) -> count, names sorted.
  std::map<std::string, int> Failures() const;
  /// The tracks estimators could not estimate (common::Estimate::track_failures), over every
  /// frame, valid or not: FailureName (the same suffix for frames without anyone present) ->
  /// count, names sorted.
  std::map<std::string, int> TrackFailures() const;
  /// Counts: frames, frames with anyone present, with a valid estimate, people present and
  /// matched, false detections.
  nlohmann::json CountsJson() const;
  /// Per-frame figures: one object per frame (estimate, truth and error of each output). Its
  /// top-level fields are the first person's (person_id 1), as single-person results always
  /// had them; with several people, "people" holds the others' objects (with "person_id"),
  /// and "false_positives" / "identity_switches" appear when not zero.
  nlohmann::json FramesJson() const;
  /// FramesJson()[index] alone (a long run's results are written frame by frame).
  nlohmann::json FrameJson(int index) const;

 private:
  // One true person in one frame, and the estimate matched to them.
  struct Unit {
    int person_id = 0;
    bool present = false;
    bool matched = false;
    int track_id = 0;  ///< when matched
    int camera = 0;    ///< the matched estimate's camera; 0 without one
    std::optional<double> torso_yaw_rad, head_yaw_rad;
    double torso_truth_rad = 0, head_truth_rad = 0;
    std::optional<Eigen::Vector3d> floor_m;
    Eigen::Vector3d floor_truth_m = Eigen::Vector3d::Zero();
    std::optional<common::Posture> posture;
    common::Posture posture_truth = common::Posture::kStanding;
    // Joints and joint angles only for an estimator that gives them: they are most of a
    // frame's bytes, and a long run keeps every frame.
    struct Joints {
      std::optional<std::array<Eigen::Vector3d, common::kNumJoints>> estimate_m;
      std::array<Eigen::Vector3d, common::kNumJoints> truth_m{};
      std::array<bool, common::kNumJoints> visible{};
    };
    struct JointAngles {
      std::optional<metrics::ArticulatedAngles> estimate_rad;
      metrics::ArticulatedAngles truth_rad{};
    };
    // Image joints, in the camera of the matched estimate (truth from that camera's view).
    struct ImageJoints {
      std::optional<std::array<Eigen::Vector2d, common::kNumJoints>> estimate_px;
      std::array<Eigen::Vector2d, common::kNumJoints> truth_px{};
      std::array<bool, common::kNumJoints> visible{};
      double height_px = 0.0;  ///< the true person's height in that image (ImageHeightPx)
    };
    std::unique_ptr<Joints> joints;
    std::unique_ptr<JointAngles> dof;
    std::unique_ptr<ImageJoints> image_joints;  ///< matched, for an estimator that gives them
  };
  struct Frame {
    int index = 0;
    bool valid = false;
    common::Failure failure = common::Failure::kUnspecified;  ///< when not valid
    std::string reason;  ///< when not valid: FailureText, for the frame's record
    std::vector<common::TrackFailure> track_failures;  ///< the estimate's
    std::vector<Unit> people;  ///< one per true person, scenario order
    int people_present = 0;
    int false_positives = 0;   ///< estimated people matched to nobody
    int identity_switches = 0;
    std::vector<metrics::TrueBlob> blobs_truth;  ///< every person's, in every camera
    std::optional<std::vector<metrics::EstimatedBlob>> blobs;  ///< nullopt without an estimate
    int blobs_matched = 0;  ///< by blob_matcher_, in frame order (as the summary matches)
    std::vector<metrics::TrueBlob> objects_truth;  ///< visible scored objects, every camera
    std::optional<std::vector<metrics::EstimatedBlob>> objects;  ///< kObject blobs
    int objects_matched = 0;  ///< by object_matcher_
  };
  /// The gate-relative distance of estimate e from true person p (people_tracking.h).
  double MatchDistance(const common::PersonEstimate& e, const sim::PersonTruth& p,
                       int people_present, bool has_position) const;
  /// One person's record in FrameJson.
  nlohmann::json PersonJson(const Unit& unit) const;

  common::Outputs outputs_;
  ScoringOptions options_;
  std::vector<Frame> frames_;
  metrics::PeopleTrackingScorer tracking_;
  metrics::SequenceBlobMatcher blob_matcher_;
  metrics::SequenceBlobMatcher object_matcher_;
  /// Whether any frame had an object to score (not in the empty scene): the object figures
  /// exist only then.
  bool scores_objects_ = false;
};

/// The name of paper 002's head-yaw success figure for the bin [lower, upper) of |true yaw|,
/// degrees: "head_yaw.success_000_010_percent" (SequenceScorer::Summary gives one per 10 deg
/// bin from 0 to 180; the report's success-by-angle table reads them).
std::string HeadYawBinFigure(double lower_deg, double upper_deg);

/// Summary figures as a JSON object: name -> {value, unit, better: "lower"|"higher"}.
nlohmann::json FiguresToJson(const std::vector<Figure>& figures);

}  // namespace posebench::bench
