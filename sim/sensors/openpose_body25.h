// OpenPose's BODY_25 keypoint detector as a sensor of the world.
//
// OpenPose is not run: its output is made from the true body (sim::BodyHistory) through the
// error model below, in image pixels of the detector's camera (pinhole or fish-eye, projected
// with the camera model's own projection, common::Project), so that an estimator that starts
// from BODY_25 keypoints (paper 003) never sees the truth itself. OpenPose works frame by
// frame: nothing here depends on earlier frames except the clutter's false-person process.
//
// The error model, each part set by OpenPoseBody25Options:
//  - Keypoints. Body25FromBody: the 25 keypoints placed on the true body (see there).
//  - Size. A person's size is the longer side of the bounding box of their projected
//    keypoints, pixels (the height for someone standing, the length for someone lying).
//    People smaller than min_person_size_px are missed.
//  - Pixel noise. Isotropic Gaussian per keypoint with sigma_px = noise_floor_px +
//    noise_fraction_of_size * size: relative to the person (sigma / size = noise_floor_px /
//    size + noise_fraction_of_size) it grows as the person gets smaller in the image.
//  - Confidence. Visible keypoints get a uniform confidence in [min_confidence,
//    max_confidence]. Keypoints hidden behind another person or a prop (sim::ViewPoint, the
//    ground truth's occlusion test) or outside the image are missing: confidence 0 at (0, 0),
//    as OpenPose writes them. Keypoints hidden by the person's own body (an arm behind the
//    torso) are still guessed, with confidence times self_hidden_confidence_scale and twice
//    the noise. The nose and eyes are missing when the face points more than
//    face_hidden_angle_deg away from the camera; an ear when its outward direction points
//    more than ear_hidden_angle_deg away. People with fewer than min_keypoints keypoints are
//    missed.
//  - Left/right swaps. Per person and frame, every left keypoint trades places with its right
//    counterpart with a probability that depends on |torso yaw|: frontal, side-on (beyond
//    side_on_yaw_deg) or back-facing (beyond back_facing_yaw_deg).
//  - False people. Each person-sized clutter box (DetectorFrame::clutter whose height and
//    horizontal extent are in the clutter_* ranges) whose projection is at least
//    min_person_size_px high is seen as a person with probability false_person_probability,
//    through a temporally correlated process (value noise with knots every false_person_time_s:
//    a false person stays for a while and comes back). It is a partial standing skeleton in
//    the projected box: each keypoint kept with probability false_keypoint_fraction, with a
//    confidence in [false_min_confidence, false_max_confidence].
//
// Determinism: the output for frame f is a pure function of (frame.seed, frame.camera_index,
// f), the options, the BodyHistory and the clutter; the draws come from sim::DetectorRandom
// streams keyed by (seed, name, camera, person or prop, frame or knot).
//
// Output order: the people in person-index order, then false people in clutter order.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/detections.h"
#include "algorithms/common/option_fields.h"
#include "sim/sensors/detector_input.h"

namespace posebench::sim {

/// Set by name as openpose_body25.NAME in a camera's detector options. Angles in degrees
/// (people type them), lengths in metres, image sizes in pixels.
struct OpenPoseBody25Options {
  // --- Who is found.
  /// People (and clutter boxes) whose longer image side is smaller than this are missed,
  /// pixels. Assumed: OpenPose at its default 656x368 network input loses people of a few
  /// tens of pixels.
  double min_person_size_px = 48.0;
  /// People with fewer detected keypoints than this are missed. Assumed.
  int min_keypoints = 3;

  // --- Pixel noise: sigma_px = noise_floor_px + noise_fraction_of_size * size_px.
  /// Noise that remains for a large person, pixels. Assumed (sub-pixel heat-map peaks are
  /// interpolated; about a pixel is left).
  double noise_floor_px = 1.0;
  /// Noise per pixel of person size. Assumed: 1 % of the person size, the order of COCO's
  /// per-keypoint spread of human annotators (kappa 0.025-0.107 of the object scale, COCO
  /// keypoint evaluation, from memory) scaled down for a good detector.
  double noise_fraction_of_size = 0.01;

  // --- Confidence.
  /// Range of visible keypoints' confidences. Assumed (issue 9: "visible ~0.6-0.9").
  double min_confidence = 0.6;
  double max_confidence = 0.9;
  /// Confidence factor for keypoints hidden by the person's own body. Assumed.
  double self_hidden_confidence_scale = 0.5;
  /// The nose and eyes are missing when the head faces more than this away from the camera,
  /// degrees. Assumed (the face is gone beyond profile).
  double face_hidden_angle_deg = 90.0;
  /// An ear is missing when its outward direction points more than this away from the
  /// camera, degrees (90 = an ear seen edge-on in a frontal view). Assumed.
  double ear_hidden_angle_deg = 110.0;

  // --- Left/right swaps, probability per person and frame.
  /// Assumed: rare for frontal people, commoner side-on and from behind, where the face does
  /// not tell the sides apart.
  double swap_probability_frontal = 0.01;
  double swap_probability_side_on = 0.05;
  double swap_probability_back_facing = 0.15;
  /// |torso yaw| beyond which a person counts as side-on, and as back-facing, degrees.
  /// Assumed.
  double side_on_yaw_deg = 60.0;
  double back_facing_yaw_deg = 120.0;

  // --- False people on person-sized clutter.
  /// Person-like clutter: box height and longer horizontal side ranges, metres. Assumed (a
  /// coat stand, a tall plant, a lamp: as tall as a child to a tall adult, no wider than a
  /// person with outstretched arms).
  double clutter_min_height_m = 1.0;
  double clutter_max_height_m = 2.1;
  double clutter_min_width_m = 0.15;
  double clutter_max_width_m = 1.0;
  /// Fraction of the time a person-like prop in view is seen as a person. Assumed.
  double false_person_probability = 0.1;
  /// Correlation time (knot spacing) of the false-person process, seconds. Assumed.
  double false_person_time_s = 1.0;
  /// Fraction of a false person's keypoints that are given. Assumed.
  double false_keypoint_fraction = 0.4;
  /// Range of a false person's keypoint confidences. Assumed (low: OpenPose's false
  /// positives come from weak part heat maps).
  double false_min_confidence = 0.05;
  double false_max_confidence = 0.35;

  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// The 25 BODY_25 keypoints on the true body, noise-free, in the sample's camera frame
/// (metres). h is the distance from skullbase to the top of the skull; offsets are in the
/// head frame R_camera_head (x the person's left, y up, z forward) from skullbase:
///   nose  (0, 0.13 h, 0.50 h)          eyes  (+-0.16 h, 0.40 h, 0.42 h)
///   ears  (+-0.38 h, 0.30 h, 0)        (h = 0.196 m for a 1.75 m avatar)
/// Neck: the shoulders' midpoint (OpenPose's neck). MidHip: the hips' midpoint. Shoulders,
/// elbows, wrists, hips, knees, ankles: the joints. Heels: the heel end sites. The big toe is
/// the toe end site moved 2 cm medially; the small toe 3.5 cm laterally and 2 cm back from
/// the toe end site (medial / lateral across the foot's heel-to-toe line, about the torso's
/// up axis).
std::array<Eigen::Vector3d, common::kNumBody25> Body25FromBody(const BodySample& body);

/// One detector for one camera. Stateless: Detect may be called for any frame in any order.
class OpenPoseBody25Model final {
 public:
  /// options must be valid (IsValid); checked by assertion.
  explicit OpenPoseBody25Model(const OpenPoseBody25Options& options);

  /// The people OpenPose reports in this frame. frame.bodies must be set; depth_m / person_id
  /// may be empty (then nothing is occluded).
  std::vector<common::KeypointDetection> Detect(const DetectorFrame& frame) const;

  const OpenPoseBody25Options& options() const { return options_; }

 private:
  bool DetectPerson(const DetectorFrame& frame, int person, common::KeypointDetection* out) const;
  bool DetectFalsePerson(const DetectorFrame& frame, const ClutterBox& box,
                         common::KeypointDetection* out) const;

  OpenPoseBody25Options options_;
};

}  // namespace posebench::sim
