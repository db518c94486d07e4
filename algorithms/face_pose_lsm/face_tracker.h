// One camera's face pose tracker (face_pose_lsm.h describes the method): given the faces a
// skin tracker found in a frame and its foreground mask, it matches each face's template into
// the frame, maps the matched patch onto the spherical head and accumulates the yaw. The
// estimator runs one per camera behind a skin_tracker::SkinTracker; tests and benchmarks drive
// it directly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "algorithms/common/camera.h"
#include "algorithms/common/estimate.h"
#include "algorithms/common/option_fields.h"
#include "algorithms/face_pose_lsm/head_sphere.h"
#include "algorithms/face_pose_lsm/lsm.h"
#include "algorithms/skin_tracker/skin_tracker.h"

namespace posebench::face_pose_lsm {

/// Set by name as face_pose_lsm.NAME (`posebench run --set`, a suite's options); the skin
/// tracker's as face_pose_lsm.skin.NAME.
struct Options {
  skin_tracker::Options skin;
  LsmOptions lsm;
  HeadCircleOptions head;
  /// The template's half-size: this times the face blob's horizontal standard deviation
  /// (about 16 px for a frontal face at 1.5 m from a Kinect: a 29 x 29 patch over eyes, nose
  /// and mouth), clamped to [min, max]. Pixels of the full image.
  double template_half_size_face_sd = 0.9;
  int min_template_half_size_px = 5;
  int max_template_half_size_px = 40;
  /// Where a template is seeded. false: at the face blob's centre, as the paper says; on a head
  /// turned away that is the cheek or the neck, bare skin whose shading does not move with
  /// the surface. true: at the best-textured patch of the head's face-on part (within
  /// seed_viewing_angle_deg of face-on), the one whose LSM normal matrix is best conditioned
  /// (largest smaller eigenvalue of the structure tensor, Shi and Tomasi 1994): eyes, brows,
  /// the hairline, an ear. Any point of the head turns with it, so the accumulation does not
  /// care which.
  bool seed_at_texture = true;
  double seed_viewing_angle_deg = 25.0;
  /// A textured patch keeps its corners within this fraction of the head's radius from its
  /// centre: seeded there, and re-seeded once it reaches beyond. The head's outline is the
  /// strongest texture there is, and it does not turn with the head: a patch over it sticks
  /// to it.
  double patch_inside_fraction = 0.85;
  /// A failed match tries once more, with a fresh template from the last frame's face-on part
  /// (the worn template is what failed, mostly: near the limb, deformed, fast motion), before
  /// the frame fails and its rotation is lost.
  bool retry_failed_matches = true;
  /// Re-seed the template once the matched patch's centre is seen
  /// this far from face-on (the angle between the sphere's normal there and the direction to
  /// the camera): nearer the limb the patch foreshortens and soon turns out of view. Degrees.
  double reseed_viewing_angle_deg = 40.0;
  /// ...or, seeding at the face blob's centre, once the patch's centre is farther than this
  /// from it, in the blob's standard deviations along that direction (the patch has slid off
  /// the face; a textured seed is anywhere on the head, and the viewing angle governs it).
  double reseed_offset_face_sd = 2.0;
  /// ...or once the patch's area has shrunk below this fraction of its seed's (foreshortened).
  double reseed_min_area_fraction = 0.5;
  /// The start. The paper assumes a face is first seen facing the camera, and starts its
  /// accumulation at yaw 0 (start_face_on false). true: a new face track (or one unseen for
  /// more than max_missed_frames frames) starts once its face is seen nearly face-on, its symmetry axis
  /// (below) within start_axis_tolerance_fraction head radii of the head's centre (about 15
  /// deg), at the symmetry's yaw asin(offset / radius); until then its frames fail as
  /// "other" (not yet seen face-on). A face that appears turned away, or a track the skin
  /// tracker starts on the back of a head, then does not start at a yaw it does not have.
  /// A face not seen face-on within start_timeout_s of its first frame starts anyway, at the
  /// yaw of its best symmetry axis (a guess: the axis of a face turned far drifts no farther
  /// than the search radius, about 20 deg), and the first face-on view anchors it however far
  /// off the guess was. Seconds. 10 s, not sooner: a customer who walks in side on is a face
  /// for seconds before facing the robot, and a guess that starts 80 deg off then follows the
  /// turn to the camera as far off (ci_torso_rgbd_two_users, 1 s: head yaw mean error 15.8
  /// deg; never: 3.2; paper002's bars: no worse by more than 1.4 points of success, and
  /// bartender_3 8.6 points better).
  bool start_face_on = true;
  double start_axis_tolerance_fraction = 0.25;
  double start_timeout_s = 10.0;
  /// Face-on anchoring. The accumulation drifts, and a turn it could not follow (the back of
  /// the head, a fast turn) leaves an offset that lasts. A face seen face-on is left-right
  /// mirror symmetric about the vertical through the head's centre: where the face's
  /// symmetry (zero-normalised correlation of the high-passed face with its mirror image,
  /// the best over axes within frontal_search_radius_fraction of the centre) is at least
  /// frontal_min_symmetry and its axis within frontal_axis_tolerance_fraction head radii of
  /// the head's centre, the head yaw is asin(offset / radius), a few degrees at most; the
  /// accumulation is reset to it if it is within frontal_max_correction_deg of face-on (the
  /// back of a head is symmetric too). false: the paper's accumulation alone.
  bool frontal_anchoring = true;
  double frontal_min_symmetry = 0.75;
  double frontal_axis_tolerance_fraction = 0.06;
  double frontal_search_radius_fraction = 0.35;
  double frontal_max_correction_deg = 60.0;
  /// The sphere's centre for a template: the head's outline's centre (false: the plain sphere),
  /// or at the height of the template's seed, so that the patch is on its equator (true): a
  /// head turns about a vertical axis, and its face below the skull is no nearer that axis
  /// than the skull's widest part, as a sphere would have it. It matters for seeds far from
  /// the head's centre: the face blob's (seed_at_texture false) is the mouth or the chin, at
  /// 60 deg latitude or below the skull's outline altogether, and is always on its equator.
  /// The textured seeds lie near the head's centre, and there the plain sphere is as good
  /// (within a frame of the paper's head-turning scenes either way) and exact for a sphere.
  bool patch_on_equator = false;
  /// The sphere's radius: breadth_weight times the head's breadth (the narrowest silhouette
  /// of the track, seen face-on or from behind) plus the rest times this frame's silhouette.
  /// A head is longer than it is broad: as it turns, its silhouette widens from its breadth to
  /// its length (with hair, more), while the face-on part of the head, where the patch is,
  /// stays nearer the turning axis than that. 0: this frame's silhouette, the paper's plain
  /// sphere; 1: the breadth. 0.5: of 0, 0.5, 0.7 and 1, the best over the paper's two
  /// head-turning scenes and three of other people, hair, light and distance (0 under-reads
  /// beyond 60 deg with hair, 1 over-reads a bald head at 1.2 m by a quarter).
  double breadth_weight = 0.5;
  /// A track classified as a face for this many frames stays a face, reported, through later
  /// frames the skin tracker classifies otherwise: a face does not turn into a hand, but the
  /// classifier's belief flips where only skin shows (the back of a bald head, the neck under
  /// the hair). Tracks classified otherwise from the start are never faces. 0: a face only in
  /// the frames classified as one (followed, not reported, in the others).
  int face_memory_frames = 15;
  /// A face missing from more than this many frames in a row (the skin tracker lost it, or
  /// called it a hand before face_memory_frames) has turned while nobody watched: when it comes
  /// back it starts again, as a new face (start_face_on). Frames: the frame-to-frame match is
  /// what breaks, whatever the frame rate.
  int max_missed_frames = 3;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// A skin blob the skin tracker found this frame.
struct FaceObservation {
  int track_id = 0;
  /// The centre and covariance of the blob's ellipse, pixels.
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  Eigen::Matrix2d shape_cov_px2 = Eigen::Matrix2d::Identity();
  /// Classified as a face this frame. A blob that is not starts nothing, but a track the
  /// tracker follows goes on through frames where its class is another: the back of a head
  /// shows only the neck's skin, and the classifier's belief may flip there while the head
  /// turns on (Options::face_memory_frames; FaceResult::reported says which frames count).
  bool is_face = true;
};

/// What the tracker made of one face this frame.
struct FaceResult {
  int track_id = 0;
  bool is_face = true;  ///< the observation's class this frame
  /// Reported as a face: classified one this frame, or a track that was one for
  /// face_memory_frames frames (only followed otherwise).
  bool reported = true;
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  ///< the face blob's centre (head_px)
  /// The accumulated yaw (radians, not wrapped), when this frame has one; otherwise failure
  /// and detail say why.
  bool has_yaw = false;
  double yaw_rad = 0.0;
  common::Failure failure = common::Failure::kUnspecified;
  std::string detail;
  // What it did, for tests and diagnostics.
  bool started = false;   ///< the accumulation (re)started this frame
  bool reseeded = false;  ///< the template was (re)seeded after this frame
  bool retried = false;   ///< the match failed and a fresh template from the last frame matched
  bool anchored = false;  ///< the face was seen face-on and the yaw reset to its symmetry's
  /// The face's mirror symmetry this frame (frontal anchoring): its axis's offset from the
  /// head's centre (pixels) and its correlation (-1 when not measured).
  double symmetry_offset_px = 0.0;
  double symmetry = -1.0;
  Affine patch;           ///< where the template is now (after any re-seed)
  LsmResult match;        ///< this frame's match (when there was a template to match)
  HeadCircle head;        ///< the head's outline used this frame
  double sphere_radius_px = 0.0;  ///< the head sphere's radius used this frame
};

class FaceTracker {
 public:
  explicit FaceTracker(const Options& options);
  /// Forgets every face.
  void Reset();
  /// One frame at time_s (seconds, increasing): `bgr` (CV_8UC3) and its foreground mask
  /// (CV_8U, non-zero = foreground, same size), seen by `camera` at T_world_camera, and the
  /// skin blobs found in it. Returns one result per face it follows (blobs classified as
  /// faces, and those of tracks it already follows), in the order given; valid until the next
  /// call.
  const std::vector<FaceResult>& Update(double time_s, const cv::Mat& bgr, const cv::Mat& foreground,
                                        const common::CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                                        const std::vector<FaceObservation>& faces);

 private:
  struct Face {
    int track_id = 0;
    int missed_frames = 0;       ///< frames in a row it was not among the faces
    double first_seen_s = 0.0;   ///< its (re)start
    int face_frames = 0;  ///< frames classified as a face
    bool accumulating = false;  ///< started: its yaw is known
    /// Started at start_timeout_s without a face-on view: its yaw is a guess until the first
    /// face-on view anchors it, whatever the correction (frontal_max_correction_deg guards a
    /// yaw that was seen, not guessed).
    bool yaw_guessed = false;
    double yaw_rad = 0.0;
    bool has_template = false;
    Template tmpl;
    double longitude_rad = 0.0;  ///< of the template's centre, on the sphere of its frame
    /// The template's sphere is centred at its seed's height (relative to the head's centre):
    /// the head turns about a vertical axis, and a patch's distance from it is the head's
    /// half-width whatever its height.
    double seed_row_offset_px = 0.0;
    bool has_head = false;
    HeadCircle head;             ///< smoothed
    int head_outliers = 0;       ///< consecutive frames whose circle was an outlier
    double breadth_radius_px = 0.0;  ///< the smallest head radius of the track
    /// This frame's and the last frame's pyramids (pyramids[current] is this frame's), and the
    /// last frame's head outline: a failed match retries from there.
    Pyramid pyramids[2];
    int current = 0;
    bool has_previous = false;
    HeadCircle previous_head;
    const Pyramid& pyramid() const { return pyramids[current]; }
    const Pyramid& previous_pyramid() const { return pyramids[1 - current]; }
  };
  // One face's frame; fills `out`.
  void UpdateFace(Face* face, const FaceObservation& obs, double time_s, const cv::Mat& bgr, const cv::Mat& foreground,
                  const common::CameraModel& camera, const Eigen::Isometry3d& T_world_camera, FaceResult* out);
  // A template for the face in `pyramid` (head outline `head`; foreground mask, or empty for
  // none), at a seed (Options::seed_at_texture), with its longitude and row offset; false with
  // out's failure.
  bool SeedIn(const Face& face, const Pyramid& pyramid, const cv::Mat& foreground, const HeadCircle& head,
              const FaceObservation& obs, const common::CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
              Template* tmpl, double* longitude_rad, double* row_offset_px, FaceResult* out);
  // Seeds the face's template in this frame's pyramid; false with out's failure.
  bool Seed(Face* face, const FaceObservation& obs, const cv::Mat& foreground, const common::CameraModel& camera,
            const Eigen::Isometry3d& T_world_camera, FaceResult* out);
  // Matches `tmpl` into this frame's pyramid and maps the match onto this frame's head sphere
  // (at row offset row_offset_px); false with out's failure.
  bool MatchInto(const Face& face, const Template& tmpl, double row_offset_px, const common::CameraModel& camera,
                 const Eigen::Isometry3d& T_world_camera, LsmResult* match, HeadSphere::Point* point,
                 FaceResult* out) const;
  // The face's head sphere for outline `head` at a template's row offset.
  std::optional<HeadSphere> SphereAt(const Face& face, const HeadCircle& head, double row_offset_px,
                                     const common::CameraModel& camera, const Eigen::Isometry3d& T_world_camera) const;
  int TemplateHalfSize(const FaceObservation& obs) const;

  Options options_;
  std::vector<Face> faces_;
  std::vector<FaceResult> results_;
  cv::Mat scratch_[3], head_mask_[2];
};

}  // namespace posebench::face_pose_lsm
