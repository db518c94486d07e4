#include "algorithms/torso_rgbd/primitives.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace posebench::torso_rgbd {
namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

double SphereRms(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& c, double r) {
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double d = (p - c).norm() - r;
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(points.size()));
}

}  // namespace

bool SphereFitOptions::IsValid(std::string* error) const {
  if (!(min_radius_m > 0.0) || !(max_radius_m >= min_radius_m)) {
    return Fail(error, "need 0 < min_radius_m <= max_radius_m");
  }
  if (max_iterations < 0) return Fail(error, "max_iterations must be >= 0");
  if (!(tolerance_m > 0.0)) return Fail(error, "tolerance_m must be > 0");
  if (!(centre_prior_weight >= 0.0)) return Fail(error, "centre_prior_weight must be >= 0");
  return true;
}

SphereFit FitSphere(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& view_dir,
                    const SphereFitOptions& options) {
  SphereFit fit;
  const int n = static_cast<int>(points.size());
  if (n < 4) return fit;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= n;

  // Algebraic start: |q|^2 = 2 c.q + d with q = p - mean (centred for conditioning),
  // d = r^2 - |c|^2.
  Eigen::Matrix4d AtA = Eigen::Matrix4d::Zero();
  Eigen::Vector4d Atb = Eigen::Vector4d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = p - mean;
    const Eigen::Vector4d row(2.0 * q.x(), 2.0 * q.y(), 2.0 * q.z(), 1.0);
    AtA += row * row.transpose();
    Atb += row * q.squaredNorm();
  }
  const double mid_radius = 0.5 * (options.min_radius_m + options.max_radius_m);
  Eigen::Vector3d c = mean + view_dir * mid_radius;
  double r = mid_radius;
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(AtA);
  if (lu.rank() == 4) {
    const Eigen::Vector4d x = lu.solve(Atb);
    const double r2 = x(3) + x.head<3>().squaredNorm();
    const Eigen::Vector3d centre = mean + x.head<3>();
    // A cap seen from the camera has its centre behind the surface; a free fit of a noisy,
    // flat cap may put it in front or far away, and then the view ray is the better start.
    if (r2 > 0.0 && (centre - mean).dot(view_dir) > 0.0) {
      c = centre;
      r = std::sqrt(r2);
    }
  }
  if (r < options.min_radius_m || r > options.max_radius_m) {
    fit.radius_clamped = true;
    r = std::clamp(r, options.min_radius_m, options.max_radius_m);
    // Keep the start's front surface where the points are: the centre one radius behind the mean.
    c = mean + view_dir * r;
  }

  // Gauss-Newton on residuals |p - c| - r and the prior's sqrt(w n) (c - c0), parameters
  // (c, r), r held in bounds.
  const Eigen::Vector3d prior_centre = mean + view_dir * r;
  const double prior = options.centre_prior_weight * n;
  for (int it = 0; it < options.max_iterations; ++it) {
    Eigen::Matrix4d JtJ = Eigen::Matrix4d::Zero();
    Eigen::Vector4d Jtr = Eigen::Vector4d::Zero();
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d d = p - c;
      const double len = d.norm();
      if (len < 1e-12) continue;
      const Eigen::Vector3d u = d / len;
      const Eigen::Vector4d J(-u.x(), -u.y(), -u.z(), -1.0);  // d(|p - c| - r) / d(c, r)
      JtJ += J * J.transpose();
      Jtr += J * (len - r);
    }
    JtJ.topLeftCorner<3, 3>().diagonal().array() += prior;
    Jtr.head<3>() += prior * (c - prior_centre);
    JtJ.diagonal().array() += 1e-9;
    const Eigen::Vector4d step = -JtJ.ldlt().solve(Jtr);
    if (!step.allFinite()) break;
    c += step.head<3>();
    const double free_r = r + step(3);
    if (free_r < options.min_radius_m || free_r > options.max_radius_m) fit.radius_clamped = true;
    r = std::clamp(free_r, options.min_radius_m, options.max_radius_m);
    ++fit.iterations;
    if (step.head<3>().norm() < options.tolerance_m) break;
  }
  if (!c.allFinite()) return fit;
  fit.ok = true;
  fit.centre_m = c;
  fit.radius_m = r;
  fit.rms_m = SphereRms(points, c, r);
  return fit;
}

double Ellipsoid::K(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = R * (p - centre_m);
  return q.x() * q.x() / (semi_axes_m.x() * semi_axes_m.x()) + q.y() * q.y() / (semi_axes_m.y() * semi_axes_m.y()) +
         q.z() * q.z() / (semi_axes_m.z() * semi_axes_m.z());
}

Eigen::Vector3d PseudoClosestPoint(const Ellipsoid& e, const Eigen::Vector3d& p) {
  const double k = e.K(p);
  if (!(k > 0.0)) return p;
  const double t = 1.0 - std::sqrt(1.0 / k);
  return p + t * (e.centre_m - p);
}

double PseudoDistance(const Ellipsoid& e, const Eigen::Vector3d& p) {
  const double k = e.K(p);
  if (!(k > 0.0)) return 0.0;
  return std::abs(1.0 - 1.0 / std::sqrt(k)) * (p - e.centre_m).norm();
}

double PseudoDistanceCost(const Ellipsoid& e, const std::vector<Eigen::Vector3d>& points) {
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double d = PseudoDistance(e, p);
    sum += d * d;
  }
  return sum;
}

bool EllipsoidFitOptions::IsValid(std::string* error) const {
  if (max_iterations < 1) return Fail(error, "max_iterations must be >= 1");
  if (!(centre_step_m > 0.0) || !(rotation_step_rad > 0.0) || !(axis_step_m > 0.0)) {
    return Fail(error, "centre_step_m, rotation_step_rad and axis_step_m must be > 0");
  }
  if (!(step_factor > 1.0)) return Fail(error, "step_factor must be > 1");
  if (!(min_step_fraction > 0.0 && min_step_fraction < 1.0)) return Fail(error, "min_step_fraction must be in (0, 1)");
  if (!(relative_tolerance >= 0.0)) return Fail(error, "relative_tolerance must be >= 0");
  if (!(min_axis_scale > 0.0 && min_axis_scale <= 1.0) || !(max_axis_scale >= 1.0)) {
    return Fail(error, "need 0 < min_axis_scale <= 1 <= max_axis_scale");
  }
  if (!(rotation_prior_m_per_rad >= 0.0)) return Fail(error, "rotation_prior_m_per_rad must be >= 0");
  return true;
}

std::vector<common::OptionField> EllipsoidFitOptions::Fields() {
  return {{"max_iterations", "", "sweeps over the 9 parameters", &max_iterations},
          {"centre_step_m", "m", "first centre step", &centre_step_m},
          {"rotation_step_rad", "rad", "first rotation step", &rotation_step_rad},
          {"axis_step_m", "m", "first semi-axis step", &axis_step_m},
          {"step_factor", "", "a step grows by this on success, shrinks by it on failure", &step_factor},
          {"min_step_fraction", "", "converged when every step is below its first times this", &min_step_fraction},
          {"relative_tolerance", "", "converged when a sweep gains less than this of the cost", &relative_tolerance},
          {"min_axis_scale", "", "semi-axes at least this of the start's", &min_axis_scale},
          {"max_axis_scale", "", "semi-axes at most this of the start's", &max_axis_scale},
          {"rotation_prior_m_per_rad", "m/rad", "turning from the start costs every point this many metres per radian (0: no prior)", &rotation_prior_m_per_rad}};
}

const char* EllipsoidFitTerminationName(EllipsoidFitTermination t) {
  switch (t) {
    case EllipsoidFitTermination::kConverged: return "converged";
    case EllipsoidFitTermination::kMaxIterations: return "max iterations";
    case EllipsoidFitTermination::kTooFewPoints: return "too few points";
  }
  return "?";
}

EllipsoidFitSummary FitEllipsoid(const std::vector<Eigen::Vector3d>& points, const Ellipsoid& start,
                                 const EllipsoidFitOptions& options) {
  EllipsoidFitSummary s;
  s.ellipsoid = start;
  if (points.size() < 9) return s;

  // Parameters 0-2 centre, 3-5 rotations about the ellipsoid's own axes, 6-8 semi-axes.
  Ellipsoid current = start;
  Eigen::Matrix3d axes = start.R.transpose();  // columns are the ellipsoid's axes
  const Eigen::Vector3d min_axes = start.semi_axes_m * options.min_axis_scale;
  const Eigen::Vector3d max_axes = start.semi_axes_m * options.max_axis_scale;
  std::array<double, 9> first{}, step{};
  for (int k = 0; k < 3; ++k) {
    first[k] = options.centre_step_m;
    first[3 + k] = options.rotation_step_rad;
    first[6 + k] = options.axis_step_m;
  }
  step = first;

  auto trial = [&](int k, double delta, Ellipsoid* out, Eigen::Matrix3d* out_axes) -> bool {
    *out = current;
    *out_axes = axes;
    if (k < 3) {
      out->centre_m(k) += delta;
    } else if (k < 6) {
      *out_axes = axes * Eigen::AngleAxisd(delta, Eigen::Vector3d::Unit(k - 3)).toRotationMatrix();
      out->R = out_axes->transpose();
    } else {
      const int a = k - 6;
      const double v = current.semi_axes_m(a) + delta;
      if (v < min_axes(a) || v > max_axes(a)) return false;
      out->semi_axes_m(a) = v;
    }
    return true;
  };

  // Eq. 3, plus the rotation prior: N (prior theta)^2 for the angle theta between the
  // candidate's axes and the start's.
  const Eigen::Matrix3d start_axes = axes;
  const double prior_per_rad2 =
      static_cast<double>(points.size()) * options.rotation_prior_m_per_rad * options.rotation_prior_m_per_rad;
  auto objective = [&](const Ellipsoid& e, const Eigen::Matrix3d& e_axes) {
    double c = PseudoDistanceCost(e, points);
    if (prior_per_rad2 > 0.0) {
      const double theta = Eigen::AngleAxisd(start_axes.transpose() * e_axes).angle();
      c += prior_per_rad2 * theta * theta;
    }
    return c;
  };
  double cost = objective(current, axes);
  s.initial_cost_m2 = PseudoDistanceCost(current, points);
  s.cost_evaluations = 1;
  s.termination = EllipsoidFitTermination::kMaxIterations;
  Ellipsoid candidate, best;
  Eigen::Matrix3d candidate_axes, best_axes;
  for (int it = 0; it < options.max_iterations; ++it) {
    const double sweep_start_cost = cost;
    for (int k = 0; k < 9; ++k) {
      double best_cost = cost;
      bool improved = false;
      for (const double sign : {1.0, -1.0}) {
        if (!trial(k, sign * step[k], &candidate, &candidate_axes)) continue;
        const double c = objective(candidate, candidate_axes);
        ++s.cost_evaluations;
        if (c < best_cost) {
          best_cost = c;
          best = candidate;
          best_axes = candidate_axes;
          improved = true;
        }
      }
      if (improved) {
        current = best;
        axes = best_axes;
        cost = best_cost;
        step[k] *= options.step_factor;
      } else {
        step[k] /= options.step_factor;
      }
    }
    ++s.iterations;
    bool small = true;
    for (int k = 0; k < 9; ++k) small = small && step[k] < first[k] * options.min_step_fraction;
    // A sweep with no improvement only shrank its steps: go on until they are small.
    const double gain = sweep_start_cost - cost;
    if (small || (gain > 0.0 && gain < options.relative_tolerance * sweep_start_cost)) {
      s.termination = EllipsoidFitTermination::kConverged;
      break;
    }
  }
  // Re-orthonormalise against drift from many small rotations.
  const Eigen::Quaterniond q(axes);
  current.R = q.normalized().toRotationMatrix().transpose();
  s.ellipsoid = current;
  s.final_cost_m2 = PseudoDistanceCost(current, points);
  s.rms_m = std::sqrt(s.final_cost_m2 / static_cast<double>(points.size()));
  return s;
}

}  // namespace posebench::torso_rgbd
