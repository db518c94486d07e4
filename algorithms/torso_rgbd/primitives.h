// Paper 000's 3D primitives: the shoulder joint as a sphere fitted by least squares with its
// radius bounded (section 2.2), and the torso (and arm parts) as an arbitrarily oriented
// ellipsoid (eq. 1-2) fitted by minimising the ray pseudo-distance (eq. 3-5) with the paper's
// finite-difference, adaptive-step search (section 2.3).
//
// Points and centres are in whatever metric frame the caller uses (torso_rgbd: the camera's
// OpenCV frame), metres. Nothing here allocates per call beyond its result.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "algorithms/common/option_fields.h"

namespace posebench::torso_rgbd {

// ---------------------------------------------------------------------------------------------
// Sphere

struct SphereFitOptions {
  /// The radius is kept in [min_radius_m, max_radius_m]: the expected joint size bounds it
  /// ("to bound the radius of the sphere within certain limits"). Metres.
  double min_radius_m = 0.03;
  double max_radius_m = 0.09;
  /// Gauss-Newton iterations on the geometric distance after the algebraic start.
  int max_iterations = 10;
  /// Stop when the centre moves less than this in an iteration. Metres.
  double tolerance_m = 1e-4;
  /// Weight, per point, of a prior that holds the centre near its start (one start radius
  /// behind the points' mean along the view): a depth camera sees a cap of the joint, and on a
  /// flat cap a sphere of bounded radius may slide along the surface at almost no cost.
  double centre_prior_weight = 0.05;
  bool IsValid(std::string* error) const;
};

struct SphereFit {
  bool ok = false;            ///< false: fewer than 4 points, or degenerate (all on a plane)
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  bool radius_clamped = false;  ///< the free fit's radius was outside the bounds
  double rms_m = 0.0;           ///< RMS of |p - c| - r over the points
  int iterations = 0;
};

/// Least-squares sphere through `points`: the algebraic fit (linear in c and |c|^2 - r^2) as
/// the start, then Gauss-Newton on sum (|p - c| - r)^2 with r held in the bounds (a bounded
/// radius makes the fit of a small cap, which is all a depth camera sees of a shoulder,
/// well-posed). `view_dir` (unit, from the camera towards the points) breaks the tie of a
/// nearly flat cap: the centre is put behind the surface as seen from the camera.
SphereFit FitSphere(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& view_dir,
                    const SphereFitOptions& options);

// ---------------------------------------------------------------------------------------------
// Ellipsoid

/// (X - C)^T R^T A R (X - C) = 1 (eq. 1), A = diag(1/a^2, 1/b^2, 1/c^2) (eq. 2). R maps the
/// frame's coordinates into the ellipsoid's own axes (rows of R are its axes); a, b, c are the
/// semi-axes along them. Metres.
struct Ellipsoid {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Ones();  ///< (a, b, c)

  /// Axis k (0 = a, 1 = b, 2 = c) in the frame's coordinates (row k of R), unit.
  Eigen::Vector3d Axis(int k) const { return R.row(k).transpose(); }
  /// K = (P - C)^T R^T A R (P - C): 1 on the surface, < 1 inside.
  double K(const Eigen::Vector3d& p) const;
};

/// Eq. 4-5: the point where the ray from p towards the centre C meets the surface,
/// X = P + t (C - P) with t = 1 - sqrt(1 / K) (the root that lies between P and C for a point
/// outside, and on the far side of P from C for a point inside). For p at the centre there is no
/// ray: returns p.
Eigen::Vector3d PseudoClosestPoint(const Ellipsoid& e, const Eigen::Vector3d& p);
/// |X - P| for that point: |1 - 1/sqrt(K)| |P - C|, the pseudo-distance eq. 3 sums (squared).
double PseudoDistance(const Ellipsoid& e, const Eigen::Vector3d& p);
/// Eq. 3 with the pseudo-distance: sum over the points of PseudoDistance^2. Metres squared.
double PseudoDistanceCost(const Ellipsoid& e, const std::vector<Eigen::Vector3d>& points);

/// The 9 parameters the search moves: centre (3), orientation as a rotation vector applied
/// after the start's orientation (3, radians), semi-axes (3).
struct EllipsoidFitOptions {
  /// Sweeps over the 9 parameters ("approx. 10" iterations from a strong initial guess).
  int max_iterations = 12;
  /// First steps: centre (metres), orientation (radians), semi-axes (metres).
  double centre_step_m = 0.02;
  double rotation_step_rad = 0.08;
  double axis_step_m = 0.01;
  /// A successful step grows by this factor, a failed one shrinks by 1 / it (the adaptive
  /// step: a step that keeps improving doubles, one that overshoots is halved, as a binary
  /// search along the dimension).
  double step_factor = 2.0;
  /// Converged when every step is below its first step times this, or a sweep lowers the cost
  /// by less than relative_tolerance of it.
  double min_step_fraction = 1.0 / 64.0;
  double relative_tolerance = 1e-4;
  /// Each semi-axis stays within [min, max] of the start's (the anthropometric size) times
  /// these: a depth camera sees one side of the body, and an unbounded fit can trade the
  /// unseen depth for a larger ellipsoid.
  double min_axis_scale = 0.7;
  double max_axis_scale = 1.4;
  /// A Gaussian prior on the rotation away from the start, for fits whose points leave the
  /// orientation loose (a torso seen side on): turning by theta radians adds
  /// (rotation_prior_m_per_rad theta)^2 to every point's squared pseudo-distance, as if each
  /// point moved that many metres per radian. 0: no prior, the paper's eq. 3 alone.
  double rotation_prior_m_per_rad = 0.0;
  bool IsValid(std::string* error) const;
  /// Names, units and one-line docs of the fields, for setting them by name.
  std::vector<common::OptionField> Fields();
};

enum class EllipsoidFitTermination {
  kConverged,      ///< steps or improvement fell below the tolerances
  kMaxIterations,  ///< max_iterations sweeps ran first
  kTooFewPoints,   ///< fewer than 9 points: no fit was tried
};
const char* EllipsoidFitTerminationName(EllipsoidFitTermination t);

struct EllipsoidFitSummary {
  EllipsoidFitTermination termination = EllipsoidFitTermination::kTooFewPoints;
  Ellipsoid ellipsoid;
  int iterations = 0;
  int cost_evaluations = 0;
  double initial_cost_m2 = 0.0;
  double final_cost_m2 = 0.0;
  double rms_m = 0.0;  ///< sqrt(final_cost / points)
  bool Usable() const { return termination != EllipsoidFitTermination::kTooFewPoints; }
};

/// Fits an ellipsoid to `points` from `start` by the finite-difference adaptive-step search:
/// each sweep tries, per parameter, a step either way and keeps the better one when it lowers
/// the cost (the step then grows) or shrinks the step when neither does, until no step improves
/// or a termination condition holds. The cost is eq. 3, plus the rotation prior where one is
/// set; the summary's costs and rms are eq. 3's alone.
EllipsoidFitSummary FitEllipsoid(const std::vector<Eigen::Vector3d>& points, const Ellipsoid& start,
                                 const EllipsoidFitOptions& options);

}  // namespace posebench::torso_rgbd
