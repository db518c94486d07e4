#include "sim/motion/motion.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::sim {

using common::BodyPose;
using common::Dof;
using common::Joint;
using common::kPi;

Motion::~Motion() = default;

double SmoothStep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

FloorPlacement PlacementOf(const BodyPose& pose) {
  FloorPlacement p;
  p.x_m = pose.root_position_m.x();
  p.z_m = pose.root_position_m.z();
  p.yaw_rad = common::TwistAngle(pose.root_rotation.normalized(), Eigen::Vector3d::UnitY());
  return p;
}

namespace {

Eigen::Vector2d RotateXz(double yaw, double x, double z) {
  // Rotation about +Y: +Z turns towards +X for positive yaw.
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * x + s * z, -s * x + c * z};
}

// Nearest equivalent of angle v to reference r (v + 2 pi k).
double Unwrap(double v, double r) {
  return v + 2.0 * kPi * std::round((r - v) / (2.0 * kPi));
}

}  // namespace

BodyPose ApplyPlacement(const FloorPlacement& by, const BodyPose& pose) {
  BodyPose out = pose;
  const Eigen::Vector2d xz = RotateXz(by.yaw_rad, pose.root_position_m.x(), pose.root_position_m.z());
  out.root_position_m = Eigen::Vector3d(xz.x() + by.x_m, pose.root_position_m.y(), xz.y() + by.z_m);
  out.root_rotation =
      (Eigen::Quaterniond(Eigen::AngleAxisd(by.yaw_rad, Eigen::Vector3d::UnitY())) * pose.root_rotation)
          .normalized();
  return out;
}

FloorPlacement Compose(const FloorPlacement& a, const FloorPlacement& b) {
  const Eigen::Vector2d xz = RotateXz(a.yaw_rad, b.x_m, b.z_m);
  return {xz.x() + a.x_m, xz.y() + a.z_m, common::WrapAngle(a.yaw_rad + b.yaw_rad)};
}

FloorPlacement Inverse(const FloorPlacement& a) {
  const Eigen::Vector2d xz = RotateXz(-a.yaw_rad, -a.x_m, -a.z_m);
  return {xz.x(), xz.y(), common::WrapAngle(-a.yaw_rad)};
}

void BlendPoses(const BodyPose& a, const BodyPose& b, double w, BodyPose* out) {
  BodyPose r;
  r.root_position_m = (1.0 - w) * a.root_position_m + w * b.root_position_m;
  r.root_rotation = a.root_rotation.normalized().slerp(w, b.root_rotation.normalized()).normalized();
  for (int i = 0; i < common::kNumDof; ++i) r.dof_rad[i] = (1.0 - w) * a.dof_rad[i] + w * b.dof_rad[i];
  for (int ji = 1; ji < common::kNumJoints; ++ji) {
    const Joint j = static_cast<Joint>(ji);
    std::array<Dof, 3> dofs;
    // 1-DOF joints turn about a fixed axis, where slerp is the lerp of the angle (done above).
    if (common::JointDofs(j, &dofs) != 3) continue;
    const Eigen::Quaterniond qa = common::JointRotation(a, j);
    const Eigen::Quaterniond qb = common::JointRotation(b, j);
    BodyPose tmp;
    common::SetJointRotation(qa.slerp(w, qb), j, &tmp);
    // R_i(a) R_j(b) R_k(c) = R_i(a + pi) R_j(pi - b) R_k(c + pi): pick the triple nearest the
    // lerped angles so that blends stay inside the joint limits the keys respect.
    double c1[3], c2[3], ref[3];
    for (int k = 0; k < 3; ++k) {
      ref[k] = r[dofs[k]];
      c1[k] = tmp[dofs[k]];
    }
    c2[0] = c1[0] + kPi;
    c2[1] = kPi - c1[1];
    c2[2] = c1[2] + kPi;
    double e1 = 0, e2 = 0;
    for (int k = 0; k < 3; ++k) {
      c1[k] = Unwrap(c1[k], ref[k]);
      c2[k] = Unwrap(c2[k], ref[k]);
      e1 += (c1[k] - ref[k]) * (c1[k] - ref[k]);
      e2 += (c2[k] - ref[k]) * (c2[k] - ref[k]);
    }
    const double* best = e1 <= e2 ? c1 : c2;
    for (int k = 0; k < 3; ++k) r[dofs[k]] = best[k];
  }
  *out = r;
}

KeyframeMotion::KeyframeMotion(std::string name, std::vector<Keyframe> keys, bool ease)
    : name_(std::move(name)), keys_(std::move(keys)), ease_(ease) {
  assert(!keys_.empty());
  for (size_t i = 1; i < keys_.size(); ++i) assert(keys_[i].time_s > keys_[i - 1].time_s);
}

double KeyframeMotion::DurationS() const { return std::max(0.0, keys_.back().time_s); }

BodyPose KeyframeMotion::Sample(double t_s) const {
  const double t = std::clamp(t_s, 0.0, DurationS());
  if (t <= keys_.front().time_s) return keys_.front().pose;
  if (t >= keys_.back().time_s) return keys_.back().pose;
  const auto it = std::upper_bound(keys_.begin(), keys_.end(), t,
                                   [](double v, const Keyframe& k) { return v < k.time_s; });
  const Keyframe& k1 = *it;
  const Keyframe& k0 = *(it - 1);
  double u = (t - k0.time_s) / (k1.time_s - k0.time_s);
  if (ease_) u = SmoothStep(u);
  BodyPose out;
  BlendPoses(k0.pose, k1.pose, u, &out);
  return out;
}

namespace {

class SequenceMotion final : public Motion {
 public:
  SequenceMotion(std::vector<std::unique_ptr<Motion>> parts, double blend_s)
      : parts_(std::move(parts)) {
    assert(!parts_.empty());
    double t = 0.0;
    FloorPlacement T;  // the first part keeps its own placement frame
    name_ = "sequence(";
    for (size_t k = 0; k < parts_.size(); ++k) {
      const Motion& m = *parts_[k];
      if (k > 0) {
        T = NextPartPlacement(placement_.back(), *parts_[k - 1], m);
        name_ += ", ";
      }
      name_ += m.Name();
      start_.push_back(t);
      placement_.push_back(T);
      t += m.DurationS();
    }
    name_ += ")";
    duration_ = t;
    // A blend may not reach past the middle of a neighbouring part.
    half_blend_.assign(parts_.size(), 0.0);
    for (size_t k = 1; k < parts_.size(); ++k) {
      const double limit = 0.5 * std::min(parts_[k - 1]->DurationS(), parts_[k]->DurationS());
      half_blend_[k] = std::clamp(0.5 * blend_s, 0.0, limit);
    }
  }

  double DurationS() const override { return duration_; }
  std::string Name() const override { return name_; }

  BodyPose Sample(double t_s) const override {
    const double t = std::clamp(t_s, 0.0, duration_);
    size_t k = 0;
    while (k + 1 < parts_.size() && t >= start_[k + 1]) ++k;
    // Nearest boundary: k's start (blend with k-1) or k+1's start (blend with k+1).
    size_t b = 0;  // the later part of the boundary, 0 = none
    if (k > 0 && t < start_[k] + half_blend_[k]) b = k;
    if (k + 1 < parts_.size() && t > start_[k + 1] - half_blend_[k + 1]) b = k + 1;
    if (b == 0) return PartPose(k, t);
    const double h = half_blend_[b];
    const double w = SmoothStep((t - (start_[b] - h)) / (2.0 * h));
    BodyPose out;
    BlendPoses(PartPose(b - 1, t), PartPose(b, t), w, &out);
    return out;
  }

 private:
  BodyPose PartPose(size_t k, double t) const {
    return ApplyPlacement(placement_[k], parts_[k]->Sample(t - start_[k]));
  }

  std::vector<std::unique_ptr<Motion>> parts_;
  std::vector<double> start_;
  std::vector<FloorPlacement> placement_;
  std::vector<double> half_blend_;
  double duration_ = 0.0;
  std::string name_;
};

}  // namespace

FloorPlacement NextPartPlacement(const FloorPlacement& previous_placement, const Motion& previous,
                                 const Motion& next) {
  const FloorPlacement prev_end = PlacementOf(ApplyPlacement(previous_placement, previous.Sample(previous.DurationS())));
  return Compose(prev_end, Inverse(PlacementOf(next.Sample(0.0))));
}

std::unique_ptr<Motion> MakeSequence(std::vector<std::unique_ptr<Motion>> parts, double blend_s) {
  return std::make_unique<SequenceMotion>(std::move(parts), blend_s);
}

}  // namespace posebench::sim
