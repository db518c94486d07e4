#include "sim/avatar/avatar.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <map>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "algorithms/common/random.h"
#include "sim/skinning.h"

namespace posebench::sim {
namespace {

using common::Joint;
using common::Segment;
using Vec3 = Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------
// Distance primitives (Inigo Quilez's formulas). All return metres, negative inside. Only the
// zero set has to be exact; away from it they may under- or over-estimate a little.

double SdRoundCone(const Vec3& p, const Vec3& a, const Vec3& b, double r1, double r2) {
  const Vec3 ba = b - a;
  const double l2 = ba.squaredNorm();
  const double rr = r1 - r2;
  const double a2 = l2 - rr * rr;
  const double il2 = 1.0 / l2;
  const Vec3 pa = p - a;
  const double y = pa.dot(ba);
  const double z = y - l2;
  const double x2 = (pa * l2 - ba * y).squaredNorm();
  const double y2 = y * y * l2;
  const double z2 = z * z * l2;
  const double k = (rr > 0 ? 1.0 : (rr < 0 ? -1.0 : 0.0)) * rr * rr * x2;
  if ((z > 0 ? 1.0 : -1.0) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - r2;
  if ((y > 0 ? 1.0 : -1.0) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - r1;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - r1;
}

double SdEllipsoid(const Vec3& p, const Vec3& c, const Vec3& r) {
  const Vec3 q = p - c;
  const double k0 = q.cwiseQuotient(r).norm();
  const double k1 = q.cwiseQuotient(r.cwiseProduct(r)).norm();
  if (k1 < 1e-12) return -r.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

double SdRoundBox(const Vec3& p, const Vec3& c, const Vec3& half, double r) {
  const Vec3 q = (p - c).cwiseAbs() - half + Vec3::Constant(r);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - r;
}

/// Polynomial smooth minimum; k (metres) is the width of the blend, 0 = hard minimum.
double SMin(double a, double b, double k) {
  if (k <= 0.0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

double SmoothStep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// ------------------------------------------------------------------------------------------
// The body as primitives.

enum class Kind { kRoundCone, kEllipsoid, kRoundBox, kTrunk, kFoot, kHairCap };

/// What a primitive's surface is dressed in.
enum class Dress { kBody, kHair, kNeck };

struct TrunkKey {
  double y, a, b, cz;  // height, half-width (x), half-depth (z), depth centre (z)
};

struct Prim {
  Kind kind = Kind::kRoundCone;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // cone ends | ellipsoid/box centre and semi-axes
  double r1 = 0, r2 = 0;                     // cone radii | box rounding
  Vec3 plane_n = Vec3::Zero();               // hair cap: hair lies where n.(p - a) > plane_d
  double plane_d = 0;
  Segment segment = Segment::kNone;
  Dress dress = Dress::kBody;
  // Skinning: joints[0] below split[0], joints[1] up to split[1], joints[2] above.
  std::array<Joint, 3> joints{Joint::kHumanoidRoot, Joint::kHumanoidRoot, Joint::kHumanoidRoot};
  int num_joints = 1;
  std::array<double, 2> split{0, 0};
  double split_blend = 0.05;
  // Smooth union with everything before it: blend width k, fading to 0 at blend_radius from
  // blend_centre so that only the joint it belongs to is filleted (no webbing between an arm
  // and the trunk further down).
  double k = 0;
  Vec3 blend_centre = Vec3::Zero();
  double blend_radius = 1.0;
  Eigen::AlignedBox3d bounds;
};

struct FootShape {
  double x = 0, z_heel = 0, z_toe = 0;
  double w_heel = 0, w_ball = 0, w_toe = 0, h_heel = 0, h_toe = 0, r = 0;
};

/// Landmarks of the rest figure that dressing and texturing need.
struct Landmarks {
  std::array<Vec3, common::kNumJoints> joint;
  Vec3 head_centre, skull_top;
  double head_depth = 0;
  double waist_y = 0;       // trousers below, shirt above
  double shirt_top_y = 0;   // highest shirt point (back of the collar)
  double collar_front_drop = 0;
  double sleeve_end_y = 0;  // shirt above on the arms
  double shoe_top_y = 0;    // shoes below on the legs
  double crotch_y = 0;
  double torso_half_circ = 0, arm_half_circ = 0, pelvis_half_circ = 0, leg_half_circ = 0;
  double arm_top_y = 0, hand_tip_y = 0;
  std::vector<TrunkKey> trunk;
};

class BodyField {
 public:
  BodyField(const AvatarPreset& preset, const common::SkeletonModel& skeleton,
            const common::SegmentLengths& lengths, double root_height, double voxel_m);

  double Eval(const Vec3& p) const {
    double d = PrimDistance(0, p);
    for (std::size_t i = 1; i < prims_.size(); ++i) {
      const Prim& pr = prims_[i];
      // A primitive that is certainly farther than the current surface plus its fillet cannot
      // change the minimum: skip it (most of the grid is far from most primitives).
      const double lower = std::sqrt(pr.bounds.squaredExteriorDistance(p));
      if (lower > d + pr.k) continue;
      const double r = (p - pr.blend_centre).norm() / pr.blend_radius;
      const double fade = r >= 1.0 ? 0.0 : (1.0 - r) * (1.0 - r);
      d = SMin(d, PrimDistance(i, p), pr.k * fade);
    }
    return d;
  }

  Vec3 Gradient(const Vec3& p, double h) const {
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
      Vec3 e = Vec3::Zero();
      e[a] = h;
      g[a] = Eval(p + e) - Eval(p - e);
    }
    return g / (2.0 * h);
  }

  double PrimDistance(std::size_t i, const Vec3& p) const;
  const std::vector<Prim>& prims() const { return prims_; }
  const Landmarks& landmarks() const { return lm_; }
  Eigen::AlignedBox3d Bounds() const;

 private:
  double TrunkDistance(const Vec3& p) const;
  double FootDistance(const FootShape& f, const Vec3& p) const;

  std::vector<Prim> prims_;
  std::vector<FootShape> feet_;  // indexed by Prim::r1 for kFoot
  Landmarks lm_;
  double trunk_round_ = 0.03;
};

double BodyField::TrunkDistance(const Vec3& p) const {
  const auto& keys = lm_.trunk;
  const double yc = std::clamp(p.y(), keys.front().y, keys.back().y);
  std::size_t i = 0;
  while (i + 2 < keys.size() && yc > keys[i + 1].y) ++i;
  const double t = SmoothStep(keys[i].y, keys[i + 1].y, yc);
  const double a = keys[i].a + t * (keys[i + 1].a - keys[i].a) - trunk_round_;
  const double b = keys[i].b + t * (keys[i + 1].b - keys[i].b) - trunk_round_;
  const double cz = keys[i].cz + t * (keys[i + 1].cz - keys[i].cz);
  // A superellipse (exponent 2.5) is boxier than an ellipse, closer to a ribcage section.
  constexpr double kN = 2.5;
  const double qx = p.x(), qz = p.z() - cz;
  const double q = std::hypot(qx, qz);
  const double rho = std::pow(std::pow(std::abs(qx) / a, kN) + std::pow(std::abs(qz) / b, kN), 1.0 / kN);
  const double d_plane = rho > 1e-12 ? q * (1.0 - 1.0 / rho) : -std::min(a, b);
  const double d_y = std::max(keys.front().y - p.y(), p.y() - keys.back().y) + trunk_round_;
  const double ox = std::max(d_plane, 0.0), oy = std::max(d_y, 0.0);
  return std::hypot(ox, oy) + std::min(std::max(d_plane, d_y), 0.0) - trunk_round_;
}

double BodyField::FootDistance(const FootShape& f, const Vec3& p) const {
  const double t = std::clamp((p.z() - f.z_heel) / (f.z_toe - f.z_heel), 0.0, 1.0);
  const double w = t < 0.7 ? f.w_heel + (f.w_ball - f.w_heel) * SmoothStep(0.0, 0.7, t)
                           : f.w_ball + (f.w_toe - f.w_ball) * SmoothStep(0.7, 1.0, t);
  const double h = f.h_heel + (f.h_toe - f.h_heel) * SmoothStep(0.25, 1.0, t);
  const Vec3 c(f.x, 0.5 * h, 0.5 * (f.z_heel + f.z_toe));
  const Vec3 half(w, 0.5 * h, 0.5 * (f.z_toe - f.z_heel));
  return SdRoundBox(p, c, half, f.r);
}

double BodyField::PrimDistance(std::size_t i, const Vec3& p) const {
  const Prim& pr = prims_[i];
  switch (pr.kind) {
    case Kind::kRoundCone:
      return SdRoundCone(p, pr.a, pr.b, pr.r1, pr.r2);
    case Kind::kEllipsoid:
      return SdEllipsoid(p, pr.a, pr.b);
    case Kind::kRoundBox:
      return SdRoundBox(p, pr.a, pr.b, pr.r1);
    case Kind::kTrunk:
      return TrunkDistance(p);
    case Kind::kFoot:
      return FootDistance(feet_[static_cast<std::size_t>(pr.r1)], p);
    case Kind::kHairCap: {
      const double shell = SdEllipsoid(p, pr.a, pr.b);
      const double above = pr.plane_d - pr.plane_n.dot(p - pr.a);
      return std::max(shell, above);
    }
  }
  return 1e9;
}

Eigen::AlignedBox3d BodyField::Bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& p : prims_) box.extend(p.bounds);
  return box;
}

BodyField::BodyField(const AvatarPreset& preset, const common::SkeletonModel& skeleton,
                     const common::SegmentLengths& L, double root_height, double voxel_m) {
  const common::SkeletonState rest = common::ForwardKinematics(skeleton, RestPose(root_height));
  for (int j = 0; j < common::kNumJoints; ++j) lm_.joint[j] = rest.T_world_joint[j].translation();
  auto J = [&](Joint j) { return lm_.joint[common::Index(j)]; };
  auto E = [&](common::EndSite e) { return rest.end_site_world_m[common::Index(e)]; };

  // Dimensions below are for the 1.75 m Drillis-Contini man; lengths scale with stature,
  // flesh with stature times s (paper 001's width factor).
  const double H = preset.body.ScaledHeight();
  const double kh = H / 1.75;
  const double s = preset.body.width_factor;
  const double kw = kh * s;
  const double head_k = kh * (0.6 + 0.4 * s);  // heads vary less with build than bellies do
  const AvatarShape& shape = preset.shape;

  auto cone = [&](Vec3 a, Vec3 b, double r1, double r2, Segment seg, Joint j, double k,
                  Vec3 centre, double radius) {
    Prim p;
    p.kind = Kind::kRoundCone;
    p.a = a;
    p.b = b;
    p.r1 = r1;
    p.r2 = r2;
    p.segment = seg;
    p.joints[0] = j;
    p.k = k;
    p.blend_centre = centre;
    p.blend_radius = radius;
    const double r = std::max(r1, r2);
    p.bounds.extend(a.cwiseMin(b) - Vec3::Constant(r));
    p.bounds.extend(a.cwiseMax(b) + Vec3::Constant(r));
    return p;
  };
  auto ellipsoid = [&](Vec3 c, Vec3 semi, Segment seg, Joint j, double k, Vec3 centre,
                       double radius) {
    Prim p;
    p.kind = Kind::kEllipsoid;
    p.a = c;
    p.b = semi;
    p.segment = seg;
    p.joints[0] = j;
    p.k = k;
    p.blend_centre = centre;
    p.blend_radius = radius;
    p.bounds.extend(c - semi);
    p.bounds.extend(c + semi);
    return p;
  };

  const double root_y = J(Joint::kHumanoidRoot).y();
  const double vl5_y = J(Joint::kVl5).y();
  const double vc7_y = J(Joint::kVc7).y();
  const double shoulder_x = J(Joint::kLShoulder).x();
  const double gap = std::max(2.0 * voxel_m, 0.016 * kh);

  // Limb radii.
  const double r_shoulder = 0.048 * kw, r_elbow = 0.037 * kw, r_wrist = 0.027 * kw;
  const double r_wrist_max = 0.033 * kw;  // forearm radius at hip height
  // The thigh keeps clear of the hanging forearm and hand, as the trunk does below.
  const double r_hip = std::min(common::DrillisContini::kThighRadius * H * s,
                                shoulder_x - r_wrist_max - gap - J(Joint::kLHip).x());
  const double r_knee = 0.052 * kw, r_ankle = 0.033 * kw;
  const double hand_half_x = 0.018 * kw;

  // --- trunk: pelvis to shoulders, one profile so that the waist is smooth.
  {
    const double up = L.hip_to_shoulder_m / (common::DrillisContini::kHipToShoulder * 1.75);
    const double elbow_y = J(Joint::kLElbow).y();
    // Arms hang at the sides in the rest pose; the trunk keeps clear of them by at least
    // `gap`, or marching cubes would fuse arm and trunk and skinning would tear them apart.
    auto clamp_a = [&](double y, double a) {
      const double arm_r = y > elbow_y ? r_shoulder : std::max(r_elbow, hand_half_x);
      return std::min(a, shoulder_x - arm_r - gap);
    };
    struct Raw {
      double y, a, b, cz, f;
    };
    const double mix = 0.5 * (shape.chest + shape.waist);
    const Raw raw[] = {
        {-0.10, 0.125, 0.085, -0.005, shape.hips}, {-0.04, 0.160, 0.102, -0.015, shape.hips},
        {0.04, 0.165, 0.100, -0.010, shape.hips},  {0.14, 0.140, 0.090, 0.000, shape.waist},
        {0.26, 0.145, 0.100, 0.010, mix},          {0.38, 0.150, 0.110, 0.015, shape.chest},
        {0.46, 0.150, 0.100, 0.000, shape.chest},  {0.52, 0.125, 0.075, -0.010, 1.0},
    };
    for (const Raw& r : raw) {
      TrunkKey k;
      k.y = root_y + r.y * (r.y > 0 ? up : kh);
      k.a = clamp_a(k.y, r.a * kw * r.f);
      k.b = r.b * kw * r.f;
      k.cz = r.cz * kh;
      lm_.trunk.push_back(k);
    }
    trunk_round_ = 0.03 * kw;
    Prim p;
    p.kind = Kind::kTrunk;
    p.segment = Segment::kTorso;  // pelvis below the waist, decided when labelling
    p.joints = {Joint::kSacroiliac, Joint::kVl5, Joint::kVc7};
    p.num_joints = 3;
    p.split = {vl5_y - 0.01 * kh, vc7_y - 0.09 * kh};
    p.split_blend = 0.06 * kh;
    for (const auto& k : lm_.trunk) {
      p.bounds.extend(Vec3(-k.a, k.y, k.cz - k.b));
      p.bounds.extend(Vec3(k.a, k.y, k.cz + k.b));
    }
    prims_.push_back(p);
  }

  // --- shoulders (trapezius to deltoid), neck, head.
  for (int side = -1; side <= 1; side += 2) {
    const Joint sh = side > 0 ? Joint::kLShoulder : Joint::kRShoulder;
    const Vec3 inner(side * 0.045 * kw, vc7_y + 0.012 * kh, -0.012 * kh);
    const Vec3 outer(side * 0.85 * shoulder_x, vc7_y + 0.004 * kh, -0.006 * kh);
    prims_.push_back(cone(inner, outer, 0.052 * kw, 0.05 * kw, Segment::kTorso, Joint::kVc7,
                          0.05 * kw, J(sh) * 0.5 + inner * 0.5, 0.2 * kh));
  }
  const Vec3 skull = J(Joint::kSkullbase);
  const Vec3 top = E(common::EndSite::kSkullTop);
  {
    Prim neck = cone(Vec3(0, vc7_y - 0.03 * kh, -0.012 * kh), Vec3(0, skull.y() + 0.02 * kh, 0.0),
                     0.054 * kw, 0.047 * kw, Segment::kTorso, Joint::kVc7, 0.035 * kw,
                     J(Joint::kVc7), 0.15 * kh);
    neck.joints = {Joint::kVc7, Joint::kSkullbase, Joint::kSkullbase};
    neck.num_joints = 2;
    neck.split = {0.5 * (vc7_y + skull.y()), 1e9};
    neck.split_blend = 0.04 * kh;
    neck.dress = Dress::kNeck;
    prims_.push_back(neck);
  }
  const Vec3 cranium_semi = Vec3(0.077, 0.105, 0.097) * head_k;
  const Vec3 cranium_c(0.0, top.y() - cranium_semi.y(), 0.012 * kh);
  lm_.head_centre = cranium_c;
  lm_.skull_top = top;
  lm_.head_depth = cranium_semi.z();
  const Joint hj = Joint::kSkullbase;
  prims_.push_back(ellipsoid(cranium_c, cranium_semi, Segment::kHead, hj, 0.035 * kw,
                             skull, 0.15 * kh));
  const double chin_y = top.y() - L.head_m;
  prims_.push_back(ellipsoid(Vec3(0, chin_y + 0.058 * head_k, 0.03 * kh),
                             Vec3(0.058, 0.058, 0.07) * head_k, Segment::kHead, hj, 0.035 * kh,
                             cranium_c, 0.2 * kh));
  prims_.push_back(ellipsoid(cranium_c + Vec3(0, -0.022, 0.092) * head_k,
                             Vec3(0.012, 0.024, 0.022) * head_k, Segment::kHead, hj, 0.012 * kh,
                             cranium_c, 0.2 * kh));
  for (int side = -1; side <= 1; side += 2) {
    prims_.push_back(ellipsoid(cranium_c + Vec3(side * 0.074, -0.01, -0.01) * head_k,
                               Vec3(0.014, 0.03, 0.019) * head_k, Segment::kHead, hj, 0.012 * kh,
                               cranium_c, 0.2 * kh));
  }
  const auto hair = preset.look.hair;
  if (hair != AvatarAppearance::Hair::kNone) {
    Prim cap;
    cap.kind = Kind::kHairCap;
    cap.a = cranium_c + Vec3(0, 0.006, -0.004) * head_k;
    cap.b = cranium_semi + Vec3(0.011, 0.012, 0.012) * head_k;
    // The hairline: high on the forehead, down to the nape at the back (lower for long hair).
    cap.plane_n = Vec3(0, 1, -0.47).normalized();
    cap.plane_d = (hair == AvatarAppearance::Hair::kLong ? -0.012 : 0.0) * head_k;
    cap.segment = Segment::kHead;
    cap.dress = Dress::kHair;
    cap.joints[0] = hj;
    cap.k = 0.008 * kh;
    cap.blend_centre = cranium_c;
    cap.blend_radius = 0.3 * kh;
    cap.bounds.extend(cap.a - cap.b);
    cap.bounds.extend(cap.a + cap.b);
    prims_.push_back(cap);
    if (hair == AvatarAppearance::Hair::kLong) {
      Prim back;
      back.kind = Kind::kRoundBox;
      back.a = cranium_c + Vec3(0, -0.085, -0.062) * head_k;
      back.b = Vec3(0.082, 0.13, 0.036) * head_k;
      back.r1 = 0.03 * head_k;
      back.segment = Segment::kHead;
      back.dress = Dress::kHair;
      back.joints[0] = hj;
      back.k = 0.015 * kh;
      back.blend_centre = cranium_c;
      back.blend_radius = 0.3 * kh;
      back.bounds.extend(back.a - back.b);
      back.bounds.extend(back.a + back.b);
      prims_.push_back(back);
    }
  }

  // --- arms.
  for (int side = -1; side <= 1; side += 2) {
    const bool left = side > 0;
    const Joint sh = left ? Joint::kLShoulder : Joint::kRShoulder;
    const Joint el = left ? Joint::kLElbow : Joint::kRElbow;
    const Joint wr = left ? Joint::kLWrist : Joint::kRWrist;
    const Vec3 tip = E(left ? common::EndSite::kLHandTip : common::EndSite::kRHandTip);
    prims_.push_back(cone(J(sh), J(el), r_shoulder, r_elbow,
                          left ? Segment::kLUpperArm : Segment::kRUpperArm, sh, 0.03 * kw, J(sh),
                          0.12 * kh));
    prims_.push_back(cone(J(el), J(wr), r_elbow, r_wrist,
                          left ? Segment::kLLowerArm : Segment::kRLowerArm, el, 0.02 * kw, J(el),
                          0.08 * kh));
    const Vec3 hand_c = 0.5 * (J(wr) + tip) + Vec3(0, 0.004 * kh, 0.004 * kh);
    prims_.push_back(ellipsoid(hand_c, Vec3(hand_half_x, 0.5 * (J(wr) - tip).norm() + 0.004 * kh, 0.044 * kw),
                               left ? Segment::kLHand : Segment::kRHand, wr, 0.02 * kw, J(wr),
                               0.07 * kh));
  }

  // --- legs.
  for (int side = -1; side <= 1; side += 2) {
    const bool left = side > 0;
    const Joint hp = left ? Joint::kLHip : Joint::kRHip;
    const Joint kn = left ? Joint::kLKnee : Joint::kRKnee;
    const Joint an = left ? Joint::kLAnkle : Joint::kRAnkle;
    prims_.push_back(cone(J(hp), J(kn), r_hip, r_knee,
                          left ? Segment::kLUpperLeg : Segment::kRUpperLeg, hp, 0.035 * kw, J(hp),
                          0.15 * kh));
    prims_.push_back(cone(J(kn), J(an) + Vec3(0, 0.01 * kh, 0), r_knee * 0.96, r_ankle,
                          left ? Segment::kLLowerLeg : Segment::kRLowerLeg, kn, 0.02 * kw, J(kn),
                          0.08 * kh));
    // The calf muscle: a bulge behind the upper shank.
    prims_.push_back(ellipsoid(J(kn) + Vec3(0, -0.13 * kh, -0.016 * kw), Vec3(0.046, 0.11, 0.047) * kw,
                               left ? Segment::kLLowerLeg : Segment::kRLowerLeg, kn, 0.04 * kw,
                               J(kn) + Vec3(0, -0.13 * kh, 0), 0.2 * kh));
    FootShape f;
    const Vec3 heel = E(left ? common::EndSite::kLHeel : common::EndSite::kRHeel);
    const Vec3 toe = E(left ? common::EndSite::kLToe : common::EndSite::kRToe);
    f.x = J(an).x();
    f.z_heel = heel.z() - 0.012 * kh;
    f.z_toe = toe.z();
    f.w_heel = 0.034 * kw;
    f.w_ball = 0.046 * kw;
    f.w_toe = 0.040 * kw;
    f.h_heel = std::max(J(an).y() + 0.012 * kh, 0.06 * kh);
    f.h_toe = 0.042 * kh;
    f.r = 0.017 * kh;
    feet_.push_back(f);
    Prim p;
    p.kind = Kind::kFoot;
    p.r1 = static_cast<double>(feet_.size() - 1);
    p.segment = left ? Segment::kLFoot : Segment::kRFoot;
    p.joints[0] = an;
    p.k = 0.03 * kw;
    p.blend_centre = J(an);
    p.blend_radius = 0.1 * kh;
    p.bounds.extend(Vec3(f.x - f.w_ball, 0.0, f.z_heel));
    p.bounds.extend(Vec3(f.x + f.w_ball, f.h_heel, f.z_toe));
    prims_.push_back(p);
  }

  // --- dressing landmarks.
  lm_.waist_y = root_y + 0.072 * kh;
  lm_.shirt_top_y = vc7_y + 0.03 * kh;
  lm_.collar_front_drop = 0.06 * kh;
  const Vec3 sh = J(Joint::kLShoulder), el = J(Joint::kLElbow), wr = J(Joint::kLWrist);
  lm_.sleeve_end_y = preset.look.sleeves == AvatarAppearance::Sleeves::kShort
                         ? sh.y() - 0.45 * (sh.y() - el.y())
                         : wr.y() + 0.012 * kh;
  lm_.arm_top_y = sh.y() + 0.07 * kh;
  lm_.hand_tip_y = E(common::EndSite::kLHandTip).y() - 0.01 * kh;
  lm_.shoe_top_y = J(Joint::kLAnkle).y() + 0.045 * kh;
  lm_.crotch_y = root_y - 0.12 * kh;
  lm_.torso_half_circ = kPi * 0.13 * kw;
  lm_.pelvis_half_circ = kPi * 0.14 * kw;
  lm_.arm_half_circ = kPi * 0.040 * kw;
  lm_.leg_half_circ = kPi * 0.065 * kw;
}

// ------------------------------------------------------------------------------------------
// Marching cubes with a derived table.
//
// Corner c of a cell sits at (c & 1, c >> 1 & 1, c >> 2 & 1). For each of the 256 inside/outside
// patterns, every cell face contributes iso-line segments between its crossing edges; on an
// ambiguous face (two diagonal inside corners) each inside corner is cut off on its own. That
// rule depends on the face alone, so the two cells sharing a face always emit the same segments
// (in opposite directions), which is what makes the surface closed. The segments chain into
// loops around the cell; a loop is fanned from a vertex whose diagonals stay off every cell face
// (a diagonal on a face could be emitted by the neighbour too, giving an edge with four
// triangles), or else around an added centre vertex.

constexpr int kCellEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                   {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                              {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
constexpr int kFaceNormal[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

Vec3 CornerPos(int c) { return Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1); }

int EdgeOf(int c0, int c1) {
  for (int e = 0; e < 12; ++e) {
    if ((kCellEdges[e][0] == c0 && kCellEdges[e][1] == c1) ||
        (kCellEdges[e][0] == c1 && kCellEdges[e][1] == c0))
      return e;
  }
  return -1;
}

struct CaseTable {
  // Triangles as vertex references: 0..11 a cell edge, 12 + i the centre of loop i.
  std::array<std::vector<std::array<int, 3>>, 256> triangles;
  std::array<std::vector<std::vector<int>>, 256> centre_loops;  // loops that need a centre
};

const CaseTable& Table() {
  static const CaseTable table = [] {
    CaseTable t;
    std::array<std::array<bool, 12>, 12> share_face{};
    for (const auto& f : kFaces) {
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
          share_face[EdgeOf(f[i], f[(i + 1) % 4])][EdgeOf(f[j], f[(j + 1) % 4])] = true;
        }
      }
    }
    for (int m = 0; m < 256; ++m) {
      auto inside = [&](int c) { return ((m >> c) & 1) != 0; };
      std::array<int, 12> next;
      next.fill(-1);
      for (int fi = 0; fi < 6; ++fi) {
        const int* q = kFaces[fi];
        const Vec3 n(kFaceNormal[fi][0], kFaceNormal[fi][1], kFaceNormal[fi][2]);
        std::vector<std::array<int, 2>> segs;
        std::vector<int> crossing;
        for (int i = 0; i < 4; ++i) {
          if (inside(q[i]) != inside(q[(i + 1) % 4])) crossing.push_back(i);
        }
        if (crossing.size() == 2) {
          segs.push_back({EdgeOf(q[crossing[0]], q[(crossing[0] + 1) % 4]),
                          EdgeOf(q[crossing[1]], q[(crossing[1] + 1) % 4])});
        } else if (crossing.size() == 4) {
          for (int i = 0; i < 4; ++i) {
            if (!inside(q[i])) continue;
            segs.push_back({EdgeOf(q[(i + 3) % 4], q[i]), EdgeOf(q[i], q[(i + 1) % 4])});
          }
        }
        for (auto seg : segs) {
          const int e0 = seg[0], e1 = seg[1];
          const Vec3 A = 0.5 * (CornerPos(kCellEdges[e0][0]) + CornerPos(kCellEdges[e0][1]));
          const Vec3 B = 0.5 * (CornerPos(kCellEdges[e1][0]) + CornerPos(kCellEdges[e1][1]));
          const int cin = inside(kCellEdges[e0][0]) ? kCellEdges[e0][0] : kCellEdges[e0][1];
          // Inside corner on the right of A->B seen from outside the cell gives triangles
          // that wind counter-clockwise seen from outside the body.
          const bool keep = (B - A).cross(CornerPos(cin) - A).dot(n) < 0.0;
          const int from = keep ? e0 : e1, to = keep ? e1 : e0;
          assert(next[from] == -1);
          next[from] = to;
        }
      }
      std::array<bool, 12> used{};
      for (int e = 0; e < 12; ++e) {
        if (next[e] < 0 || used[e]) continue;
        std::vector<int> loop;
        for (int v = e; !used[v]; v = next[v]) {
          used[v] = true;
          loop.push_back(v);
          assert(next[v] >= 0);
        }
        const int n = static_cast<int>(loop.size());
        if (n == 3) {
          t.triangles[m].push_back({loop[0], loop[1], loop[2]});
          continue;
        }
        int start = -1;
        for (int s0 = 0; s0 < n && start < 0; ++s0) {
          bool ok = true;
          for (int k = 2; k <= n - 2 && ok; ++k) ok = !share_face[loop[s0]][loop[(s0 + k) % n]];
          if (ok) start = s0;
        }
        if (start >= 0) {
          for (int k = 1; k + 1 < n; ++k) {
            t.triangles[m].push_back(
                {loop[start], loop[(start + k) % n], loop[(start + k + 1) % n]});
          }
        } else {
          const int centre = 12 + static_cast<int>(t.centre_loops[m].size());
          t.centre_loops[m].push_back(loop);
          for (int k = 0; k < n; ++k) t.triangles[m].push_back({centre, loop[k], loop[(k + 1) % n]});
        }
      }
    }
    return t;
  }();
  return table;
}

struct Grid {
  Vec3 origin;
  double h = 0;
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> f;
  std::size_t Index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * ny + j) * nx + i;
  }
  Vec3 Pos(int i, int j, int k) const { return origin + h * Vec3(i, j, k); }
};

// Marching cubes of the level set field = -inset (inset >= 0 moves the surface inwards); g.f
// holds field + inset at the grid points.
void Polygonise(const BodyField& field, const Grid& g, int refine, double inset, Mesh* mesh) {
  const CaseTable& table = Table();
  // One vertex per crossing grid edge, shared by the four cells around it: the mesh is welded
  // by construction.
  std::array<std::vector<std::int32_t>, 3> edge_vertex;
  for (auto& v : edge_vertex) v.assign(g.f.size(), -1);
  auto inside = [&](int i, int j, int k) { return g.f[g.Index(i, j, k)] < 0.0f; };
  auto edge_vertex_id = [&](int i, int j, int k, int axis) -> std::uint32_t {
    std::int32_t& slot = edge_vertex[axis][g.Index(i, j, k)];
    if (slot >= 0) return static_cast<std::uint32_t>(slot);
    int i1 = i, j1 = j, k1 = k;
    (axis == 0 ? i1 : axis == 1 ? j1 : k1) += 1;
    const Vec3 p0 = g.Pos(i, j, k), p1 = g.Pos(i1, j1, k1);
    double f0 = g.f[g.Index(i, j, k)], f1 = g.f[g.Index(i1, j1, k1)];
    double ta = 0.0, tb = 1.0;
    double t = f0 / (f0 - f1);
    // Regula falsi on the true field: the grid's linear guess is off by up to a few mm where
    // the field curves (fingers, nose, blends).
    for (int it = 0; it < refine; ++it) {
      const double ft = field.Eval(p0 + t * (p1 - p0)) + inset;
      if ((ft < 0.0) == (f0 < 0.0)) {
        ta = t;
        f0 = ft;
      } else {
        tb = t;
        f1 = ft;
      }
      if (f0 == f1) break;
      t = ta + (tb - ta) * f0 / (f0 - f1);
    }
    t = std::clamp(t, 1e-3, 1.0 - 1e-3);
    slot = static_cast<std::int32_t>(mesh->positions.size());
    mesh->positions.push_back((p0 + t * (p1 - p0)).cast<float>());
    return static_cast<std::uint32_t>(slot);
  };
  // Cell edge -> (corner offset, axis).
  std::array<std::array<int, 4>, 12> edge_info;
  for (int e = 0; e < 12; ++e) {
    const int c0 = kCellEdges[e][0], c1 = kCellEdges[e][1];
    const int d = c0 ^ c1;
    edge_info[e] = {c0 & 1, (c0 >> 1) & 1, (c0 >> 2) & 1, d == 1 ? 0 : d == 2 ? 1 : 2};
  }
  for (int k = 0; k + 1 < g.nz; ++k) {
    for (int j = 0; j + 1 < g.ny; ++j) {
      for (int i = 0; i + 1 < g.nx; ++i) {
        int m = 0;
        for (int c = 0; c < 8; ++c) {
          if (inside(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))) m |= 1 << c;
        }
        if (m == 0 || m == 255) continue;
        std::array<std::uint32_t, 16> ref{};
        std::array<bool, 12> have{};
        auto vertex = [&](int r) -> std::uint32_t {
          if (r >= 12) return ref[r];
          if (!have[r]) {
            const auto& ei = edge_info[r];
            ref[r] = edge_vertex_id(i + ei[0], j + ei[1], k + ei[2], ei[3]);
            have[r] = true;
          }
          return ref[r];
        };
        const auto& loops = table.centre_loops[m];
        for (std::size_t l = 0; l < loops.size(); ++l) {
          Eigen::Vector3f c = Eigen::Vector3f::Zero();
          for (int e : loops[l]) c += mesh->positions[vertex(e)];
          c /= static_cast<float>(loops[l].size());
          ref[12 + l] = static_cast<std::uint32_t>(mesh->positions.size());
          mesh->positions.push_back(c);
        }
        for (const auto& tri : table.triangles[m]) {
          for (int r : tri) mesh->indices.push_back(vertex(r));
        }
      }
    }
  }
}

void TaubinSmooth(int iterations, Mesh* mesh) {
  const std::size_t n = mesh->positions.size();
  std::vector<std::vector<std::uint32_t>> nb(n);
  for (std::size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh->indices[t + e], b = mesh->indices[t + (e + 1) % 3];
      nb[a].push_back(b);  // each edge is met from both triangles: both directions get added
    }
  }
  std::vector<Eigen::Vector3f> tmp(n);
  auto pass = [&](float factor) {
    for (std::size_t v = 0; v < n; ++v) {
      if (nb[v].empty()) {
        tmp[v] = mesh->positions[v];
        continue;
      }
      Eigen::Vector3f avg = Eigen::Vector3f::Zero();
      for (auto u : nb[v]) avg += mesh->positions[u];
      avg /= static_cast<float>(nb[v].size());
      tmp[v] = mesh->positions[v] + factor * (avg - mesh->positions[v]);
    }
    mesh->positions.swap(tmp);
  };
  for (int it = 0; it < iterations; ++it) {
    pass(0.5f);
    pass(-0.53f);
  }
}

// ------------------------------------------------------------------------------------------
// Labels, skin weights, dressing.

bool Adjacent(Joint a, Joint b) {
  if (a == b) return true;
  if (common::Parent(a) == b || common::Parent(b) == a) return true;
  // Pelvis and lumbar spine both hang from humanoid_root at the same point.
  const bool a_hub = a == Joint::kSacroiliac || a == Joint::kVl5;
  const bool b_hub = b == Joint::kSacroiliac || b == Joint::kVl5;
  return a_hub && b_hub;
}

void PrimJointWeights(const Prim& p, double y, std::array<double, common::kNumJoints>* w,
                      double scale) {
  if (p.num_joints == 1) {
    (*w)[common::Index(p.joints[0])] += scale;
    return;
  }
  const double up0 = SmoothStep(p.split[0] - p.split_blend, p.split[0] + p.split_blend, y);
  if (p.num_joints == 2) {
    (*w)[common::Index(p.joints[0])] += scale * (1.0 - up0);
    (*w)[common::Index(p.joints[1])] += scale * up0;
    return;
  }
  const double up1 = SmoothStep(p.split[1] - p.split_blend, p.split[1] + p.split_blend, y);
  (*w)[common::Index(p.joints[0])] += scale * (1.0 - up0);
  (*w)[common::Index(p.joints[1])] += scale * (up0 - up1 > 0 ? up0 - up1 : 0.0);
  (*w)[common::Index(p.joints[2])] += scale * up1;
}

enum class Region { kSkin, kShirtTorso, kShirtArm, kTrousersPelvis, kTrousersLeg, kHead };

float Fold(double x, double z) { return static_cast<float>(std::abs(std::atan2(x, z)) / kPi); }

// Width of the skin-weight blend across a joint, metres per unit of stature / 1.75 m.
constexpr double kSkinBlendPerKh = 0.022;

// Skin weights at rest-frame point p (on or near the surface): every primitive near the surface
// here votes for its joints with a kernel of its distance excess over the closest one, so weights
// fade across the fillet between two segments instead of jumping at the label boundary. Returns
// the closest primitive; d is scratch (one distance per primitive). tau: width of the weight blend
// across a joint, metres. Used for the body and its shadow proxy alike.
std::size_t SkinAt(const BodyField& field, const Vec3& p, double tau, std::vector<double>* dist,
                   SkinInfluence* out) {
  const auto& prims = field.prims();
  std::vector<double>& d = *dist;
  d.resize(prims.size());
  std::size_t best = 0;
  for (std::size_t i = 0; i < prims.size(); ++i) {
    d[i] = field.PrimDistance(i, p);
    if (d[i] < d[best]) best = i;
  }
  std::array<double, common::kNumJoints> w{};
  for (std::size_t i = 0; i < prims.size(); ++i) {
    const double x = (d[i] - d[best]) / tau;
    if (x >= 1.0) continue;
    PrimJointWeights(prims[i], p.y(), &w, (1.0 - x) * (1.0 - x));
  }
  int dom = 0;
  for (int j = 1; j < common::kNumJoints; ++j) {
    if (w[j] > w[dom]) dom = j;
  }
  // Blending between bones that do not meet (left and right thigh at the crotch, arm and
  // hip) would drag skin across the body; keep the dominant bone and its neighbours only.
  std::array<std::pair<double, int>, common::kNumJoints> cand;
  for (int j = 0; j < common::kNumJoints; ++j) {
    const bool keep = Adjacent(static_cast<Joint>(j), static_cast<Joint>(dom)) && w[j] > 1e-3;
    cand[j] = {keep ? w[j] : 0.0, j};
  }
  std::sort(cand.begin(), cand.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  double sum = 0;
  for (int k = 0; k < 4; ++k) sum += cand[k].first;
  for (int k = 0; k < 4; ++k) {
    out->joint[k] = static_cast<std::uint8_t>(cand[k].first > 0 ? cand[k].second : cand[0].second);
    out->weight[k] = static_cast<float>(cand[k].first / sum);
  }
  return best;
}

void LabelSkinDress(const BodyField& field, const AvatarPreset& preset, double kh, Mesh* mesh) {
  const auto& prims = field.prims();
  const Landmarks& lm = field.landmarks();
  const std::size_t n = mesh->positions.size();
  mesh->part_ids.resize(n);
  mesh->skin.resize(n);
  mesh->colors.resize(n);
  mesh->uvs.resize(n);
  std::vector<double> d(prims.size());
  const double tau = kSkinBlendPerKh * kh;  // width of the weight blend across a joint, metres
  const AvatarAppearance& look = preset.look;
  const Eigen::Vector3f white(1, 1, 1);
  using A = AvatarAtlas;
  auto J = [&](Joint j) { return lm.joint[common::Index(j)]; };

  for (std::size_t v = 0; v < n; ++v) {
    const Vec3 p = mesh->positions[v].cast<double>();
    const std::size_t best = SkinAt(field, p, tau, &d, &mesh->skin[v]);
    const Prim& bp = prims[best];
    Segment seg = bp.segment;
    if (bp.kind == Kind::kTrunk && p.y() < lm.waist_y) seg = Segment::kPelvis;
    mesh->part_ids[v] = static_cast<std::uint8_t>(seg);

    // Dressing.
    Region region = Region::kSkin;
    switch (seg) {
      case Segment::kHead:
        region = Region::kHead;
        break;
      case Segment::kTorso: {
        // Only the neck is bare; the collar dips at the front.
        const double front = std::clamp(p.z() / (0.1 * kh), 0.0, 1.0);
        const double collar = lm.shirt_top_y - lm.collar_front_drop * front;
        region = bp.dress == Dress::kNeck && p.y() > collar ? Region::kSkin : Region::kShirtTorso;
        break;
      }
      case Segment::kPelvis:
        region = Region::kTrousersPelvis;
        break;
      case Segment::kLUpperArm:
      case Segment::kRUpperArm:
      case Segment::kLLowerArm:
      case Segment::kRLowerArm:
      case Segment::kLHand:
      case Segment::kRHand:
        region = Region::kShirtArm;
        break;
      case Segment::kLUpperLeg:
      case Segment::kRUpperLeg:
      case Segment::kLLowerLeg:
      case Segment::kRLowerLeg:
      default:
        region = Region::kTrousersLeg;
        break;
    }
    Eigen::Vector3f color = white;
    Eigen::Vector2f uv(A::kWhiteSkinU, A::kWhiteSkinV);
    auto lerp_v = [](double y, double y0, double y1, float v0, float v1) {
      const double t = std::clamp((y - y0) / (y1 - y0), 0.0, 1.0);
      return static_cast<float>(v0 + t * (v1 - v0));
    };
    switch (region) {
      case Region::kSkin:
        color = look.skin_rgb;
        break;
      case Region::kHead: {
        color = bp.dress == Dress::kHair ? look.hair_rgb : look.skin_rgb;
        // Azimuthal map centred on the face: continuous over the whole head, so no triangle
        // straddles a seam; the back of the head maps to the rim, far from the face features.
        const Vec3 dir = (p - lm.head_centre).normalized();
        const double alpha = std::acos(std::clamp(dir.z(), -1.0, 1.0)) / kPi;
        const double phi = std::atan2(dir.y(), dir.x());
        uv = Eigen::Vector2f(static_cast<float>(A::kHeadCenterU + A::kHeadRadius * alpha * std::cos(phi)),
                             static_cast<float>(A::kHeadCenterV - A::kHeadRadius * alpha * std::sin(phi)));
        break;
      }
      case Region::kShirtTorso: {
        const double cz = 0.0;
        uv.x() = A::kShirtTorsoU0 + (A::kShirtTorsoU1 - A::kShirtTorsoU0) * Fold(p.x(), p.z() - cz);
        uv.y() = lerp_v(p.y(), lm.waist_y, lm.shirt_top_y, 0.0f, 1.0f);
        break;
      }
      case Region::kShirtArm: {
        // Bare forearms and hands share the sleeve's chart, whose texels below the sleeve end
        // hold the skin colour: the sleeve's edge is then as sharp as the texture.
        const bool left = p.x() > 0;
        const Vec3 axis = J(left ? Joint::kLShoulder : Joint::kRShoulder);
        const double x = left ? p.x() - axis.x() : axis.x() - p.x();
        uv.x() = A::kShirtArmU0 + (A::kShirtArmU1 - A::kShirtArmU0) * Fold(x, p.z() - axis.z());
        uv.y() = lerp_v(p.y(), lm.hand_tip_y, lm.arm_top_y, 0.0f, 1.0f);
        break;
      }
      case Region::kTrousersPelvis:
        uv.x() = 0.5f + 0.5f * Fold(p.x(), p.z());
        uv.y() = lerp_v(p.y(), lm.waist_y, lm.crotch_y, 0.0f, A::kTrousersPelvisV1);
        break;
      case Region::kTrousersLeg: {
        // Shoes likewise share the trouser leg's chart (shoe colour below the hem).
        const bool left = p.x() > 0;
        const Vec3 hip = J(left ? Joint::kLHip : Joint::kRHip);
        const double x = left ? p.x() - hip.x() : hip.x() - p.x();
        uv.x() = 0.5f + 0.5f * Fold(x, p.z() - hip.z());
        uv.y() = lerp_v(p.y(), hip.y(), 0.0, A::kTrousersPelvisV1, A::kTrousersLegV1);
        break;
      }
    }
    mesh->colors[v] = color;
    mesh->uvs[v] = uv;
  }
}

// ------------------------------------------------------------------------------------------
// Texture atlas.

/// Smooth value noise on a periodic lattice; deterministic from the stream it was filled from.
class ValueNoise {
 public:
  explicit ValueNoise(common::Random* rng) {
    for (auto& v : lattice_) v = static_cast<float>(rng->Uniform());
  }
  double operator()(double x, double y) const {
    const double fx = std::floor(x), fy = std::floor(y);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    const double tx = SmoothStep(0, 1, x - fx), ty = SmoothStep(0, 1, y - fy);
    auto at = [&](int i, int j) { return lattice_[((j & 63) << 6) | (i & 63)]; };
    const double a = at(ix, iy) + tx * (at(ix + 1, iy) - at(ix, iy));
    const double b = at(ix, iy + 1) + tx * (at(ix + 1, iy + 1) - at(ix, iy + 1));
    return a + ty * (b - a);
  }

 private:
  std::array<float, 64 * 64> lattice_{};
};

cv::Vec3b Bgr(const Eigen::Vector3f& rgb) {
  auto c = [](float x) { return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  return cv::Vec3b(c(rgb.z()), c(rgb.y()), c(rgb.x()));
}

cv::Mat MakeTexture(const AvatarPreset& preset, const Landmarks& lm, double kh, int size) {
  using A = AvatarAtlas;
  const AvatarAppearance& look = preset.look;
  cv::Mat tex(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  common::Random rng = common::Random::Stream(0x5eedu, "avatar_texture:" + preset.name);
  const ValueNoise blobs(&rng);
  const ValueNoise fabric(&rng);
  const double sz = static_cast<double>(size);
  const double stripe_m = 0.028 * kh, check_m = 0.045 * kh, blob_m = 0.07 * kh;

  // Shirt: pattern as a function of metres around (s) and along (t) the body, so that stripes
  // are equally wide on torso and sleeves although their charts have different scales.
  auto shirt = [&](double s, double t) {
    double mix = 0.0;
    switch (look.shirt_pattern) {
      case AvatarAppearance::Pattern::kPlain:
        break;
      case AvatarAppearance::Pattern::kStripes:
        mix = static_cast<int>(std::floor(t / stripe_m)) % 2 == 0 ? 0.0 : 1.0;
        break;
      case AvatarAppearance::Pattern::kChecks: {
        const int c = static_cast<int>(std::floor(s / check_m)) + static_cast<int>(std::floor(t / check_m));
        mix = (c & 1) ? 1.0 : 0.0;
        break;
      }
      case AvatarAppearance::Pattern::kNoise: {
        const double nv = 0.65 * blobs(s / blob_m, t / blob_m) + 0.35 * blobs(2.7 * s / blob_m + 17.0, 2.7 * t / blob_m + 5.0);
        mix = SmoothStep(0.42, 0.58, nv);
        break;
      }
    }
    Eigen::Vector3f c = look.shirt_rgb + static_cast<float>(mix) * (look.shirt_rgb2 - look.shirt_rgb);
    const double grain = fabric(s / 0.004, t / 0.004) - 0.5;
    return Eigen::Vector3f(c * static_cast<float>(1.0 + 0.08 * grain));
  };
  auto fill = [&](float u0, float u1, float v0, float v1, double s_len, double t_len, auto&& colour) {
    const int x0 = static_cast<int>(std::floor(u0 * sz)), x1 = static_cast<int>(std::ceil(u1 * sz));
    const int y0 = static_cast<int>(std::floor(v0 * sz)), y1 = static_cast<int>(std::ceil(v1 * sz));
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const double u = ((x + 0.5) / sz - u0) / (u1 - u0);
        const double v = ((y + 0.5) / sz - v0) / (v1 - v0);
        tex.at<cv::Vec3b>(y, x) = Bgr(colour(u * s_len, v * t_len));
      }
    }
  };
  const double torso_t = lm.shirt_top_y - lm.waist_y;
  const double arm_t = lm.arm_top_y - lm.hand_tip_y;
  const double sleeve_t = lm.sleeve_end_y - lm.hand_tip_y;
  fill(A::kShirtTorsoU0, A::kShirtTorsoU1, 0.0f, 1.0f, lm.torso_half_circ, torso_t, shirt);
  fill(A::kShirtArmU0, A::kShirtArmU1, 0.0f, 1.0f, lm.arm_half_circ, arm_t, [&](double s, double t) {
    return t <= sleeve_t ? look.skin_rgb : shirt(s, t - sleeve_t);
  });
  auto trousers = [&](double s, double t) {
    // Denim-like: diagonal twill plus a little mottling, low contrast.
    const double twill = 0.5 + 0.5 * std::sin(2.0 * kPi * (s + t) / 0.006);
    const double mottle = fabric(s / 0.03 + 40.0, t / 0.03) - 0.5;
    return Eigen::Vector3f(look.trousers_rgb * static_cast<float>(0.94 + 0.08 * twill + 0.12 * mottle));
  };
  const Vec3 hip = lm.joint[common::Index(Joint::kLHip)];
  fill(0.5f, 1.0f, 0.0f, A::kTrousersPelvisV1, lm.pelvis_half_circ, lm.waist_y - lm.crotch_y, trousers);
  const double hem_t = hip.y() - lm.shoe_top_y;
  fill(0.5f, 1.0f, A::kTrousersPelvisV1, A::kTrousersLegV1, lm.leg_half_circ, hip.y(), [&](double s, double t) {
    return t >= hem_t ? look.shoe_rgb : trousers(s, t);
  });

  // Face features in the head disk, multiplied with the skin colour by the renderer: darker
  // eyes, brows and lips give a face detector something to find at +Z.
  const int cx = static_cast<int>(A::kHeadCenterU * sz), cy = static_cast<int>(A::kHeadCenterV * sz);
  const double R = A::kHeadRadius * sz;
  const double depth = lm.head_depth;
  for (int y = static_cast<int>(cy - R); y <= static_cast<int>(cy + R); ++y) {
    for (int x = static_cast<int>(cx - R); x <= static_cast<int>(cx + R); ++x) {
      const double du = (x + 0.5) - A::kHeadCenterU * sz, dv = (y + 0.5) - A::kHeadCenterV * sz;
      const double rho = std::hypot(du, dv) / R;
      if (rho > 0.45) continue;
      const double alpha = rho * kPi, phi = std::atan2(-dv, du);
      const Vec3 dir(std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi), std::cos(alpha));
      // Where the ray from the head centre meets the face plane, in metres on the face.
      const double fx = dir.x() / dir.z() * depth / kh, fy = dir.y() / dir.z() * depth / kh;
      auto in = [&](double ex, double ey, double ax, double ay) {
        const double a = (fx - ex) / ax, b = (fy - ey) / ay;
        return a * a + b * b <= 1.0;
      };
      float shade = 1.0f;
      Eigen::Vector3f tint(1, 1, 1);
      const double eye_y = 0.004, brow_y = 0.024, mouth_y = -0.052;
      if (in(0.033, eye_y, 0.005, 0.005) || in(-0.033, eye_y, 0.005, 0.005)) {
        shade = 0.15f;  // iris and pupil
      } else if (in(0.033, eye_y, 0.014, 0.0065) || in(-0.033, eye_y, 0.014, 0.0065)) {
        shade = 0.55f;  // eye socket shadow and lashes
      } else if (in(0.034, brow_y, 0.018, 0.0035) || in(-0.034, brow_y, 0.018, 0.0035)) {
        shade = 0.45f;
      } else if (in(0.0, mouth_y, 0.022, 0.0055)) {
        tint = Eigen::Vector3f(0.78f, 0.50f, 0.50f);
      } else if (in(0.0, -0.031, 0.014, 0.004)) {
        shade = 0.8f;  // shadow under the nose
      }
      if (shade < 1.0f || tint.x() < 1.0f) tex.at<cv::Vec3b>(y, x) = Bgr(tint * shade);
    }
  }
  return tex;
}

}  // namespace

bool AvatarMeshOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(voxel_m == 0.0 || (voxel_m >= 0.003 && voxel_m <= 0.05)))
    return fail("voxel_m must be 0 (automatic) or in [0.003, 0.05] m");
  if (smoothing_iterations < 0 || smoothing_iterations > 50)
    return fail("smoothing_iterations must be in [0, 50]");
  if (refine_iterations < 0 || refine_iterations > 10) return fail("refine_iterations must be in [0, 10]");
  if (!(shadow_proxy_voxel_scale == 0.0 ||
        (shadow_proxy_voxel_scale >= 1.0 && shadow_proxy_voxel_scale <= 8.0)))
    return fail("shadow_proxy_voxel_scale must be 0 (no proxy) or in [1, 8]");
  if (!(shadow_proxy_inset_cells >= 0.0 && shadow_proxy_inset_cells <= 1.0))
    return fail("shadow_proxy_inset_cells must be in [0, 1]");
  if (texture_size < 128 || texture_size > 4096 || (texture_size & (texture_size - 1)) != 0)
    return fail("texture_size must be a power of two in [128, 4096]");
  return true;
}

namespace {

// A grid of cell h around the field's bounds (pad cells beyond them) holding field + inset.
Grid SampleField(const BodyField& field, double h, double pad_cells, double inset) {
  Grid g;
  g.h = h;
  const Eigen::AlignedBox3d box = field.Bounds();
  const Vec3 pad = Vec3::Constant(pad_cells * h);
  g.origin = box.min() - pad;
  const Vec3 ext = box.max() + pad - g.origin;
  g.nx = static_cast<int>(std::ceil(ext.x() / h)) + 1;
  g.ny = static_cast<int>(std::ceil(ext.y() / h)) + 1;
  g.nz = static_cast<int>(std::ceil(ext.z() / h)) + 1;
  g.f.resize(static_cast<std::size_t>(g.nx) * g.ny * g.nz);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        g.f[g.Index(i, j, k)] = static_cast<float>(field.Eval(g.Pos(i, j, k)) + inset);
  return g;
}

// Area-weighted face normals, unit (the +Y axis where a vertex's faces cancel).
void FaceNormals(Mesh* mesh) {
  std::vector<Eigen::Vector3f>& n = mesh->normals;
  n.assign(mesh->positions.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
    const auto& p0 = mesh->positions[mesh->indices[t]];
    const Eigen::Vector3f fn = (mesh->positions[mesh->indices[t + 1]] - p0)
                                   .cross(mesh->positions[mesh->indices[t + 2]] - p0);
    for (int e = 0; e < 3; ++e) n[mesh->indices[t + e]] += fn;
  }
  for (auto& v : n) v = v.norm() > 0.0f ? v.normalized() : Eigen::Vector3f(0, 1, 0);
}

// The shadow-caster proxy (Avatar::shadow_mesh): marching cubes of the same field on cells
// options.shadow_proxy_voxel_scale times coarser, of the level set inset inside the surface,
// vertices refined onto that level set. Skin weights come from SkinAt at the point of the true
// surface nearest each vertex (one field-gradient step outwards), as for the body's own vertices.
void BuildShadowProxy(const BodyField& field, const AvatarMeshOptions& options, double h,
                      double kh, const std::string& name, Mesh* proxy) {
  const double hp = options.shadow_proxy_voxel_scale * h;
  const double inset = options.shadow_proxy_inset_cells * hp;
  const Grid g = SampleField(field, hp, 1.5, inset);
  Mesh& m = *proxy;
  m = Mesh();
  m.name = name + "_shadow";
  Polygonise(field, g, options.refine_iterations, inset, &m);
  FaceNormals(&m);
  m.colors.assign(m.positions.size(), Eigen::Vector3f(1, 1, 1));
  m.skin.resize(m.positions.size());
  std::vector<double> d;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3 p = m.positions[v].cast<double>();
    const Vec3 gr = field.Gradient(p, 0.25 * h);
    const Vec3 q = gr.norm() > 1e-6 ? Vec3(p + inset * gr.normalized()) : p;
    SkinAt(field, q, kSkinBlendPerKh * kh, &d, &m.skin[v]);
  }
}

}  // namespace

bool BuildAvatar(const AvatarPreset& preset, const AvatarMeshOptions& options, Avatar* out,
                 AvatarBuildSummary* summary, std::string* error) {
  std::string why;
  if (!preset.body.IsValid(&why)) {
    if (error) *error = "avatar preset '" + preset.name + "': body: " + why;
    return false;
  }
  if (!options.IsValid(&why)) {
    if (error) *error = "avatar preset '" + preset.name + "': mesh options: " + why;
    return false;
  }
  Avatar a;
  a.name = preset.name;
  a.body = preset.body;
  a.lengths = preset.body.Lengths();
  a.skeleton = common::MakeSkeleton(a.lengths);
  a.rest_root_height_m = common::RootHeight(a.lengths);
  const double H = preset.body.ScaledHeight();
  const double kh = H / 1.75;
  const double h = options.voxel_m > 0.0 ? options.voxel_m : H / 90.0;

  const BodyField field(preset, a.skeleton, a.lengths, a.rest_root_height_m, h);
  const Grid g = SampleField(field, h, 2.5, 0.0);

  Mesh& mesh = a.mesh;
  mesh.name = "avatar_" + preset.name;
  Polygonise(field, g, options.refine_iterations, 0.0, &mesh);
  TaubinSmooth(options.smoothing_iterations, &mesh);
  mesh.normals.resize(mesh.positions.size());
  // Face normals as the fallback where the field's gradient vanishes (exactly between blends).
  std::vector<Eigen::Vector3f> face_n(mesh.positions.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto& p0 = mesh.positions[mesh.indices[t]];
    const Eigen::Vector3f n = (mesh.positions[mesh.indices[t + 1]] - p0).cross(mesh.positions[mesh.indices[t + 2]] - p0);
    for (int e = 0; e < 3; ++e) face_n[mesh.indices[t + e]] += n;
  }
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3 gr = field.Gradient(mesh.positions[v].cast<double>(), 0.25 * h);
    const Eigen::Vector3f fn = face_n[v].normalized();
    Eigen::Vector3f n = gr.norm() > 1e-6 ? gr.normalized().cast<float>() : fn;
    // The field is only approximately Euclidean; where it disagrees strongly with the surface
    // (a pinched fillet), the surface wins.
    if (n.dot(fn) < 0.2f) n = fn;
    mesh.normals[v] = n;
  }
  LabelSkinDress(field, preset, kh, &mesh);
  mesh.texture = MakeTexture(preset, field.landmarks(), kh, options.texture_size);

  if (options.shadow_proxy_voxel_scale > 0.0) {
    BuildShadowProxy(field, options, h, kh, mesh.name, &a.shadow_mesh);
  }

  std::string manifold_error;
  const bool closed = IsClosedManifold(mesh, &manifold_error);
  if (!mesh.IsValid(&why) || (!a.shadow_mesh.positions.empty() && !a.shadow_mesh.IsValid(&why))) {
    if (error) *error = "avatar preset '" + preset.name + "': " + why;
    return false;
  }
  if (summary) {
    summary->vertices = static_cast<int>(mesh.positions.size());
    summary->triangles = static_cast<int>(mesh.NumTriangles());
    summary->closed = closed;
    summary->voxel_m = h;
    summary->shadow_triangles = static_cast<int>(a.shadow_mesh.NumTriangles());
    summary->message = "avatar '" + preset.name + "': " + std::to_string(summary->vertices) +
                       " vertices, " + std::to_string(summary->triangles) + " triangles, " +
                       (closed ? "closed" : "NOT closed (" + manifold_error + ")") +
                       ", shadow proxy " + std::to_string(summary->shadow_triangles) + " triangles";
  }
  *out = std::move(a);
  return true;
}

}  // namespace posebench::sim
