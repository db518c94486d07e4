// Motion: the body pose as a function of time, for one person.
//
// A motion is expressed in the person's own "placement frame": floor at y = 0, the person starts
// at the origin facing +Z (the body frame of algorithms/common/skeleton.h), unless a clip says
// otherwise (enter_view ends there instead). The scenario places it in the world with a
// T_world_placement (x, z, yaw). root_position_m includes the pelvis height, so the feet stand
// on the floor.
//
// Every Motion is deterministic and immutable after construction; Sample() allocates nothing,
// so one motion can be sampled from several threads.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "algorithms/common/skeleton.h"

namespace posebench::sim {

class Motion {
 public:
  virtual ~Motion();
  virtual double DurationS() const = 0;
  /// The pose at t_s, clamped to [0, DurationS()].
  virtual common::BodyPose Sample(double t_s) const = 0;
  virtual std::string Name() const = 0;
};

/// Where a person stands on the floor: position (x, z) and heading (yaw about +Y, radians,
/// 0 = facing +Z, + turns towards +X, i.e. to the person's left).
struct FloorPlacement {
  double x_m = 0.0;
  double z_m = 0.0;
  double yaw_rad = 0.0;
};

/// The floor placement of a pose: the root's (x, z) and the twist of the root rotation about
/// world +Y. The twist is used instead of the forward vector's heading because it stays
/// defined when the body lies on the floor (forward pointing up or down).
FloorPlacement PlacementOf(const common::BodyPose& pose);

/// pose moved rigidly by the floor transform `by` (rotate about +Y by by.yaw, then translate).
common::BodyPose ApplyPlacement(const FloorPlacement& by, const common::BodyPose& pose);

/// The floor transform a∘b (b applied first) and the inverse of a.
FloorPlacement Compose(const FloorPlacement& a, const FloorPlacement& b);
FloorPlacement Inverse(const FloorPlacement& a);

/// Blends two poses: root position lerped, root rotation slerped, and every joint's rotation
/// slerped (built from its DOF with common::JointRotation) and decomposed back into DOF angles.
/// Of the two equivalent angle triples of a 3-DOF joint the one nearest the linearly
/// interpolated angles is kept, so a blend never flips a shoulder through the far solution.
/// w = 0 gives a, w = 1 gives b.
void BlendPoses(const common::BodyPose& a, const common::BodyPose& b, double w,
                common::BodyPose* out);

/// 3t^2 - 2t^3 on [0, 1], clamped outside: zero velocity at both ends.
double SmoothStep(double t);

struct Keyframe {
  double time_s = 0.0;
  common::BodyPose pose;
};

/// Interpolates keyframes: between two keys the local parameter is eased with SmoothStep (the
/// body comes to rest at every key, as a hand-made pose clip should), the root translation is
/// lerped and every rotation slerped (BlendPoses). Before the first key and after the last the
/// pose is held.
class KeyframeMotion final : public Motion {
 public:
  /// keys must be non-empty and sorted by strictly increasing time_s (asserted); the motion
  /// runs from 0 to the last key's time.
  KeyframeMotion(std::string name, std::vector<Keyframe> keys, bool ease = true);
  double DurationS() const override;
  common::BodyPose Sample(double t_s) const override;
  std::string Name() const override { return name_; }

 private:
  std::string name_;
  std::vector<Keyframe> keys_;
  bool ease_;
};

/// Plays parts one after another. Each part continues from where the previous ended: its
/// placement frame is moved so that its first pose's floor placement equals the previous part's
/// last (root position on the floor and heading carry over; the height does not, each clip keeps
/// its own feet on the floor). Across each boundary the poses are cross-faded over blend_s
/// (centred on the boundary, so the total duration is the sum of the parts').
std::unique_ptr<Motion> MakeSequence(std::vector<std::unique_ptr<Motion>> parts,
                                     double blend_s = 0.2);

/// The placement frame MakeSequence gives the part `next` that follows `previous` (which plays
/// in previous_placement): the frame in which next's first pose stands on the floor where
/// previous's last pose ended. The first part keeps its own frame (identity).
FloorPlacement NextPartPlacement(const FloorPlacement& previous_placement, const Motion& previous,
                                 const Motion& next);

}  // namespace posebench::sim
