// The procedural clip library: the motions the papers test, built for a body's segment lengths
// (pelvis height with the feet on the floor, step length and seat height all follow from them).
//
// Clips and their defaults (duration_s = 0 takes the default duration):
//   stand             upright with breathing (spine flexion) and a slow sway; 5 s.
//   raise_hand        one arm (side) forward-up to 170 deg shoulder flexion, held, lowered; 4 s.
//   raise_both_hands  both arms, as raise_hand; 4 s.
//   point_sideways    one arm (side) abducted to angle_deg (default 90), elbow straight; 4 s.
//   wave              one arm (side) up with the forearm vertical, waving at 1.5 Hz; 4 s.
//   hand_to_face      one hand (side) to the face, as if drinking from a glass or scratching the
//                     nose: the wrist comes up 0.11 H in front of the skull base at about its
//                     height (arm angles fitted to the body when the clip is built), the hand
//                     pointing up over mouth, nose and eyes, so that in a frontal image the
//                     hand's skin merges with the face's; the head tips back 6 deg; held hold_s
//                     (1 s), lowered; 3 s.
//   lift_bottle       one hand (side) grabs a bottle (prop, ClipParams::prop), lifts it towards
//                     the mouth as if drinking, holds it there hold_s (2 s) and puts it back
//                     where it stood: the palm (half-way along the hand, the hand continuing the
//                     forearm: the skeleton has no wrist DOF) reaches the bottle's near side at
//                     40 % of its height over 1.2 s, the trunk leaning over it (half at the
//                     hips, half in the spine, up to 35 deg) where 95 % of the straight arm does
//                     not reach; grips 0.3 s; lifts over 1 s, upright again, the palm 0.6 x the
//                     bottle's height in front of the mouth, the elbow's swivel (the arm's one
//                     free turn) the one that points the bottle's neck nearest at the mouth, the
//                     head tipping back 8 deg; and the same back. The clip starts at the origin
//                     facing +Z in
//                     the base pose, without idle sway (so the pose at the grasp and at the
//                     release is the same and the bottle returns exactly); ClipGrasp says when
//                     the hand holds it. Fails, naming prop, when the bottle is out of reach
//                     even leaning. 7.4 s with the default hold.
//   turn_torso        torso yaw relative to the feet 0 -> +angle_deg -> 0 -> -angle_deg -> 0
//                     (default 90), holding hold_s (1 s) at each extreme; 8 s. The turn is
//                     shared: vl5 and vc7 twist take 40 % of the angle each (36 deg at 90, under
//                     their 45 deg limits) and the pelvis the remaining 20 % by root yaw, which
//                     the hips' internal/external rotation cancels so the feet keep facing +Z.
//                     The torso yaw relative to the feet is therefore the full angle; relative
//                     to the pelvis it is 80 % of it.
//   bend_forward      trunk pitched forward by angle_deg (default 90: half at the hips, half in
//                     the spine), the arms hanging vertically, and back up; 5 s.
//   stretch           both arms up, spine and head extended; 4 s.
//   walk_line         walks distance_m (4 m) along +Z at speed_mps (1.0), then stands.
//   walk_rectangle    walks around a size_m (2 x 3 m: x by z) rectangle and back to the start,
//                     turning towards side ("left": the first corner turns to +X, the person's
//                     left; "right": towards -X).
//   follow_path       walks the polyline path_xz_m (placement frame; at least 2 points; the
//                     walk starts at path_xz_m[0] facing the first segment).
//                     Walking clips: the gait phase follows the distance walked and the stance
//                     foot moves back under the hip at the walking speed (so it stays planted
//                     to within a few cm/s), step length scales with leg length and
//                     sqrt(speed), speed ramps up and down over 0.6 s, and the heading follows
//                     the path tangent smoothed over +-0.35 m, which rounds the corners. The
//                     default duration is the time the walk takes plus 0.5 s standing; a longer
//                     duration_s stands at the end, a shorter one cuts the walk.
//   turn_in_place     turns through the 8 headings 0, 45, ..., 315 deg (towards +X, the left,
//                     for side "left"; the default "right" turns to -X), hold_s (1 s) at each,
//                     0.8 s per turn with a small step; ends facing the start again.
//   sit_on_chair      stands, sits down onto a seat of seat_height_m (0 = 0.45 m * H / 1.75 m)
//                     behind the start (feet stay planted; the pelvis moves back and down by
//                     two-link leg IK with a forward lean), sits hold_s (3 s), and stands up
//                     again if stand_up (true). 2 s per transition.
//   lie_face_up       lying on the back on the floor, head towards -Z, pelvis at y = 0.1 m *
//                     H / 1.75 m (half the body's depth); 5 s. Lying clips start lying.
//   lie_face_down     lying on the front, head towards +Z; 5 s.
//   lie_arm_out       lying on the back with one arm (side) out at 90 deg; 5 s.
//   enter_view        walks distance_m (3 m) in from the person's side (side "right": from -X,
//                     the right of a person facing +Z, walking towards +X; "left": from +X) to
//                     the origin and turns to face +Z. It is the one clip that ends, not
//                     starts, at the origin facing +Z; it starts at (-+distance_m, 0) facing
//                     along the walk.
//   leave_view        starts at the origin facing +Z, turns to side and walks distance_m out.
//   head_turn         head yaw 0 -> +180 in +10 deg steps, back to 0, then 0 -> -180 in -10 deg
//                     steps (side "both"; "left" = only +, "right" = only -), holding hold_s
//                     (0.2 s) at every step with 0.15 s per step. Head yaw is the heading of the
//                     skullbase frame's forward axis relative to the initial facing (+Z) of the
//                     placement frame (+ = towards +X, the person's left). The turn is the
//                     skullbase twist (40 %, at most 70 deg), vc7 twist (10 %, at most 18 deg)
//                     and the rest root yaw, so at 180 deg the whole body has turned away.
//
// All clips keep every DOF inside common::GetDofInfo's limits; the standing and walking clips
// put the lowest heel or toe on the floor in every frame.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/anthropometry.h"
#include "sim/motion/motion.h"

namespace posebench::sim {

/// A bottle as lift_bottle needs it, in the clip's own placement frame (metres; floor y = 0,
/// the person starting at the origin facing +Z: the frame where the clip starts, which in a
/// sequence is where the previous part ended, sim/motion/motion.h).
struct ClipProp {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< the centre of its base
  double height_m = 0.25;
  double radius_m = 0.035;
};

/// When a clip holds a prop (lift_bottle), in clip time (seconds from the clip's start): the
/// hand closes on it at grasp_s and lets it go at release_s. The body's pose at release_s equals
/// its pose at grasp_s, so a prop carried rigidly by the hand from grasp_s to release_s is put
/// back exactly where it was picked up.
struct ClipGrasp {
  bool holds = false;      ///< false: the clip holds nothing
  double grasp_s = 0.0;
  double release_s = 0.0;
  bool left = false;       ///< which hand (the person's own left)
};

struct ClipParams {
  std::string name;            ///< one of ClipNames()
  double duration_s = 0.0;     ///< 0 = the clip's default
  double speed_mps = 1.0;      ///< walking clips: walking speed, in (0, 2.5]
  double angle_deg = 0.0;      ///< 0 = the clip's default (turn_torso 90, bend_forward 90,
                               ///< point_sideways 90)
  std::vector<Eigen::Vector2d> path_xz_m;  ///< follow_path: the polyline on the floor
  std::string side = "";       ///< "" = the clip's default ("right"; head_turn "both")
  int repeats = 1;             ///< how many times the clip's action repeats (raise_hand, wave,
                               ///< hand_to_face, turn_torso, bend_forward, stretch,
                               ///< walk_rectangle laps)
  double distance_m = 0.0;     ///< walk_line 4 m, enter_view / leave_view 3 m (0 = default)
  Eigen::Vector2d size_m = Eigen::Vector2d(2.0, 3.0);  ///< walk_rectangle: x by z
  double hold_s = -1.0;        ///< holds (< 0 = the clip's default)
  double seat_height_m = 0.0;  ///< sit_on_chair: 0 = 0.45 m scaled by H / 1.75 m
  bool stand_up = true;        ///< sit_on_chair: stand up again at the end
  std::uint64_t seed = 0;      ///< phases of the idle sway and breathing
  /// lift_bottle: the bottle to grab (required there, ignored by other clips).
  std::optional<ClipProp> prop;
};

/// The names MakeClip knows, in documentation order (the names of its table of builders).
const std::vector<std::string>& ClipNames();

/// Builds a clip; nullptr with *error naming the clip and the problem (an unknown name lists
/// the known ones) when the parameters are invalid. grasp, when given, says when the clip holds
/// a prop (holds false for every clip but lift_bottle).
std::unique_ptr<Motion> MakeClip(const ClipParams& params, const common::SegmentLengths& lengths,
                                 std::string* error, ClipGrasp* grasp = nullptr);

}  // namespace posebench::sim
