#include "algorithms/common/anthropometry.h"

#include <vector>

namespace posebench::common {
namespace {

struct FieldEntry {
  const char* key;
  double SegmentLengths::*member;
  double fraction;
};

const FieldEntry kFields[] = {
    {"shoulder_width", &SegmentLengths::shoulder_width_m, DrillisContini::kShoulderWidth},
    {"hip_width", &SegmentLengths::hip_width_m, DrillisContini::kHipWidth},
    {"upper_arm", &SegmentLengths::upper_arm_m, DrillisContini::kUpperArm},
    {"forearm", &SegmentLengths::forearm_m, DrillisContini::kForearm},
    {"hand", &SegmentLengths::hand_m, DrillisContini::kHand},
    {"thigh", &SegmentLengths::thigh_m, DrillisContini::kThigh},
    {"shank", &SegmentLengths::shank_m, DrillisContini::kShank},
    {"foot", &SegmentLengths::foot_m, DrillisContini::kFoot},
    {"head", &SegmentLengths::head_m, DrillisContini::kHead},
    {"hip_to_shoulder", &SegmentLengths::hip_to_shoulder_m, DrillisContini::kHipToShoulder},
    {"ankle_height", &SegmentLengths::ankle_height_m, DrillisContini::kAnkleHeight},
};

}  // namespace

double* SegmentLengths::Field(const std::string& key) {
  for (const auto& f : kFields) {
    if (key == f.key) return &(this->*f.member);
  }
  return nullptr;
}

const double* SegmentLengths::Field(const std::string& key) const {
  return const_cast<SegmentLengths*>(this)->Field(key);
}

const std::vector<std::string>& SegmentLengths::Keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& f : kFields) k.push_back(f.key);
    return k;
  }();
  return keys;
}

bool Anthropometry::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(height_m >= 0.5 && height_m <= 2.5)) return fail("height_m must be in [0.5, 2.5] m");
  if (!(global_scale >= 0.5 && global_scale <= 1.5)) return fail("global_scale g must be in [0.5, 1.5]");
  if (!(width_factor >= 0.5 && width_factor <= 2.0)) return fail("width_factor s must be in [0.5, 2.0]");
  SegmentLengths probe;
  for (const auto& [key, value] : overrides_m) {
    if (!probe.Field(key)) {
      std::string known;
      for (const auto& k : SegmentLengths::Keys()) known += (known.empty() ? "" : ", ") + k;
      return fail("unknown segment '" + key + "' (expected one of: " + known + ")");
    }
    if (!(value > 0.0 && value < 1.5)) return fail("segment '" + key + "' must be in (0, 1.5) m");
  }
  return true;
}

SegmentLengths Anthropometry::Lengths() const {
  SegmentLengths l;
  for (const auto& f : kFields) {
    const auto it = overrides_m.find(f.key);
    const double base = it != overrides_m.end() ? it->second : f.fraction * height_m;
    l.*f.member = global_scale * base;
  }
  return l;
}

double RootHeight(const SegmentLengths& l) { return l.ankle_height_m + l.shank_m + l.thigh_m; }

SkeletonModel MakeSkeleton(const SegmentLengths& l) {
  SkeletonModel m;
  auto off = [&](Joint j, double x, double y, double z) {
    m.offset_in_parent_m[Index(j)] = Eigen::Vector3d(x, y, z);
  };
  // Thigh radius at the skeleton's own scale (height from the lengths, not s): the hip joints
  // sit this far inside the outer hip width.
  const double height = l.thigh_m / DrillisContini::kThigh;
  const double hip_half = 0.5 * l.hip_width_m - DrillisContini::kThighRadius * height;
  const double vl5_up = 0.35 * l.hip_to_shoulder_m;
  // vc7 sits at shoulder height; the skull base a little above the chin.
  const double neck_to_skull = 0.07 * height;
  off(Joint::kHumanoidRoot, 0, 0, 0);
  off(Joint::kSacroiliac, 0, 0, 0);
  off(Joint::kLHip, hip_half, 0, 0);
  off(Joint::kRHip, -hip_half, 0, 0);
  off(Joint::kLKnee, 0, -l.thigh_m, 0);
  off(Joint::kRKnee, 0, -l.thigh_m, 0);
  off(Joint::kLAnkle, 0, -l.shank_m, 0);
  off(Joint::kRAnkle, 0, -l.shank_m, 0);
  off(Joint::kVl5, 0, vl5_up, -0.01 * height);
  off(Joint::kVc7, 0, l.hip_to_shoulder_m - vl5_up, 0.01 * height);
  off(Joint::kSkullbase, 0, neck_to_skull, 0);
  off(Joint::kLShoulder, 0.5 * l.shoulder_width_m, 0, 0);
  off(Joint::kRShoulder, -0.5 * l.shoulder_width_m, 0, 0);
  off(Joint::kLElbow, 0, -l.upper_arm_m, 0);
  off(Joint::kRElbow, 0, -l.upper_arm_m, 0);
  off(Joint::kLWrist, 0, -l.forearm_m, 0);
  off(Joint::kRWrist, 0, -l.forearm_m, 0);

  // Top of the head: the chin is head_m below it, and sits about 0.052 H above the shoulders.
  const double skull_top_up = (0.052 * height + l.head_m) - neck_to_skull;
  m.end_site_offset_m[Index(EndSite::kSkullTop)] = Eigen::Vector3d(0, skull_top_up, 0);
  m.end_site_offset_m[Index(EndSite::kLHandTip)] = Eigen::Vector3d(0, -l.hand_m, 0);
  m.end_site_offset_m[Index(EndSite::kRHandTip)] = Eigen::Vector3d(0, -l.hand_m, 0);
  // The ankle is about a quarter of the foot length in front of the heel.
  m.end_site_offset_m[Index(EndSite::kLToe)] = Eigen::Vector3d(0, -l.ankle_height_m, 0.75 * l.foot_m);
  m.end_site_offset_m[Index(EndSite::kRToe)] = Eigen::Vector3d(0, -l.ankle_height_m, 0.75 * l.foot_m);
  m.end_site_offset_m[Index(EndSite::kLHeel)] = Eigen::Vector3d(0, -l.ankle_height_m, -0.25 * l.foot_m);
  m.end_site_offset_m[Index(EndSite::kRHeel)] = Eigen::Vector3d(0, -l.ankle_height_m, -0.25 * l.foot_m);
  return m;
}

}  // namespace posebench::common
