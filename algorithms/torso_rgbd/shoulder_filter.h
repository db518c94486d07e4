// Paper 000, section 2.2: "each shoulder is independently tracked over time by means of an
// Extended Kalman filter, thus providing a smooth trajectory of shoulder 3D locations".
//
// State: the joint's position and velocity in the camera's OpenCV frame (metres, metres per
// second), constant velocity with white acceleration noise. Measurement: what the sensor gives
// of the fitted sphere's centre, its pixel (u, v) and depth z, a non-linear function of the
// state through the pinhole projection; the filter linearises it at the prediction (the EKF),
// so that pixel noise and the Kinect's depth noise, which grows with z^2, each weigh as they
// should. The caller passes time in; nothing here reads a clock.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/camera.h"
#include "algorithms/common/option_fields.h"

namespace posebench::torso_rgbd {

struct ShoulderFilterOptions {
  /// White acceleration noise of the constant-velocity model: how fast a shoulder's velocity
  /// may change. Metres per second squared.
  double acceleration_sigma_mps2 = 4.0;
  /// Measurement noise: the sphere centre's pixel, and its depth as sigma_z = depth_sigma_m +
  /// depth_sigma_per_m2 * z^2 (the sphere fit averages the Kinect's noise over the shoulder's
  /// points, and adds its own). Pixels, metres, metres per square metre.
  double pixel_sigma_px = 3.0;
  double depth_sigma_m = 0.015;
  double depth_sigma_per_m2 = 0.004;
  /// A measurement whose squared Mahalanobis distance from the prediction exceeds this is an
  /// outlier and is not used (chi-square, 3 degrees of freedom: 16.3 is p = 0.001).
  double gate_chi2 = 16.3;
  /// The first measurement's velocity uncertainty. Metres per second.
  double initial_velocity_sigma_mps = 0.5;
  bool IsValid(std::string* error) const;
  /// Names, units and one-line docs of the fields, for setting them by name.
  std::vector<common::OptionField> Fields();
};

class ShoulderFilter {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  /// The measurement projects with the camera's focal lengths and principal point (the
  /// undistorted pinhole: the 3D points it measures were back-projected through the distortion).
  ShoulderFilter(const ShoulderFilterOptions& options, const common::PinholeCamera& camera)
      : options_(options), camera_(camera) {}

  bool initialised() const { return initialised_; }
  /// Starts the track at a measured position (camera frame, metres), at rest.
  void Start(double time_s, const Eigen::Vector3d& position_m);
  /// Moves the state to time_s (seconds, not before the last time).
  void Predict(double time_s);
  /// Predicts to time_s and corrects with the measured position (camera frame, metres), which
  /// the filter turns into its (u, v, z) measurement. Returns false (and only predicts) when
  /// the measurement fails the gate.
  bool Update(double time_s, const Eigen::Vector3d& measured_m);
  /// Squared Mahalanobis distance of a measured position from the current prediction.
  double Mahalanobis2(const Eigen::Vector3d& measured_m) const;

  Eigen::Vector3d position_m() const { return x_.head<3>(); }
  Eigen::Vector3d velocity_mps() const { return x_.tail<3>(); }
  const Matrix6d& covariance() const { return P_; }
  double time_s() const { return time_s_; }

  /// h(x) = (fx X/Z + cx, fy Y/Z + cy, Z) and its Jacobian at x (exposed for tests).
  Eigen::Vector3d Measure(const Eigen::Vector3d& position_m) const;
  Eigen::Matrix<double, 3, 6> MeasurementJacobian(const Eigen::Vector3d& position_m) const;

 private:
  Eigen::Matrix3d MeasurementNoise(double z_m) const;

  ShoulderFilterOptions options_;
  common::PinholeCamera camera_;
  bool initialised_ = false;
  double time_s_ = 0.0;
  Vector6d x_ = Vector6d::Zero();
  Matrix6d P_ = Matrix6d::Identity();
};

/// A user's shoulder width from the pairs that face the camera: the median of the first
/// seed_pairs widths, then a running mean that moves by `gain` of each new width towards it.
/// One wrong pair among the first (a user turning as they walk in) does not set the width that
/// later pairs are held to. Metres.
class ShoulderWidth {
 public:
  explicit ShoulderWidth(int seed_pairs = 5, double gain = 0.1) : seed_pairs_(seed_pairs), gain_(gain) {}
  void Add(double width_m);
  /// 0 until seed_pairs widths were added.
  double width_m() const { return width_m_; }

 private:
  int seed_pairs_;
  double gain_;
  std::vector<double> seed_m_;
  double width_m_ = 0.0;
};

}  // namespace posebench::torso_rgbd
