// Body dimensions from stature with the Drillis-Contini proportions (Winter, "Biomechanics and
// Motor Control of Human Movement", fig. 4.1), as fractions of body height H, plus paper 001's
// global scale g (all lengths) and width factor s (flesh only, not the skeleton).
//
// The lengths are joint-centre distances: shoulder width between the shoulder joints, thigh
// from hip to knee joint, and so on; hip width is the outer width across the hips, and the hip
// joints sit one thigh radius inside it on each side.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "algorithms/common/skeleton.h"

namespace posebench::common {

/// Drillis-Contini fractions of H.
struct DrillisContini {
  static constexpr double kShoulderWidth = 0.259;
  static constexpr double kHipWidth = 0.191;
  static constexpr double kUpperArm = 0.186;
  static constexpr double kForearm = 0.146;
  static constexpr double kHand = 0.108;
  static constexpr double kThigh = 0.245;
  static constexpr double kShank = 0.246;
  static constexpr double kFoot = 0.152;
  static constexpr double kHead = 0.130;  ///< chin to top of head
  static constexpr double kHipToShoulder = 0.288;
  static constexpr double kAnkleHeight = 0.039;  ///< floor to ankle joint
  // Not in the table, chosen for a natural figure: radii as fractions of H (times s).
  static constexpr double kThighRadius = 0.048;
};

/// Segment lengths in metres; the names are also the keys of per-segment overrides.
struct SegmentLengths {
  double shoulder_width_m = 0;
  double hip_width_m = 0;
  double upper_arm_m = 0;
  double forearm_m = 0;
  double hand_m = 0;
  double thigh_m = 0;
  double shank_m = 0;
  double foot_m = 0;
  double head_m = 0;
  double hip_to_shoulder_m = 0;
  double ankle_height_m = 0;

  /// Pointer to the field named key ("upper_arm", "thigh", ...), or nullptr.
  double* Field(const std::string& key);
  const double* Field(const std::string& key) const;
  static const std::vector<std::string>& Keys();
};

struct Anthropometry {
  double height_m = 1.75;     ///< stature H
  double global_scale = 1.0;  ///< paper 001's g: multiplies every length
  double width_factor = 1.0;  ///< paper 001's s: multiplies every flesh radius and width
  /// Per-segment lengths in metres that replace the table's (before g is applied).
  std::map<std::string, double> overrides_m;

  bool IsValid(std::string* error) const;
  /// Table lengths times H, with overrides, times g.
  SegmentLengths Lengths() const;
  /// Effective stature g * H.
  double ScaledHeight() const { return global_scale * height_m; }
};

/// The skeleton in the zero pose for these lengths. The root (pelvis centre) sits at the hip
/// joints' height, ankle_height + shank + thigh above the floor.
SkeletonModel MakeSkeleton(const SegmentLengths& lengths);
/// Height of humanoid_root above the floor in the zero pose.
double RootHeight(const SegmentLengths& lengths);

}  // namespace posebench::common
