// Scenario files: what a sequence contains (people and their motion, props, room, light,
// cameras and sensors, frame count and rate, seed). The schema is documented in
// scenarios/README.md; LoadScenario checks every key and value and names the file, line and
// key of anything wrong.
//
// Units as typed by a person: metres (keys end in _m), degrees (_deg), seconds (_s). Internally
// the world converts to radians.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/anthropometry.h"
#include "algorithms/common/camera.h"
#include "sim/avatar/avatar_preset.h"
#include "sim/sensors/kinect_skeleton.h"
#include "sim/sensors/openpose_body25.h"

namespace posebench::sim {

/// One piece of a person's motion: a procedural clip or a BVH file.
struct MotionSpec {
  std::string clip;                  ///< clip name (see `posebench list clips`); empty for BVH
  std::string bvh_path;              ///< resolved path of a BVH file; empty for a clip
  double duration_s = 0.0;           ///< 0 = the clip's default
  double speed_mps = 0.0;            ///< walking speed; 0 = the clip's default
  double angle_deg = 0.0;            ///< clip-specific angle (turn, bend), 0 = default
  std::string side;                  ///< "left", "right", "both" or empty (clip default)
  std::vector<Eigen::Vector2d> path_xz_m;  ///< floor path for walking clips, placement frame
  double hold_s = 0.0;               ///< hold time per step (head_turn, turn_in_place)
  /// lift_bottle: the index (in Scenario::props, 0-based) of the bottle the hand grabs; -1 =
  /// none. The parser checks that it names a bottle and that only lift_bottle has one.
  int prop = -1;
  int first_frame = 0;               ///< BVH frame range
  int last_frame = -1;               ///< -1 = to the end
  /// BVH joints by avatar joint name (l_hip: "Thigh.L"), for rigs no built-in scheme knows
  /// (sim/motion/bvh_joint_map.h); empty = detect the scheme.
  std::map<std::string, std::string> bvh_joint_map;
  int line = 0;                      ///< line in the scenario file, for messages
};

/// A person's appearance over the preset's (`look:`): every field that is set replaces the
/// preset's AvatarAppearance value, nullopt keeps it, so a scenario can dress a body in other
/// skin tones, clothes and hair without a new preset. Colours are sRGB in [0, 1]. Only for
/// generated bodies: a mesh_file brings its own look.
struct LookSpec {
  std::optional<Eigen::Vector3f> skin_rgb;
  std::optional<Eigen::Vector3f> shirt_rgb;
  std::optional<Eigen::Vector3f> shirt_rgb2;  ///< second colour of the pattern
  std::optional<AvatarAppearance::Pattern> shirt_pattern;
  std::optional<AvatarAppearance::Sleeves> sleeves;
  std::optional<Eigen::Vector3f> trousers_rgb;
  std::optional<Eigen::Vector3f> hair_rgb;
  std::optional<AvatarAppearance::Hair> hair;
  std::optional<Eigen::Vector3f> shoe_rgb;

  /// Whether any field is set.
  bool Any() const;
  /// False, with the field and why, when a colour is outside [0, 1] (the parser checks it too;
  /// a Scenario built in code may not have been parsed).
  bool IsValid(std::string* why) const;
  /// Replaces the fields that are set in `look`.
  void ApplyTo(AvatarAppearance* look) const;
};

struct PersonSpec {
  std::string preset = "default";   ///< an avatar preset (`posebench list presets`)
  common::Anthropometry body;        ///< the preset's, with the file's overrides applied
  bool body_overridden = false;
  /// A rigged mesh to use instead of the preset's generated body: a glTF written by
  /// `posebench avatar`, or any rig assimp reads (FBX, DAE, glTF, ...) with H-anim, Mixamo or
  /// BVH-style bone names. Resolved like BVH paths; empty = generate from the preset.
  std::string mesh_file;
  LookSpec look;                     ///< over the preset's appearance; unset with a mesh_file
  double start_x_m = 0.0;            ///< placement on the floor (world x, z) and heading
  double start_z_m = 0.0;
  double start_yaw_deg = 0.0;        ///< 0 = facing world +Z
  std::vector<MotionSpec> motion;    ///< played in sequence; empty = stand
  int line = 0;
};

struct PropSpec {
  std::string kind;                  ///< `posebench list props`
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< footprint centre on the floor
  double yaw_deg = 0.0;              ///< about world +Y
  std::map<std::string, double> params;   ///< kind-specific numbers (sizes, door angle)
  std::optional<Eigen::Vector3d> color_rgb;  ///< sRGB 0..1
  /// Door angle over time for an articulated prop: (time_s, angle_deg) keys, linear.
  std::vector<std::pair<double, double>> door_keys_deg;
  /// Whether the prop is in the cameras' empty-scene frames (CameraSpec::background_frames).
  /// false: it was put out after the background was learnt, so a tracker that learns its
  /// background from those frames sees it as foreground (paper 002's bottles on the bar).
  bool in_empty_scene = true;
  int line = 0;
};

struct RoomSpec {
  bool floor = true;
  bool walls = true;
  bool ceiling = true;
  bool clutter = true;
  Eigen::Vector3d size_m = Eigen::Vector3d(8.0, 3.0, 8.0);  ///< x, y (height), z
};

/// A scripted illumination change: from time_s, over ramp_s, scale the lights linearly.
struct LightChange {
  double time_s = 0.0;
  double ramp_s = 0.0;
  double ambient_scale = 1.0;
  double directional_scale = 1.0;
};

struct LightSpec {
  Eigen::Vector3d ambient_rgb = Eigen::Vector3d(0.38, 0.38, 0.38);
  Eigen::Vector3d directional_rgb = Eigen::Vector3d(0.72, 0.72, 0.68);
  Eigen::Vector3d direction_to_light = Eigen::Vector3d(0.4, 1.0, 0.6);  ///< world, any length
  bool shadows = true;
  std::vector<LightChange> changes;
};

enum class RigKind { kStatic, kRobot, kTiltingHead };

struct SensorSpec {
  bool depth = true;            ///< produce a depth image (pinhole cameras only)
  bool depth_noise = true;      ///< structured-light noise; false = exact depth
  bool rgb_noise = true;        ///< sensor noise on the colour image
  double exposure_gain = 1.0;   ///< multiplies linear intensity
};

/// The person detectors a camera declares (`detectors: [kinect_skeleton, openpose_body25]`,
/// options by name): sensors of the world whose output reaches estimators as observation
/// channels (common::Detections). nullopt = the camera has no such detector.
struct DetectorsSpec {
  std::optional<KinectSkeletonOptions> kinect_skeleton;    ///< sim/sensors/kinect_skeleton.h
  std::optional<OpenPoseBody25Options> openpose_body25;    ///< sim/sensors/openpose_body25.h

  bool Any() const { return kinect_skeleton || openpose_body25; }
  /// The declared detectors' names (common::kKinectSkeletonName, ...), in that fixed order.
  std::vector<std::string> Names() const;
};

/// Every detector a scenario may declare, in the order Names() lists them.
std::vector<std::string> DetectorNames();

struct CameraSpec {
  std::string name = "camera";
  common::CameraModel model = common::PinholeCamera::KinectV1();
  RigKind rig = RigKind::kStatic;
  // kStatic: camera centre and the point it looks at (world); up is world +Y.
  Eigen::Vector3d position_m = Eigen::Vector3d(0.0, 1.2, 3.0);
  Eigen::Vector3d look_at_m = Eigen::Vector3d(0.0, 1.0, 0.0);
  // kRobot and kTiltingHead: the robot's base on the floor, heading and the camera height.
  Eigen::Vector2d robot_xz_m = Eigen::Vector2d(0.0, 3.0);
  double robot_yaw_deg = 180.0;     ///< 180 = the robot faces world -Z (towards the origin)
  double height_m = 1.2;            ///< camera centre (robot) or tilt axis (tilting head)
  double pitch_deg = 0.0;           ///< kRobot: fixed downward pitch (+ = down)
  // kTiltingHead: the camera sits at axis_to_camera_m from the tilt axis (in the head frame:
  // x right, y down, z forward) and the head pitches about its x axis through the listed angles,
  // each held for tilt_hold_s, cycling (paper 003's discrete tilt angles; + = down).
  Eigen::Vector3d axis_to_camera_m = Eigen::Vector3d(0.0, -0.05, 0.08);
  std::vector<double> tilt_deg = {0.0};
  double tilt_hold_s = 1.0;
  SensorSpec sensor;
  /// Frames of the empty scene (no people; props, room, light and this camera's pose as at
  /// t = 0) through the same sensor noise, recorded before the sequence starts and handed to
  /// estimators at Reset (common::Background). 0 = none; at most kMaxBackgroundFrames.
  int background_frames = 0;
  /// Simulated person detectors on this camera (kinect_skeleton needs depth).
  DetectorsSpec detectors;
  int line = 0;
};

/// The most empty-scene frames a camera may ask for (40 s at 15 fps).
inline constexpr int kMaxBackgroundFrames = 600;

struct Scenario {
  std::string name;            ///< defaults to the file's stem
  std::string description;
  std::string source_path;     ///< the file it was read from
  double fps = 15.0;
  int frames = 60;
  std::uint64_t seed = 1;
  RoomSpec room;
  LightSpec light;
  std::vector<PersonSpec> people;
  std::vector<PropSpec> props;
  std::vector<CameraSpec> cameras;

  double TimeS(int frame) const { return frame / fps; }
};

/// A list of scenarios run together (scenarios/*.yaml with a `suite:` key).
struct Suite {
  std::string name;
  std::string source_path;
  std::vector<std::string> scenario_paths;  ///< resolved
};

/// Directories searched, in order, for relative asset and BVH paths: the scenario file's own
/// folder, then the data folder's assets/mocap and assets (sim/data_root.h).
std::vector<std::string> DataSearchPath(const std::string& scenario_path);

bool LoadScenario(const std::string& path, Scenario* out, std::string* error);
/// Parses YAML text as if read from `path` (for tests and generated scenarios).
bool ParseScenario(const std::string& text, const std::string& path, Scenario* out,
                   std::string* error);
bool IsSuiteFile(const std::string& path);
bool LoadSuite(const std::string& path, Suite* out, std::string* error);

}  // namespace posebench::sim
