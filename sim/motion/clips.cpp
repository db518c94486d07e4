#include "sim/motion/clips.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <sstream>
#include <utility>

#include "algorithms/common/random.h"
#include "algorithms/common/rotation.h"

namespace posebench::sim {
namespace {

using common::BodyPose;
using common::Dof;
using common::DegToRad;
using common::EndSite;
using common::Joint;
using common::kPi;
using common::SegmentLengths;
using common::SkeletonModel;

// ---------------------------------------------------------------------------------------------
// Building blocks.

class FunctionMotion final : public Motion {
 public:
  FunctionMotion(std::string name, double duration_s, std::function<BodyPose(double)> f)
      : name_(std::move(name)), duration_(duration_s), f_(std::move(f)) {}
  double DurationS() const override { return duration_; }
  BodyPose Sample(double t_s) const override { return f_(std::clamp(t_s, 0.0, duration_)); }
  std::string Name() const override { return name_; }

 private:
  std::string name_;
  double duration_;
  std::function<BodyPose(double)> f_;
};

// A scalar keyed over time with SmoothStep between keys: every envelope of the clips (raise,
// hold, lower; turn, hold, ...) is one of these, so each movement starts and ends at rest.
class Track {
 public:
  Track& Key(double t, double v) {
    keys_.emplace_back(t, v);
    return *this;
  }
  // A key dt after the last one.
  Track& Then(double dt, double v) { return Key(keys_.empty() ? dt : keys_.back().first + dt, v); }
  double End() const { return keys_.empty() ? 0.0 : keys_.back().first; }
  double operator()(double t) const {
    if (keys_.empty()) return 0.0;
    if (t <= keys_.front().first) return keys_.front().second;
    for (size_t i = 1; i < keys_.size(); ++i) {
      if (t < keys_[i].first) {
        const auto& [t0, v0] = keys_[i - 1];
        const auto& [t1, v1] = keys_[i];
        return v0 + (v1 - v0) * SmoothStep((t - t0) / (t1 - t0));
      }
    }
    return keys_.back().second;
  }

 private:
  std::vector<std::pair<double, double>> keys_;
};

Eigen::Quaterniond Yaw(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
}
Eigen::Quaterniond Pitch(double pitch_forward) {
  // + about +X tips the body's up axis towards its forward axis.
  return Eigen::Quaterniond(Eigen::AngleAxisd(pitch_forward, Eigen::Vector3d::UnitX()));
}

// The neutral standing pose: arms a little away from the thighs so the hands do not cut into
// them when skinned.
BodyPose BasePose(const SegmentLengths& l) {
  BodyPose p;
  p.root_position_m = Eigen::Vector3d(0.0, common::RootHeight(l), 0.0);
  p[Dof::kLShoulderAbduction] = DegToRad(5);
  p[Dof::kRShoulderAbduction] = DegToRad(5);
  p[Dof::kLElbowFlexion] = DegToRad(5);
  p[Dof::kRElbowFlexion] = DegToRad(5);
  return p;
}

// Moves the root vertically so that the lowest heel or toe touches the floor: pelvis bob in the
// gait and the lowering in a bend follow from the leg angles instead of being modelled.
void Ground(const SkeletonModel& model, BodyPose* pose) {
  const common::SkeletonState s = common::ForwardKinematics(model, *pose);
  double lowest = s.end_site_world_m[Index(EndSite::kLHeel)].y();
  for (EndSite e : {EndSite::kLToe, EndSite::kRToe, EndSite::kRHeel}) {
    lowest = std::min(lowest, s.end_site_world_m[Index(e)].y());
  }
  pose->root_position_m.y() -= lowest;
}

// Breathing and a slow postural sway, small enough to stay far inside the limits.
struct Idle {
  double phase[4] = {0, 0, 0, 0};
  explicit Idle(std::uint64_t seed) {
    common::Random rng = common::Random::Stream(seed, "motion_idle");
    for (double& p : phase) p = rng.Uniform(0.0, 2.0 * kPi);
  }
  void Apply(double t, double amount, BodyPose* p) const {
    if (amount <= 0) return;
    (*p)[Dof::kVl5Flexion] += amount * DegToRad(1.0) * std::sin(2 * kPi * 0.25 * t + phase[0]);
    (*p)[Dof::kVc7Flexion] += amount * DegToRad(0.8) * std::sin(2 * kPi * 0.25 * t + phase[0] + 0.6);
    (*p)[Dof::kVl5Lateral] += amount * DegToRad(1.2) * std::sin(2 * kPi * 0.13 * t + phase[1]);
    (*p)[Dof::kSkullbaseTwist] += amount * DegToRad(2.0) * std::sin(2 * kPi * 0.07 * t + phase[2]);
    (*p)[Dof::kSkullbaseFlexion] += amount * DegToRad(1.0) * std::sin(2 * kPi * 0.11 * t + phase[3]);
    // Sway: the pelvis shifts sideways by ankle/hip strategy; modelled as a small root shift.
    p->root_position_m.x() += amount * 0.006 * std::sin(2 * kPi * 0.17 * t + phase[1]);
  }
};

// Turns the pelvis by yaw while the legs keep their heading (hip internal/external rotation
// cancels it), so the feet stay put to within the hips' swing.
void PelvisYawFeetFixed(double yaw, BodyPose* p) {
  p->root_rotation = (p->root_rotation * Yaw(yaw)).normalized();
  (*p)[Dof::kLHipRotation] += yaw;   // axis -Y
  (*p)[Dof::kRHipRotation] -= yaw;   // axis +Y
}

// A stepping layer for turning on the spot: the leg on the turning side lifts first.
void TurnStep(double u, bool left_first, BodyPose* p) {
  if (u <= 0.0 || u >= 1.0) return;
  const double a = std::sin(kPi * std::clamp(2.0 * u, 0.0, 1.0));        // first half: lead leg
  const double b = std::sin(kPi * std::clamp(2.0 * u - 1.0, 0.0, 1.0));  // second half: other
  const double lead = left_first ? a : b, trail = left_first ? b : a;
  (*p)[Dof::kLHipFlexion] += DegToRad(15) * lead;
  (*p)[Dof::kLKneeFlexion] += DegToRad(30) * lead;
  (*p)[Dof::kRHipFlexion] += DegToRad(15) * trail;
  (*p)[Dof::kRKneeFlexion] += DegToRad(30) * trail;
}

// ---------------------------------------------------------------------------------------------
// Walking.

class FloorPath {
 public:
  explicit FloorPath(std::vector<Eigen::Vector2d> pts) : pts_(std::move(pts)) {
    cum_.push_back(0.0);
    for (size_t i = 1; i < pts_.size(); ++i) cum_.push_back(cum_.back() + (pts_[i] - pts_[i - 1]).norm());
  }
  double Length() const { return cum_.back(); }
  Eigen::Vector2d At(double s) const {
    s = std::clamp(s, 0.0, Length());
    for (size_t i = 1; i < pts_.size(); ++i) {
      if (s <= cum_[i] || i + 1 == pts_.size()) {
        const double seg = cum_[i] - cum_[i - 1];
        const double u = seg > 0 ? (s - cum_[i - 1]) / seg : 0.0;
        return pts_[i - 1] + u * (pts_[i] - pts_[i - 1]);
      }
    }
    return pts_.back();
  }
  // The heading of the chord over +-kSmooth: corners become smooth turns of about 2 * kSmooth
  // of walking.
  double Heading(double s) const {
    static constexpr double kSmooth = 0.35;
    Eigen::Vector2d d = At(s + kSmooth) - At(s - kSmooth);
    if (d.norm() < 1e-6) d = At(s + 1e-3) - At(s - 1e-3);
    if (d.norm() < 1e-9) d = pts_.back() - pts_.front();
    return std::atan2(d.x(), d.y());
  }

 private:
  std::vector<Eigen::Vector2d> pts_;
  std::vector<double> cum_;
};

// The gait: phase 0 is the left heel strike. Each foot is in stance for kStance of the cycle
// and moves backwards relative to the hip at a constant rate while it is: over a stance the
// pelvis advances 2 * kStance steps, so the foot's excursion under the hip is that much, and a
// linear excursion keeps the stance foot planted (a sinusoidal hip swing would let it slide at
// about half the walking speed). The swing brings the foot forward again with the knee bent.
struct Gait {
  static constexpr double kStance = 0.6;
  double step_m;   // one step; a stride is two
  double leg_m;    // hip joint to floor, straight leg
  double thigh_m, shank_m;
  double StrideM() const { return 2.0 * step_m; }

  // Forward offset of a foot from its hip, in units of half its excursion: +1 at heel strike.
  static double FootOffset(double ph) {
    const double u = ph - std::floor(ph);
    if (u < kStance) return 1.0 - 2.0 * u / kStance;
    return -1.0 + 2.0 * SmoothStep((u - kStance) / (1.0 - kStance));
  }
  static double SwingKnee(double ph) {  // 0..1 over the swing, peaking early in it
    const double u = ph - std::floor(ph);
    if (u < kStance - 0.05) return 0.0;
    const double w = (u - (kStance - 0.05)) / (1.0 - kStance + 0.05);
    const double s = std::sin(kPi * std::pow(w, 0.8));
    return s * s;
  }
  static double LoadingKnee(double ph) {  // the small knee bend after heel strike
    const double u = ph - std::floor(ph);
    if (u >= 0.4) return 0.0;
    const double s = std::sin(kPi * u / 0.4);
    return s * s;
  }

  // Adds one gait cycle's joint angles at phase (cycles) with amplitude amp in [0, 1].
  void Apply(double phase, double amp, BodyPose* p) const {
    if (amp <= 0.0) return;
    const double half = kStance * step_m;  // half the foot's excursion under the hip
    const double knee_swing = DegToRad(58), knee_load = DegToRad(12);
    // Hip flexion that puts the ankle at the foot offset with the knee bent by kappa:
    // thigh * sin(h) + shank * sin(h - kappa) = x, by Newton from the straight-leg guess.
    auto hip = [&](double ph, double kappa) {
      const double x = amp * half * FootOffset(ph);
      double h = std::asin(std::clamp(x / (thigh_m + shank_m), -0.9, 0.9));
      for (int it = 0; it < 3; ++it) {
        const double f = thigh_m * std::sin(h) + shank_m * std::sin(h - kappa) - x;
        const double df = thigh_m * std::cos(h) + shank_m * std::cos(h - kappa);
        h -= f / df;
      }
      return h;
    };
    const double kl = amp * (knee_load * LoadingKnee(phase) + knee_swing * SwingKnee(phase));
    const double kr = amp * (knee_load * LoadingKnee(phase + 0.5) + knee_swing * SwingKnee(phase + 0.5));
    // Through the swing too the ankle follows the foot offset, so the thigh leads the bent
    // shank forward as in a real swing.
    (*p)[Dof::kLHipFlexion] += hip(phase, kl) + amp * DegToRad(2);
    (*p)[Dof::kRHipFlexion] += hip(phase + 0.5, kr) + amp * DegToRad(2);
    (*p)[Dof::kLKneeFlexion] += kl;
    (*p)[Dof::kRKneeFlexion] += kr;
    // Arms swing against the legs.
    const double c = 2 * kPi * phase;
    const double arm = 0.6 * std::asin(std::clamp(half / leg_m, 0.0, 0.9));
    (*p)[Dof::kLShoulderFlexion] += amp * -arm * std::cos(c);
    (*p)[Dof::kRShoulderFlexion] += amp * arm * std::cos(c);
    (*p)[Dof::kLElbowFlexion] += amp * DegToRad(10) * (1.0 - std::cos(c));
    (*p)[Dof::kRElbowFlexion] += amp * DegToRad(10) * (1.0 + std::cos(c));
    (*p)[Dof::kLShoulderAbduction] += amp * DegToRad(3);
    (*p)[Dof::kRShoulderAbduction] += amp * DegToRad(3);
    // The pelvis turns with the swinging leg and the chest counter-rotates.
    const double pelvis = amp * DegToRad(4) * std::cos(c);
    PelvisYawFeetFixed(pelvis, p);
    (*p)[Dof::kVl5Twist] -= pelvis;
    (*p)[Dof::kVc7Twist] -= 0.5 * pelvis;
    (*p)[Dof::kVl5Flexion] += amp * DegToRad(3);
    (*p)[Dof::kVl5Lateral] += amp * DegToRad(2) * std::sin(c);
  }
};

Gait MakeGait(const SegmentLengths& l, double speed) {
  Gait g;
  g.leg_m = l.thigh_m + l.shank_m + l.ankle_height_m;
  g.thigh_m = l.thigh_m;
  g.shank_m = l.shank_m;
  // Step length grows with leg length and about the square root of speed (0.65 m for a
  // 1.75 m person at 1.2 m/s).
  g.step_m = std::clamp(0.72 * g.leg_m * std::sqrt(speed / 1.2), 0.15, 1.1 * g.leg_m);
  return g;
}

// Walks a floor path with optional turns on the spot before and after.
struct WalkPlan {
  FloorPath path;
  double speed;       // cruise speed, m/s
  double ramp_s;      // speed ramps over this long at both ends
  double walk_s;      // time from the first to the last step
  double t_start;     // walking starts (after the initial turn)
  double yaw_start;   // heading before the initial turn
  double yaw_end;     // heading after the final turn
  double turn0_s, turn1_s;

  // Distance walked t after the walk began.
  double Distance(double t) const {
    const double v = speed, r = ramp_s, T = walk_s, L = path.Length();
    if (t <= 0) return 0.0;
    if (t >= T) return L;
    if (t < r) return v * t * t / (2 * r);
    if (t > T - r) return L - v * (T - t) * (T - t) / (2 * r);
    return v * r / 2 + v * (t - r);
  }
  double Amp(double t) const {
    if (t <= 0 || t >= walk_s) return 0.0;
    return std::min({1.0, t / ramp_s, (walk_s - t) / ramp_s});
  }
};

WalkPlan MakeWalkPlan(std::vector<Eigen::Vector2d> pts, double speed, double turn0_yaw_from,
                      bool turn_first, double yaw_end, bool turn_last) {
  WalkPlan w{FloorPath(std::move(pts)), speed, 0.6, 0, 0, 0, 0, 0, 0};
  const double L = w.path.Length();
  // A short path is walked at the speed that still allows both ramps.
  w.speed = std::min(speed, L / w.ramp_s);
  w.walk_s = w.speed > 0 ? L / w.speed + w.ramp_s : 0.0;
  const double h0 = w.path.Heading(0.0), h1 = w.path.Heading(L);
  w.yaw_start = turn_first ? turn0_yaw_from : h0;
  w.turn0_s = turn_first ? 1.0 : 0.0;
  w.t_start = w.turn0_s;
  w.yaw_end = turn_last ? yaw_end : h1;
  w.turn1_s = turn_last ? 1.0 : 0.0;
  return w;
}

BodyPose WalkPose(const WalkPlan& w, const Gait& g, const Idle& idle, const SkeletonModel& model,
                  const BodyPose& base, double t) {
  BodyPose p = base;
  const double L = w.path.Length();
  double yaw;
  Eigen::Vector2d xz;
  double amp = 0.0, phase = 0.0;
  double turn_u = -1.0;
  bool turn_left = true;
  if (t < w.t_start) {  // initial turn on the spot
    const double h0 = w.path.Heading(0.0);
    const double d = common::WrapAngle(h0 - w.yaw_start);
    turn_u = t / w.turn0_s;
    yaw = w.yaw_start + d * SmoothStep(turn_u);
    turn_left = d > 0;
    xz = w.path.At(0.0);
  } else if (t < w.t_start + w.walk_s) {
    const double tw = t - w.t_start;
    const double s = w.Distance(tw);
    xz = w.path.At(s);
    yaw = w.path.Heading(s);
    amp = w.Amp(tw);
    phase = s / g.StrideM();
  } else {
    const double h1 = w.path.Heading(L);
    const double d = common::WrapAngle(w.yaw_end - h1);
    turn_u = w.turn1_s > 0 ? (t - w.t_start - w.walk_s) / w.turn1_s : 1.0;
    yaw = h1 + d * SmoothStep(turn_u);
    turn_left = d > 0;
    xz = w.path.At(L);
  }
  p.root_position_m.x() = xz.x();
  p.root_position_m.z() = xz.y();
  p.root_rotation = Yaw(yaw);
  g.Apply(phase, amp, &p);
  if (turn_u > 0 && turn_u < 1) TurnStep(turn_u, turn_left, &p);
  idle.Apply(t, 1.0 - amp, &p);
  Ground(model, &p);
  return p;
}

// ---------------------------------------------------------------------------------------------
// Parameter checks.

struct Checker {
  const ClipParams& p;
  std::string* error;
  bool ok = true;
  bool Fail(const std::string& m) {
    if (ok && error) *error = "clip '" + p.name + "': " + m;
    ok = false;
    return false;
  }
  bool Side(std::initializer_list<const char*> allowed) {
    if (p.side.empty()) return true;
    std::string list;
    for (const char* a : allowed) {
      if (p.side == a) return true;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    return Fail("side must be one of " + list + ", got '" + p.side + "'");
  }
};

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool IsLeft(const ClipParams& p) { return p.side == "left"; }

// ---------------------------------------------------------------------------------------------
// The clips: one builder each, found by name in kClips.

// What every clip builder gets: the parameters (the checks all clips share already passed),
// the body, and the helpers that make standing and walking motions for it. Motions outlive
// it: their functions capture copies, never the context.
struct ClipContext {
  const ClipParams& params;
  Checker& check;
  SegmentLengths l;
  SkeletonModel model;
  BodyPose base;
  Idle idle;
  double height = 0.0;  ///< stature H, from the thigh's Drillis-Contini fraction
  bool left = false;
  int reps = 1;
  ClipGrasp* grasp = nullptr;  ///< where a clip that holds a prop says when (MakeClip's)

  double HoldOr(double d) const { return params.hold_s >= 0 ? params.hold_s : d; }
  double DurationOr(double d) const { return params.duration_s > 0 ? params.duration_s : d; }
  std::unique_ptr<Motion> Make(double duration, std::function<BodyPose(double)> f) const {
    return std::make_unique<FunctionMotion>(params.name, duration, std::move(f));
  }
  // A standing clip whose action envelope env (0..1) drives a pose-adding function.
  std::unique_ptr<Motion> Standing(double duration, Track env,
                                   std::function<void(double, double, BodyPose*)> act) const {
    return Make(duration, [base = base, idle = idle, model = model, env = std::move(env),
                           act = std::move(act)](double t) {
      BodyPose p = base;
      act(t, env(t), &p);
      idle.Apply(t, 1.0, &p);
      Ground(model, &p);
      return p;
    });
  }
  // Up, hold, down, repeated; default 4 s per repetition.
  Track UpHoldDown(double up_s, double hold_s, double pause_s) const {
    Track env;
    env.Key(0.0, 0.0);
    for (int r = 0; r < reps; ++r) env.Then(pause_s, 0.0).Then(up_s, 1.0).Then(hold_s, 1.0).Then(up_s, 0.0);
    env.Then(pause_s, 0.0);
    return env;
  }
  // Walks the polyline pts, turning on the spot first and last where asked.
  std::unique_ptr<Motion> Walk(std::vector<Eigen::Vector2d> pts, bool turn_first, double yaw_from,
                               bool turn_last, double yaw_to) const {
    const WalkPlan plan = MakeWalkPlan(std::move(pts), params.speed_mps, yaw_from, turn_first, yaw_to, turn_last);
    const Gait gait = MakeGait(l, plan.speed);
    const double natural = plan.turn0_s + plan.walk_s + plan.turn1_s + 0.5;
    return Make(DurationOr(natural), [=, idle = idle, model = model, base = base](double t) {
      return WalkPose(plan, gait, idle, model, base, t);
    });
  }
};

std::unique_ptr<Motion> Stand(const ClipContext& c) {
  return c.Standing(c.DurationOr(5.0), Track(), [](double, double, BodyPose*) {});
}

std::unique_ptr<Motion> RaiseHands(const ClipContext& c, bool both) {
  const Track env = c.UpHoldDown(1.0, c.HoldOr(1.6), 0.2);
  const bool left = c.left;
  return c.Standing(c.DurationOr(env.End()), env, [=](double, double e, BodyPose* p) {
    auto arm = [&](bool is_left) {
      (*p)[is_left ? Dof::kLShoulderFlexion : Dof::kRShoulderFlexion] += e * DegToRad(170);
      (*p)[is_left ? Dof::kLShoulderAbduction : Dof::kRShoulderAbduction] += e * DegToRad(3);
    };
    if (both || left) arm(true);
    if (both || !left) arm(false);
    (*p)[Dof::kSkullbaseFlexion] -= e * DegToRad(8);  // looks up a little at the hand
  });
}

std::unique_ptr<Motion> PointSideways(const ClipContext& c) {
  const double a = c.params.angle_deg != 0 ? c.params.angle_deg : 90.0;
  if (!(a >= 10 && a <= 170)) {
    c.check.Fail("angle_deg must be in [10, 170], got " + Num(a));
    return nullptr;
  }
  const Track env = c.UpHoldDown(1.0, c.HoldOr(1.6), 0.2);
  const bool left = c.left;
  return c.Standing(c.DurationOr(env.End()), env, [=](double, double e, BodyPose* p) {
    (*p)[left ? Dof::kLShoulderAbduction : Dof::kRShoulderAbduction] += e * (DegToRad(a) - DegToRad(5));
    (*p)[left ? Dof::kLElbowFlexion : Dof::kRElbowFlexion] -= e * DegToRad(5);
    (*p)[Dof::kSkullbaseTwist] += e * DegToRad(left ? 35 : -35);  // looks where it points
  });
}

std::unique_ptr<Motion> Wave(const ClipContext& c) {
  const Track env = c.UpHoldDown(0.8, c.HoldOr(2.0), 0.2);
  const bool left = c.left;
  return c.Standing(c.DurationOr(env.End()), env, [=](double t, double e, BodyPose* p) {
    // Upper arm out to the side, forearm up (external rotation), waving by the rotation.
    const Dof ab = left ? Dof::kLShoulderAbduction : Dof::kRShoulderAbduction;
    const Dof rot = left ? Dof::kLShoulderRotation : Dof::kRShoulderRotation;
    const Dof el = left ? Dof::kLElbowFlexion : Dof::kRElbowFlexion;
    const Dof fl = left ? Dof::kLShoulderFlexion : Dof::kRShoulderFlexion;
    (*p)[ab] += e * DegToRad(80);
    (*p)[fl] += e * DegToRad(15);
    (*p)[el] += e * DegToRad(85);
    const double wave = e * e * DegToRad(20) * std::sin(2 * kPi * 1.5 * t);
    (*p)[rot] += e * DegToRad(-65) + wave;
  });
}

// One arm's DOF: shoulder flexion, abduction, rotation, elbow flexion.
std::array<Dof, 4> ArmDofs(bool left) {
  if (left) return {Dof::kLShoulderFlexion, Dof::kLShoulderAbduction, Dof::kLShoulderRotation, Dof::kLElbowFlexion};
  return {Dof::kRShoulderFlexion, Dof::kRShoulderAbduction, Dof::kRShoulderRotation, Dof::kRElbowFlexion};
}

// The arm angles (ArmDofs order) that put the wrist of pose at wrist_target (world), with the
// elbow drawn towards elbow_hint (the arm's one free swivel): damped Gauss-Newton on a
// numerical Jacobian from the guess q, every angle kept 2 deg inside its limits. Solved once
// per clip, when it is built.
// hand_fraction > 0 puts the point that far from the wrist towards the hand's tip at the target
// instead (0.5: the palm's centre, where a hand holds what it grasps).
std::array<double, 4> ReachWrist(const SkeletonModel& model, const BodyPose& pose, bool left,
                                 const Eigen::Vector3d& wrist_target, const Eigen::Vector3d& elbow_hint,
                                 std::array<double, 4> q, double hand_fraction = 0.0) {
  const std::array<Dof, 4> dofs = ArmDofs(left);
  const Joint wrist = left ? Joint::kLWrist : Joint::kRWrist;
  const Joint elbow = left ? Joint::kLElbow : Joint::kRElbow;
  const EndSite tip = left ? EndSite::kLHandTip : EndSite::kRHandTip;
  constexpr double kElbowWeight = 0.3, kMargin = DegToRad(2);
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  auto residual = [&](const std::array<double, 4>& a) {
    BodyPose p = pose;
    for (int i = 0; i < 4; ++i) p[dofs[i]] = a[i];
    const common::SkeletonState s = common::ForwardKinematics(model, p);
    Eigen::Vector3d point = s.Position(wrist);
    if (hand_fraction > 0.0) point += hand_fraction * (s.end_site_world_m[Index(tip)] - point);
    Vec6 r;
    r << point - wrist_target, kElbowWeight * (s.Position(elbow) - elbow_hint);
    return r;
  };
  for (int it = 0; it < 60; ++it) {
    const Vec6 r = residual(q);
    Eigen::Matrix<double, 6, 4> J;
    for (int i = 0; i < 4; ++i) {
      std::array<double, 4> qh = q;
      qh[i] += 1e-6;
      J.col(i) = (residual(qh) - r) / 1e-6;
    }
    const Eigen::Matrix4d A = J.transpose() * J + 1e-4 * Eigen::Matrix4d::Identity();
    const Eigen::Vector4d dq = A.ldlt().solve(-J.transpose() * r);
    for (int i = 0; i < 4; ++i) {
      const common::DofInfo& info = common::GetDofInfo(dofs[i]);
      q[i] = std::clamp(q[i] + std::clamp(dq[i], -0.3, 0.3), info.min_rad + kMargin, info.max_rad - kMargin);
    }
  }
  return q;
}

std::unique_ptr<Motion> HandToFace(const ClipContext& c) {
  const Track env = c.UpHoldDown(0.8, c.HoldOr(1.0), 0.2);
  const bool left = c.left;
  const double sx = left ? 1.0 : -1.0;  // the hand's side: +X is the person's left
  const double H = c.height;
  // Targets in the base pose (the body frame: +X left, +Y up, +Z forward). The wrist just below
  // the skull base (mouth height), 0.11 H in front of it (clear of the nose, 0.08 H) and a little
  // to the hand's side, so the hand (0.108 H, continuing the forearm upwards) covers mouth, nose
  // and eyes; the elbow below it and out to the side, the forearm nearly vertical.
  const common::SkeletonState s0 = common::ForwardKinematics(c.model, c.base);
  const Eigen::Vector3d skull = s0.Position(Joint::kSkullbase);
  const Eigen::Vector3d shoulder = s0.Position(left ? Joint::kLShoulder : Joint::kRShoulder);
  const Eigen::Vector3d wrist_target = skull + Eigen::Vector3d(sx * 0.012 * H, -0.012 * H, 0.11 * H);
  const Eigen::Vector3d elbow_hint(0.6 * shoulder.x(), wrist_target.y() - 0.9 * c.l.forearm_m,
                                   wrist_target.z() + 0.02 * H);
  const std::array<double, 4> q =
      ReachWrist(c.model, c.base, left, wrist_target, elbow_hint,
                 {DegToRad(60), DegToRad(-10), DegToRad(30), DegToRad(130)});
  const std::array<Dof, 4> dofs = ArmDofs(left);
  std::array<double, 4> delta{};
  for (int i = 0; i < 4; ++i) delta[i] = q[i] - c.base[dofs[i]];
  return c.Standing(c.DurationOr(env.End()), env, [=](double, double e, BodyPose* p) {
    // The elbow bends ahead of the shoulder so the hand comes up in front of the body.
    const double e_elbow = std::min(1.0, 1.25 * e);
    for (int i = 0; i < 3; ++i) (*p)[dofs[i]] += e * delta[i];
    (*p)[dofs[3]] += e_elbow * delta[3];
    (*p)[Dof::kSkullbaseFlexion] -= e * DegToRad(6);  // the head tips back a little, drinking
  });
}

// The trunk leaning forward by `lean` over the feet: as bend_forward, half at the hips (the
// pelvis tips, the hips flex, the legs stay vertical), the rest in the spine, the head kept
// level to look ahead.
void LeanForward(double lean, BodyPose* p) {
  p->root_rotation = (p->root_rotation * Pitch(0.5 * lean)).normalized();
  (*p)[Dof::kLHipFlexion] += 0.5 * lean;
  (*p)[Dof::kRHipFlexion] += 0.5 * lean;
  (*p)[Dof::kVl5Flexion] += 0.35 * lean;
  (*p)[Dof::kVc7Flexion] += 0.15 * lean;
  (*p)[Dof::kSkullbaseFlexion] -= 0.5 * lean;
}

std::unique_ptr<Motion> LiftBottle(const ClipContext& c) {
  if (!c.params.prop) {
    c.check.Fail("prop: needs the bottle to lift (a scenario's prop: N)");
    return nullptr;
  }
  const ClipProp& bottle = *c.params.prop;
  if (!(bottle.height_m > 0.02 && bottle.height_m <= 1.0 && bottle.radius_m > 0.005 && bottle.radius_m <= 0.2) ||
      !bottle.position_m.allFinite()) {
    c.check.Fail("prop: a bottle of height " + Num(bottle.height_m) + " m and radius " + Num(bottle.radius_m) +
                 " m cannot be grasped (expected height in (0.02, 1] m, radius in (0.005, 0.2] m)");
    return nullptr;
  }
  const bool left = c.left;
  const double sx = left ? 1.0 : -1.0;  // the hand's side: +X is the person's left
  const double H = c.height;
  const Joint shoulder_joint = left ? Joint::kLShoulder : Joint::kRShoulder;
  // The palm (half-way along the hand) closes on the bottle's near side at 40 % of its height,
  // below its shoulder, coming from the person's shoulder.
  constexpr double kPalm = 0.5;
  const Eigen::Vector3d axis_point = bottle.position_m + Eigen::Vector3d(0.0, 0.4 * bottle.height_m, 0.0);
  const common::SkeletonState s0 = common::ForwardKinematics(c.model, c.base);
  Eigen::Vector3d approach = axis_point - s0.Position(shoulder_joint);
  approach.y() = 0.0;
  if (approach.norm() < 1e-6) approach = Eigen::Vector3d::UnitZ();
  approach.normalize();
  const Eigen::Vector3d palm_grasp = axis_point - bottle.radius_m * approach;
  // The arm reaches 95 % of straight (a locked elbow looks wrong); beyond that the trunk leans
  // over the bottle, up to kMaxLean (a customer leaning over a bar).
  const double reach = 0.95 * (c.l.upper_arm_m + c.l.forearm_m + kPalm * c.l.hand_m);
  constexpr double kMaxLean = DegToRad(35);
  double lean = 0.0;
  BodyPose reach_base = c.base;
  double distance = 0.0;
  for (int deg = 0;; ++deg) {
    lean = DegToRad(deg);
    reach_base = c.base;
    LeanForward(lean, &reach_base);
    Ground(c.model, &reach_base);
    distance = (palm_grasp - common::ForwardKinematics(c.model, reach_base).Position(shoulder_joint)).norm();
    if (distance <= reach || lean >= kMaxLean) break;
  }
  const char* side = left ? "left" : "right";
  if (distance > reach) {
    c.check.Fail("prop: the bottle is out of reach of the " + std::string(side) + " hand: its grasp point is " +
                 Num(std::round(distance * 100) / 100) + " m from the shoulder even leaning " +
                 Num(std::round(common::RadToDeg(kMaxLean))) + " deg, and the hand reaches " +
                 Num(std::round(reach * 100) / 100) + " m; move the person or the bottle closer");
    return nullptr;
  }
  const Eigen::Vector3d shoulder_r = common::ForwardKinematics(c.model, reach_base).Position(shoulder_joint);
  const Eigen::Vector3d elbow_r = 0.5 * (shoulder_r + palm_grasp) + Eigen::Vector3d(sx * 0.06 * H, -0.03 * H, 0.0);
  const std::array<double, 4> q_reach = ReachWrist(c.model, reach_base, left, palm_grasp, elbow_r,
                                                   {DegToRad(50), DegToRad(5), DegToRad(0), DegToRad(30)}, kPalm);
  // The lifted pose, upright: the palm in front of the mouth by the bottle's length above the
  // grip, and of the arm's one free turn (the elbow's swivel about the shoulder-palm line; the
  // hand has no wrist DOF) the one that points the bottle's neck nearest at the mouth, as in
  // drinking; the head tips back a little.
  const Eigen::Vector3d skull = s0.Position(Joint::kSkullbase);
  const Eigen::Vector3d shoulder0 = s0.Position(shoulder_joint);
  const Eigen::Vector3d mouth = skull + Eigen::Vector3d(0.0, -0.025 * H, 0.06 * H);
  const Eigen::Vector3d palm_lift = mouth + Eigen::Vector3d(sx * 0.02 * H, 0.01 * H, 0.6 * bottle.height_m);
  const Joint wrist_joint = left ? Joint::kLWrist : Joint::kRWrist;
  const std::array<Dof, 4> arm = ArmDofs(left);
  Eigen::Vector3d neck_in_wrist;  // the bottle's axis in the wrist frame, as gripped
  {
    BodyPose p = reach_base;
    for (int i = 0; i < 4; ++i) p[arm[i]] = q_reach[i];
    neck_in_wrist = common::ForwardKinematics(c.model, p).T_world_joint[Index(wrist_joint)].linear().transpose() *
                    Eigen::Vector3d::UnitY();
  }
  const Eigen::Vector3d to_mouth = (mouth - palm_lift).normalized();
  const Eigen::Vector3d line = (palm_lift - shoulder0).normalized();
  Eigen::Vector3d down = -Eigen::Vector3d::UnitY() - line * (-line.y());  // "down", across the line
  down.normalize();
  const Eigen::Vector3d across = line.cross(down);
  std::array<double, 4> q_lift{};
  double best = -2.0;
  for (int k = -6; k <= 6; ++k) {  // swivels 15 deg apart, the elbow on the lower half
    const double phi = DegToRad(15.0 * k);
    const Eigen::Vector3d elbow_hint =
        0.5 * (shoulder0 + palm_lift) + 0.5 * c.l.upper_arm_m * (std::cos(phi) * down + std::sin(phi) * across);
    const std::array<double, 4> q = ReachWrist(c.model, c.base, left, palm_lift, elbow_hint,
                                               {DegToRad(60), DegToRad(-10), DegToRad(30), DegToRad(110)}, kPalm);
    BodyPose p = c.base;
    for (int i = 0; i < 4; ++i) p[arm[i]] = q[i];
    const common::SkeletonState s = common::ForwardKinematics(c.model, p);
    const double score = (s.T_world_joint[Index(wrist_joint)].linear() * neck_in_wrist).dot(to_mouth);
    if (score > best + 1e-9) {
      best = score;
      q_lift = q;
    }
  }
  // Whether the palm got there: the IK trades a little reach for the elbow hint.
  {
    BodyPose p = reach_base;
    const std::array<Dof, 4> dofs = ArmDofs(left);
    for (int i = 0; i < 4; ++i) p[dofs[i]] = q_reach[i];
    const common::SkeletonState s = common::ForwardKinematics(c.model, p);
    const Eigen::Vector3d w = s.Position(left ? Joint::kLWrist : Joint::kRWrist);
    const Eigen::Vector3d palm = w + kPalm * (s.end_site_world_m[Index(left ? EndSite::kLHandTip : EndSite::kRHandTip)] - w);
    if ((palm - palm_grasp).norm() > 0.03) {
      c.check.Fail("prop: the " + std::string(side) + " hand cannot get to the bottle (its palm stops " +
                   Num(std::round((palm - palm_grasp).norm() * 100) / 100) +
                   " m short within the arm's joint limits); move the person or the bottle");
      return nullptr;
    }
  }
  // Phase: 0 rest, 1 at the bottle (grasped), 2 lifted. Between keys SmoothStep, so every
  // movement starts and ends at rest; the pose at phase 1 has no idle sway, so it is the same
  // at the grasp and at the release and the bottle goes back exactly where it stood.
  constexpr double kPause = 0.3, kReach = 1.2, kGrip = 0.3, kLift = 1.0;
  const double hold = c.HoldOr(2.0);
  Track phase;
  phase.Key(0.0, 0.0).Then(kPause, 0.0).Then(kReach, 1.0).Then(kGrip, 1.0).Then(kLift, 2.0).Then(hold, 2.0);
  phase.Then(kLift, 1.0).Then(kGrip, 1.0).Then(kReach, 0.0).Then(kPause, 0.0);
  const double grasp_s = kPause + kReach;
  const double release_s = grasp_s + kGrip + kLift + hold + kLift + kGrip;
  const double duration = c.DurationOr(phase.End());
  if (duration < release_s + 0.5 * kReach) {
    c.check.Fail("duration_s " + Num(duration) + " s is too short: the bottle is put back at " + Num(release_s) +
                 " s (hold_s " + Num(hold) + " s); give at least " + Num(phase.End()) + " s or 0 (default)");
    return nullptr;
  }
  if (c.grasp) *c.grasp = ClipGrasp{true, grasp_s, release_s, left};
  const std::array<Dof, 4> dofs = ArmDofs(left);
  std::array<double, 4> q0{};
  for (int i = 0; i < 4; ++i) q0[i] = c.base[dofs[i]];
  return c.Make(duration, [=, base = c.base, model = c.model](double t) {
    const double u = phase(t);
    BodyPose p = base;
    const double w = u <= 1.0 ? u : u - 1.0;
    for (int i = 0; i < 4; ++i) {
      p[dofs[i]] = u <= 1.0 ? q0[i] + w * (q_reach[i] - q0[i]) : q_reach[i] + w * (q_lift[i] - q_reach[i]);
    }
    LeanForward(u <= 1.0 ? u * lean : (2.0 - u) * lean, &p);
    if (u > 1.0) p[Dof::kSkullbaseFlexion] -= (u - 1.0) * DegToRad(8);
    Ground(model, &p);
    return p;
  });
}

std::unique_ptr<Motion> TurnTorso(const ClipContext& c) {
  const double a = DegToRad(c.params.angle_deg != 0 ? c.params.angle_deg : 90.0);
  if (!(a > 0 && a <= DegToRad(110))) {
    c.check.Fail("angle_deg must be in (0, 110], got " + Num(common::RadToDeg(a)));
    return nullptr;
  }
  const double hold = c.HoldOr(1.0);
  Track env;
  env.Key(0, 0);
  for (int r = 0; r < c.reps; ++r) {
    env.Then(0.4, 0).Then(1.2, 1).Then(hold, 1).Then(1.2, 0).Then(0.3, 0).Then(1.2, -1).Then(hold, -1).Then(1.2, 0);
  }
  env.Then(0.4, 0);
  return c.Standing(c.DurationOr(env.End()), env, [=](double, double e, BodyPose* p) {
    const double yaw = e * a;
    (*p)[Dof::kVl5Twist] += 0.4 * yaw;
    (*p)[Dof::kVc7Twist] += 0.4 * yaw;
    PelvisYawFeetFixed(0.2 * yaw, p);
  });
}

std::unique_ptr<Motion> BendForward(const ClipContext& c) {
  const double a = DegToRad(c.params.angle_deg != 0 ? c.params.angle_deg : 90.0);
  if (!(a > 0 && a <= DegToRad(120))) {
    c.check.Fail("angle_deg must be in (0, 120], got " + Num(common::RadToDeg(a)));
    return nullptr;
  }
  const Track env = c.UpHoldDown(1.5, c.HoldOr(1.0), 0.5);
  return c.Standing(c.DurationOr(env.End()), env, [=](double, double e, BodyPose* p) {
    const double bend = e * a;
    // Half at the hips (the pelvis tips, the hips flex so the legs stay vertical), half in
    // the spine. The hips lie on the pelvis's x axis, so the feet do not move.
    p->root_rotation = (p->root_rotation * Pitch(0.5 * bend)).normalized();
    (*p)[Dof::kLHipFlexion] += 0.5 * bend;
    (*p)[Dof::kRHipFlexion] += 0.5 * bend;
    (*p)[Dof::kVl5Flexion] += 0.35 * bend;
    (*p)[Dof::kVc7Flexion] += 0.15 * bend;
    // Arms hang towards the floor.
    (*p)[Dof::kLShoulderFlexion] += bend;
    (*p)[Dof::kRShoulderFlexion] += bend;
    (*p)[Dof::kSkullbaseFlexion] -= 0.15 * bend;
  });
}

std::unique_ptr<Motion> Stretch(const ClipContext& c) {
  const Track env = c.UpHoldDown(1.2, c.HoldOr(1.5), 0.3);
  return c.Standing(c.DurationOr(env.End()), env, [=](double, double e, BodyPose* p) {
    (*p)[Dof::kLShoulderFlexion] += e * DegToRad(170);
    (*p)[Dof::kRShoulderFlexion] += e * DegToRad(170);
    (*p)[Dof::kLShoulderAbduction] += e * DegToRad(8);
    (*p)[Dof::kRShoulderAbduction] += e * DegToRad(8);
    (*p)[Dof::kLElbowFlexion] -= e * DegToRad(5);
    (*p)[Dof::kRElbowFlexion] -= e * DegToRad(5);
    (*p)[Dof::kVl5Flexion] -= e * DegToRad(12);
    (*p)[Dof::kVc7Flexion] -= e * DegToRad(8);
    (*p)[Dof::kSkullbaseFlexion] -= e * DegToRad(15);
  });
}

std::unique_ptr<Motion> WalkLine(const ClipContext& c) {
  const double d = c.params.distance_m > 0 ? c.params.distance_m : 4.0;
  return c.Walk({{0, 0}, {0, d}}, false, 0, false, 0);
}

std::unique_ptr<Motion> WalkRectangle(const ClipContext& c) {
  const double w = c.params.size_m.x(), d = c.params.size_m.y();
  if (!(w >= 0.5 && d >= 0.5 && w <= 50 && d <= 50)) {
    c.check.Fail("size_m must be in [0.5, 50] m on both sides, got " + Num(w) + " x " + Num(d));
    return nullptr;
  }
  const double sx = c.left ? 1.0 : -1.0;  // turning left leads to +X
  std::vector<Eigen::Vector2d> pts = {{0, 0}};
  for (int r = 0; r < c.reps; ++r) {
    pts.push_back({0, d});
    pts.push_back({sx * w, d});
    pts.push_back({sx * w, 0});
    pts.push_back({0, 0});
  }
  return c.Walk(pts, false, 0, false, 0);
}

std::unique_ptr<Motion> FollowPath(const ClipContext& c) {
  const std::vector<Eigen::Vector2d>& path = c.params.path_xz_m;
  if (path.size() < 2) {
    c.check.Fail("path_xz_m needs at least 2 points, got " + std::to_string(path.size()));
    return nullptr;
  }
  double len = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (!path[i].allFinite()) {
      c.check.Fail("path_xz_m[" + std::to_string(i) + "] is not finite");
      return nullptr;
    }
    if (i > 0) len += (path[i] - path[i - 1]).norm();
  }
  if (!(len > 0.05)) {
    c.check.Fail("path_xz_m must be longer than 0.05 m, got " + Num(len));
    return nullptr;
  }
  return c.Walk(path, false, 0, false, 0);
}

// enter_view walks in to the origin and turns to face +Z; leave_view turns and walks out.
std::unique_ptr<Motion> EnterOrLeaveView(const ClipContext& c, bool enter) {
  const double d = c.params.distance_m > 0 ? c.params.distance_m : 3.0;
  // side "right": the person's right is -X when facing +Z.
  const double sx = c.left ? 1.0 : -1.0;
  if (enter) return c.Walk({{sx * d, 0}, {0, 0}}, false, 0, true, 0.0);
  return c.Walk({{0, 0}, {sx * d, 0}}, true, 0.0, false, 0);
}

std::unique_ptr<Motion> TurnInPlace(const ClipContext& c) {
  const double hold = c.HoldOr(1.0), turn = 0.8;
  const double dir = c.left ? 1.0 : -1.0;
  Track yaw;
  yaw.Key(0, 0);
  for (int k = 1; k <= 8; ++k) yaw.Then(hold, dir * (k - 1) * kPi / 4).Then(turn, dir * k * kPi / 4);
  yaw.Then(hold, dir * 2 * kPi);
  const double hold_c = hold, turn_c = turn;
  return c.Make(c.DurationOr(yaw.End()), [=, base = c.base, idle = c.idle, model = c.model](double t) {
    BodyPose p = base;
    p.root_rotation = Yaw(yaw(t));
    // Position within one hold + turn period.
    const double period = hold_c + turn_c;
    const double u = (std::fmod(t, period) - hold_c) / turn_c;
    if (t < 8 * period) TurnStep(u, dir > 0, &p);
    idle.Apply(t, 1.0, &p);
    Ground(model, &p);
    return p;
  });
}

std::unique_ptr<Motion> HeadTurn(const ClipContext& c) {
  const double hold = c.HoldOr(0.2), step_s = 0.15;
  const bool do_pos = c.params.side != "right", do_neg = c.params.side != "left";
  Track h;
  h.Key(0, 0).Then(hold, 0);
  if (do_pos) {
    for (int k = 1; k <= 18; ++k) h.Then(step_s, DegToRad(10 * k)).Then(hold, DegToRad(10 * k));
    if (do_neg) h.Then(1.5, 0).Then(hold, 0);
  }
  if (do_neg) {
    for (int k = 1; k <= 18; ++k) h.Then(step_s, DegToRad(-10 * k)).Then(hold, DegToRad(-10 * k));
  }
  return c.Make(c.DurationOr(h.End()), [=, base = c.base, model = c.model](double t) {
    BodyPose p = base;
    const double yaw = h(t);
    const double skull = std::clamp(0.4 * yaw, DegToRad(-70), DegToRad(70));
    const double chest = std::clamp(0.1 * yaw, DegToRad(-18), DegToRad(18));
    p[Dof::kSkullbaseTwist] = skull;
    p[Dof::kVc7Twist] = chest;
    p.root_rotation = Yaw(yaw - skull - chest);
    Ground(model, &p);
    return p;
  });
}

std::unique_ptr<Motion> SitOnChair(const ClipContext& c) {
  const SegmentLengths& l = c.l;
  const double height = c.height;
  const double seat = c.params.seat_height_m > 0 ? c.params.seat_height_m : 0.45 * height / 1.75;
  // The hip joint sits one thigh radius above the seat.
  const double hip_y = seat + common::DrillisContini::kThighRadius * height;
  const double knee_y = l.ankle_height_m + l.shank_m;
  if (!(std::abs(hip_y - knee_y) < 0.7 * l.thigh_m)) {
    c.check.Fail("seat_height_m " + Num(seat) + " is out of reach for this body (hip " + Num(hip_y) +
                 " m vs knee " + Num(knee_y) + " m)");
    return nullptr;
  }
  const double seat_z = -std::sqrt(l.thigh_m * l.thigh_m - (hip_y - knee_y) * (hip_y - knee_y));
  const double hold = c.HoldOr(3.0), trans = 2.0;
  Track u;  // 0 = standing, 1 = seated
  u.Key(0, 0).Then(1.0, 0).Then(trans, 1).Then(hold, 1);
  if (c.params.stand_up) u.Then(trans, 0).Then(1.0, 0);
  const double stand_y = common::RootHeight(l);
  const double T = l.thigh_m, S = l.shank_m, ah = l.ankle_height_m;
  return c.Make(c.DurationOr(u.End()), [=, base = c.base, idle = c.idle, model = c.model](double t) {
    BodyPose p = base;
    const double s = u(t);
    // Lean forward while moving, upright at both ends: the body's weight over the feet.
    const double moving = std::sin(kPi * std::clamp(s, 0.0, 1.0));
    const double lean = DegToRad(35) * moving;
    const double hz = seat_z * s, hy = stand_y + (hip_y - stand_y) * s;
    // Two-link IK in the sagittal plane, the ankle fixed below the start.
    const double dz = 0.0 - hz, dy = ah - hy;
    const double d = std::clamp(std::hypot(dz, dy), std::abs(T - S) + 1e-6, T + S - 1e-9);
    const double phi = std::atan2(dz, -dy);  // hip-to-ankle line from straight down, + forward
    const double beta = std::acos(std::clamp((T * T + d * d - S * S) / (2 * T * d), -1.0, 1.0));
    const double gamma = std::acos(std::clamp((S * S + d * d - T * T) / (2 * S * d), -1.0, 1.0));
    const double thigh = phi + beta, shank = phi - gamma;  // from straight down, + forward
    p.root_position_m = Eigen::Vector3d(0.0, hy, hz);
    p.root_rotation = Pitch(lean);
    for (Dof hf : {Dof::kLHipFlexion, Dof::kRHipFlexion}) p[hf] = thigh + lean;
    for (Dof kf : {Dof::kLKneeFlexion, Dof::kRKneeFlexion}) p[kf] = thigh - shank;
    p[Dof::kVl5Flexion] = DegToRad(10) * moving;
    p[Dof::kSkullbaseFlexion] = -DegToRad(15) * moving;
    // Hands come forward onto the thighs as the person sits.
    for (Dof sf : {Dof::kLShoulderFlexion, Dof::kRShoulderFlexion}) p[sf] = lean + DegToRad(25) * s;
    for (Dof ef : {Dof::kLElbowFlexion, Dof::kRElbowFlexion}) p[ef] = DegToRad(5) + DegToRad(45) * s;
    idle.Apply(t, 0.5, &p);
    Ground(model, &p);
    return p;
  });
}

enum class Lying { kFaceUp, kFaceDown, kArmOut };

std::unique_ptr<Motion> Lie(const ClipContext& c, Lying how) {
  const bool down = how == Lying::kFaceDown;
  const bool arm_out = how == Lying::kArmOut;
  const bool left = c.left;
  // Half the body's depth at the pelvis.
  const double y = 0.1 * c.height / 1.75;
  // Face up: the body's up axis (head) along -Z, front up; face down: head along +Z.
  const Eigen::Quaterniond q = Pitch(down ? kPi / 2 : -kPi / 2);
  return c.Make(c.DurationOr(5.0), [=, base = c.base, idle = c.idle](double t) {
    BodyPose p = base;
    p.root_position_m = Eigen::Vector3d(0.0, y, 0.0);
    p.root_rotation = q;
    if (arm_out) p[left ? Dof::kLShoulderAbduction : Dof::kRShoulderAbduction] = DegToRad(90);
    // Breathing only: a lying body does not sway.
    p[Dof::kVl5Flexion] += DegToRad(0.8) * std::sin(2 * kPi * 0.25 * t + idle.phase[0]);
    return p;
  });
}

struct ClipEntry {
  const char* name;
  std::unique_ptr<Motion> (*build)(const ClipContext&);
  bool side_may_be_both = false;  ///< head_turn: side "both" (its default), "left" or "right"
};

// Every clip, in documentation order (clips.h): ClipNames() is this table's names.
constexpr ClipEntry kClips[] = {
    {"stand", Stand},
    {"raise_hand", [](const ClipContext& c) { return RaiseHands(c, false); }},
    {"raise_both_hands", [](const ClipContext& c) { return RaiseHands(c, true); }},
    {"point_sideways", PointSideways},
    {"wave", Wave},
    {"hand_to_face", HandToFace},
    {"lift_bottle", LiftBottle},
    {"turn_torso", TurnTorso},
    {"bend_forward", BendForward},
    {"stretch", Stretch},
    {"walk_line", WalkLine},
    {"walk_rectangle", WalkRectangle},
    {"follow_path", FollowPath},
    {"turn_in_place", TurnInPlace},
    {"sit_on_chair", SitOnChair},
    {"lie_face_up", [](const ClipContext& c) { return Lie(c, Lying::kFaceUp); }},
    {"lie_face_down", [](const ClipContext& c) { return Lie(c, Lying::kFaceDown); }},
    {"lie_arm_out", [](const ClipContext& c) { return Lie(c, Lying::kArmOut); }},
    {"enter_view", [](const ClipContext& c) { return EnterOrLeaveView(c, true); }},
    {"leave_view", [](const ClipContext& c) { return EnterOrLeaveView(c, false); }},
    {"head_turn", HeadTurn, true},
};

}  // namespace

const std::vector<std::string>& ClipNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const ClipEntry& clip : kClips) v.emplace_back(clip.name);
    return v;
  }();
  return names;
}

std::unique_ptr<Motion> MakeClip(const ClipParams& params, const SegmentLengths& lengths,
                                 std::string* error, ClipGrasp* grasp) {
  if (grasp) *grasp = ClipGrasp{};
  Checker check{params, error};
  const ClipEntry* clip = nullptr;
  for (const ClipEntry& c : kClips) {
    if (params.name == c.name) clip = &c;
  }
  if (clip == nullptr) {
    std::string known;
    for (const auto& n : ClipNames()) known += (known.empty() ? "" : ", ") + n;
    if (error) *error = "unknown clip '" + params.name + "' (known clips: " + known + ")";
    return nullptr;
  }
  if (!(lengths.thigh_m > 0.1 && lengths.shank_m > 0.1 && lengths.hip_to_shoulder_m > 0.1)) {
    check.Fail("segment lengths are not set (thigh, shank, hip_to_shoulder must be > 0.1 m)");
    return nullptr;
  }
  if (!(params.duration_s >= 0.0 && params.duration_s <= 3600.0)) {
    check.Fail("duration_s must be in [0, 3600] (0 = default), got " + Num(params.duration_s));
    return nullptr;
  }
  if (!(params.speed_mps > 0.0 && params.speed_mps <= 2.5)) {
    check.Fail("speed_mps must be in (0, 2.5], got " + Num(params.speed_mps));
    return nullptr;
  }
  if (!(params.repeats >= 1 && params.repeats <= 100)) {
    check.Fail("repeats must be in [1, 100], got " + std::to_string(params.repeats));
    return nullptr;
  }
  if (!(params.hold_s <= 60.0)) {
    check.Fail("hold_s must be at most 60 s (< 0 = default), got " + Num(params.hold_s));
    return nullptr;
  }
  if (!(params.distance_m >= 0.0 && params.distance_m <= 100.0)) {
    check.Fail("distance_m must be in [0, 100] (0 = default), got " + Num(params.distance_m));
    return nullptr;
  }
  const bool side_ok =
      clip->side_may_be_both ? check.Side({"both", "left", "right"}) : check.Side({"left", "right"});
  if (!side_ok) return nullptr;

  const ClipContext context{params,
                            check,
                            lengths,
                            common::MakeSkeleton(lengths),
                            BasePose(lengths),
                            Idle(params.seed),
                            lengths.thigh_m / common::DrillisContini::kThigh,
                            IsLeft(params),
                            params.repeats,
                            grasp};
  return clip->build(context);
}

}  // namespace posebench::sim
