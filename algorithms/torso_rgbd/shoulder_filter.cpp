#include "algorithms/torso_rgbd/shoulder_filter.h"

#include <algorithm>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace posebench::torso_rgbd {

bool ShoulderFilterOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(acceleration_sigma_mps2 > 0.0)) return fail("acceleration_sigma_mps2 must be > 0");
  if (!(pixel_sigma_px > 0.0) || !(depth_sigma_m > 0.0) || !(depth_sigma_per_m2 >= 0.0)) {
    return fail("pixel_sigma_px and depth_sigma_m must be > 0, depth_sigma_per_m2 >= 0");
  }
  if (!(gate_chi2 > 0.0)) return fail("gate_chi2 must be > 0");
  if (!(initial_velocity_sigma_mps > 0.0)) return fail("initial_velocity_sigma_mps must be > 0");
  return true;
}

std::vector<common::OptionField> ShoulderFilterOptions::Fields() {
  return {{"acceleration_sigma_mps2", "m/s^2", "EKF's white acceleration noise", &acceleration_sigma_mps2},
          {"pixel_sigma_px", "px", "EKF's measured pixel noise", &pixel_sigma_px},
          {"depth_sigma_m", "m", "EKF's measured depth noise at 0 m", &depth_sigma_m},
          {"depth_sigma_per_m2", "m/m^2", "EKF's depth noise growth with z^2", &depth_sigma_per_m2},
          {"gate_chi2", "", "EKF's gate on the squared Mahalanobis distance", &gate_chi2},
          {"initial_velocity_sigma_mps", "m/s", "EKF's first velocity uncertainty", &initial_velocity_sigma_mps}};
}

Eigen::Vector3d ShoulderFilter::Measure(const Eigen::Vector3d& p) const {
  return {camera_.fx_px * p.x() / p.z() + camera_.cx_px, camera_.fy_px * p.y() / p.z() + camera_.cy_px, p.z()};
}

Eigen::Matrix<double, 3, 6> ShoulderFilter::MeasurementJacobian(const Eigen::Vector3d& p) const {
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  const double iz = 1.0 / p.z();
  H(0, 0) = camera_.fx_px * iz;
  H(0, 2) = -camera_.fx_px * p.x() * iz * iz;
  H(1, 1) = camera_.fy_px * iz;
  H(1, 2) = -camera_.fy_px * p.y() * iz * iz;
  H(2, 2) = 1.0;
  return H;
}

Eigen::Matrix3d ShoulderFilter::MeasurementNoise(double z) const {
  const double sz = options_.depth_sigma_m + options_.depth_sigma_per_m2 * z * z;
  const double sp = options_.pixel_sigma_px;
  return Eigen::Vector3d(sp * sp, sp * sp, sz * sz).asDiagonal();
}

void ShoulderFilter::Start(double time_s, const Eigen::Vector3d& position_m) {
  initialised_ = true;
  time_s_ = time_s;
  x_.head<3>() = position_m;
  x_.tail<3>().setZero();
  // The position's uncertainty is the measurement's, mapped back through the projection.
  const double z = std::max(position_m.z(), 0.1);
  const double sz = options_.depth_sigma_m + options_.depth_sigma_per_m2 * z * z;
  const double sxy = options_.pixel_sigma_px * z / camera_.fx_px + sz * 0.5;
  P_.setZero();
  P_.diagonal() << sxy * sxy, sxy * sxy, sz * sz, Eigen::Vector3d::Constant(options_.initial_velocity_sigma_mps *
                                                                            options_.initial_velocity_sigma_mps);
}

void ShoulderFilter::Predict(double time_s) {
  const double dt = std::max(0.0, time_s - time_s_);
  time_s_ = std::max(time_s_, time_s);
  if (dt == 0.0) return;
  Matrix6d F = Matrix6d::Identity();
  F.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * dt;
  const double q = options_.acceleration_sigma_mps2 * options_.acceleration_sigma_mps2;
  Matrix6d Q = Matrix6d::Zero();
  Q.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * (q * dt * dt * dt * dt / 4.0);
  Q.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * (q * dt * dt * dt / 2.0);
  Q.bottomLeftCorner<3, 3>() = Q.topRightCorner<3, 3>();
  Q.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * (q * dt * dt);
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
}

double ShoulderFilter::Mahalanobis2(const Eigen::Vector3d& measured_m) const {
  const Eigen::Vector3d p = x_.head<3>();
  if (!(p.z() > 0.0) || !(measured_m.z() > 0.0)) return std::numeric_limits<double>::infinity();
  const Eigen::Matrix<double, 3, 6> H = MeasurementJacobian(p);
  const Eigen::Matrix3d S = H * P_ * H.transpose() + MeasurementNoise(measured_m.z());
  const Eigen::Vector3d innovation = Measure(measured_m) - Measure(p);
  return innovation.dot(S.ldlt().solve(innovation));
}

bool ShoulderFilter::Update(double time_s, const Eigen::Vector3d& measured_m) {
  Predict(time_s);
  if (!(Mahalanobis2(measured_m) <= options_.gate_chi2)) return false;
  const Eigen::Vector3d p = x_.head<3>();
  const Eigen::Matrix<double, 3, 6> H = MeasurementJacobian(p);
  const Eigen::Matrix3d S = H * P_ * H.transpose() + MeasurementNoise(measured_m.z());
  const Eigen::Matrix<double, 6, 3> K = P_ * H.transpose() * S.inverse();
  x_ += K * (Measure(measured_m) - Measure(p));
  P_ = (Matrix6d::Identity() - K * H) * P_;
  P_ = 0.5 * (P_ + P_.transpose());
  return true;
}

void ShoulderWidth::Add(double width_m) {
  if (width_m_ > 0.0) {
    width_m_ += gain_ * (width_m - width_m_);
    return;
  }
  seed_m_.push_back(width_m);
  if (static_cast<int>(seed_m_.size()) < seed_pairs_) return;
  std::nth_element(seed_m_.begin(), seed_m_.begin() + static_cast<std::ptrdiff_t>(seed_m_.size() / 2), seed_m_.end());
  width_m_ = seed_m_[seed_m_.size() / 2];
  seed_m_.clear();
}

}  // namespace posebench::torso_rgbd
