// Paper 002's face pose estimation (section II-F): head yaw from least-squares matching of the
// facial patch between consecutive frames.
//
// Faces come from paper 002's skin tracker (algorithms/skin_tracker, the library SkinTracker: one
// per colour camera, learning its background from the camera's empty-scene frames), as its face
// blobs. For each face track (face_tracker.h holds the per-camera tracker and every option):
//   - the template, a square patch of grey levels scaled to the face blob's size (lsm.h), is
//     seeded on the head's face-on part: at the face blob's centre as the paper says ("the
//     center of the detected blob ellipse"; Options::seed_at_texture false), or by default at
//     the best-textured patch within 25 deg of face-on, since a turned head's blob centre is
//     bare cheek or neck whose shading does not move with the surface;
//   - each frame it is matched into the next by affine LSM (eq. 4 to 6: zero-mean unit-variance
//     equalised, Gauss-Newton, coarse to fine), and the template is updated to the matched
//     patch of that frame ("updated the template in image frame n + 1 based on the estimated
//     affine parameters");
//   - the matched patch's centre, mapped onto the spherical head (head_sphere.h: the head's
//     outline from the skin tracker's foreground silhouette; the vertical perspective mapping,
//     the camera's distance in head radii from the outline's angular size and the camera's
//     intrinsics), has moved in longitude by the frame's differential rotation, and these
//     accumulate into the head yaw;
//   - when the patch nears the visible limb (its centre seen more than reseed_viewing_angle_deg
//     from face-on, or its corners reaching the head's outline) the template is re-seeded on the
//     face-on part and the accumulation goes on from there: how the yaw keeps growing past the
//     point where the first patch turns out of view (the paper reaches 120 deg);
//   - a match that fails is tried once more from a fresh template of the last frame, so that a
//     worn-out template does not cost the frame's rotation.
// The start: the paper assumes a face is first seen facing the camera and starts at yaw 0.
// Here a new face track (or one missing for more than max_missed_frames) starts once its face is seen
// nearly face-on, its left-right mirror symmetry axis near the head's centre, at the yaw that
// axis gives (Options::start_face_on; false: at once, at 0). The same symmetry re-anchors the
// accumulation whenever the face is seen face-on (Options::frontal_anchoring): a turn the LSM
// could not follow, behind the head or too fast, would otherwise leave an offset for good. A
// track classified as a face for a while stays one through frames the skin tracker classifies
// otherwise (the back of a head shows only skin or hair; Options::face_memory_frames).
//
// Per frame, each face with a yaw is a person (its camera, the face's track id) with head_yaw_rad
// (wrapped to (-pi, pi]) and head_px (the face blob's centre). A face whose frame failed is not
// reported: its match left the image or had no texture ("too few points"), diverged ("optimiser
// diverged"), did not converge ("not converged"), its head has no outline ("too few points"), or
// it was not yet seen face-on ("other"); its template is re-seeded and its yaw kept. A frame
// where no face has a yaw fails with the first face's reason, or as "no person found" when the
// skin tracker found no face at all.
#pragma once

#include <string>
#include <vector>

#include "algorithms/common/estimator.h"
#include "algorithms/face_pose_lsm/face_tracker.h"
#include "algorithms/skin_tracker/skin_tracker.h"

namespace posebench::face_pose_lsm {

class FacePoseLsmEstimator final : public common::DescribedEstimator<FacePoseLsmEstimator, Options> {
 public:
  static constexpr common::EstimatorDescriptor kDescriptor{
      .name = "face_pose_lsm",
      .description = "paper 002: head yaw from affine least-squares matching of the face patch between "
                     "frames (skin tracker's faces, pyramid, spherical head model), differential "
                     "rotations accumulated",
      .paper = "002",
      .needs = common::Input::kRgb | common::Input::kEmptyScene,
      .gives = common::OutputSet(common::Output::kHeadYaw),
  };

  explicit FacePoseLsmEstimator(const Options& options);
  void Reset(const common::Background& background) override;
  common::Estimate Process(const common::Observation& observation) override;

 private:
  struct CameraState {
    skin_tracker::SkinTracker skin;
    FaceTracker faces;
    explicit CameraState(const Options& options) : skin(options.skin), faces(options) {}
  };
  std::vector<CameraState> cameras_;  ///< one per camera, by index
  std::vector<std::vector<cv::Mat>> empty_frames_;
};

}  // namespace posebench::face_pose_lsm
