// Paper 000's shoulder EKF (section 2.2): the measurement model against OpenCV's pinhole and its
// Jacobian against central differences, the noise model in closed form, tracking a known
// constant-velocity shoulder through seeded noise, the gate, and the prediction's covariance.
#include "algorithms/torso_rgbd/shoulder_filter.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "algorithms/common/camera.h"
#include "algorithms/common/random.h"

namespace posebench::torso_rgbd {
namespace {

// Deliberately unequal focal lengths and an off-centre principal point, so that a swapped fx
// and fy or cx and cy shows.
common::PinholeCamera TestIntrinsics() {
  common::PinholeCamera c;
  c.fx_px = 585.0;
  c.fy_px = 570.0;
  c.cx_px = 321.3;
  c.cy_px = 236.8;
  return c;
}

common::PinholeCamera TestCamera() { return TestIntrinsics(); }

const std::vector<Eigen::Vector3d> kPoints = {
    {0.2, -0.3, 2.2}, {-0.5, 0.4, 1.1}, {0.0, 0.0, 3.5}, {1.2, -0.8, 4.0}, {-0.05, 0.6, 0.8}};

TEST(ShoulderFilterTest, MeasureIsThePinholeProjectionAndDepth) {
  const ShoulderFilter filter(ShoulderFilterOptions{}, TestIntrinsics());
  const common::PinholeCamera camera = TestCamera();
  for (const Eigen::Vector3d& p : kPoints) {
    const Eigen::Vector3d h = filter.Measure(p);
    const Eigen::Vector2d px = *camera.Project(p);
    EXPECT_NEAR(h.x(), px.x(), 1e-9);
    EXPECT_NEAR(h.y(), px.y(), 1e-9);
    EXPECT_EQ(h.z(), p.z());
  }
}

TEST(ShoulderFilterTest, MeasurementJacobianIsTheCentralDifferenceOfMeasure) {
  const ShoulderFilter filter(ShoulderFilterOptions{}, TestIntrinsics());
  const double step = 1e-6;  // metres
  for (const Eigen::Vector3d& p : kPoints) {
    const Eigen::Matrix<double, 3, 6> H = filter.MeasurementJacobian(p);
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(j) * step;
      const Eigen::Vector3d numeric = (filter.Measure(p + e) - filter.Measure(p - e)) / (2.0 * step);
      for (int i = 0; i < 3; ++i) {
        // The central difference's error is step^2 / 6 times the third derivative (for u:
        // 6 fx X / Z^4 at most, 1e-9 here) plus rounding, about 1e-16 * 500 px / 1e-6 m ~ 1e-7.
        EXPECT_NEAR(H(i, j), numeric(i), 1e-6 * std::max(1.0, std::abs(numeric(i))))
            << "d h" << i << " / d x" << j << " at " << p.transpose();
      }
    }
    // The measurement sees no velocity.
    EXPECT_TRUE(H.rightCols<3>().isZero(0.0)) << H;
  }
}

TEST(ShoulderFilterTest, TheGatesDistanceRightAfterStartIsTheNoiseModelInClosedForm) {
  // Right after Start the covariance is diagonal; on the optical axis the projection's Jacobian
  // is diagonal too, so the squared Mahalanobis distance of an offset splits per axis:
  //   depth:    dz^2 / (sz(Z)^2 + sz(Z + dz)^2),   sz(z) = depth_sigma_m + depth_sigma_per_m2 z^2
  //   sideways: du^2 / ((fx / Z)^2 sxy^2 + sp^2),  du = fx dx / Z,  sxy = sp Z / fx + sz(Z) / 2.
  const ShoulderFilterOptions o;
  const common::PinholeCamera k = TestIntrinsics();
  const auto sz = [&](double z) { return o.depth_sigma_m + o.depth_sigma_per_m2 * z * z; };
  for (const double Z : {1.0, 2.5, 4.5}) {
    ShoulderFilter filter(o, k);
    EXPECT_FALSE(filter.initialised());
    // The optical axis in this camera's frame is x = y = 0.
    const Eigen::Vector3d p(0.0, 0.0, Z);
    filter.Start(1.0, p);
    ASSERT_TRUE(filter.initialised());
    EXPECT_EQ(filter.position_m(), p);
    EXPECT_TRUE(filter.velocity_mps().isZero(0.0));
    EXPECT_EQ(filter.time_s(), 1.0);
    EXPECT_NEAR(filter.Mahalanobis2(p), 0.0, 1e-12);
    const double dz = 0.15;
    EXPECT_NEAR(filter.Mahalanobis2(p + Eigen::Vector3d(0, 0, dz)), dz * dz / (sz(Z) * sz(Z) + sz(Z + dz) * sz(Z + dz)),
                1e-9);
    const double dx = 0.03, du = k.fx_px * dx / Z, sxy = o.pixel_sigma_px * Z / k.fx_px + 0.5 * sz(Z);
    const double s_uu = (k.fx_px / Z) * (k.fx_px / Z) * sxy * sxy + o.pixel_sigma_px * o.pixel_sigma_px;
    EXPECT_NEAR(filter.Mahalanobis2(p + Eigen::Vector3d(dx, 0, 0)), du * du / s_uu, 1e-9);
  }
  // What that means: the same 15 cm jump in depth is an outlier at 1 m and not at 4.5 m, where
  // the Kinect's depth is that much noisier.
  ShoulderFilter near(o, k), far(o, k);
  near.Start(0.0, {0.0, 0.0, 1.0});
  far.Start(0.0, {0.0, 0.0, 4.5});
  EXPECT_GT(near.Mahalanobis2({0.0, 0.0, 1.15}), o.gate_chi2);
  EXPECT_LT(far.Mahalanobis2({0.0, 0.0, 4.65}), o.gate_chi2);
  // Nothing at or behind the camera is measurable.
  EXPECT_TRUE(std::isinf(near.Mahalanobis2({0.0, 0.0, 0.0})));
}

// A shoulder moving at constant velocity, measured at 30 Hz as the sensor would: its pixel and
// depth with Gaussian noise, back-projected to a 3D point.
struct Track {
  Eigen::Vector3d p0{0.2, -0.3, 2.2};
  Eigen::Vector3d v{0.3, 0.1, -0.2};  // m/s
  Eigen::Vector3d At(double t) const { return p0 + v * t; }
};

Eigen::Vector3d Measured(const Eigen::Vector3d& p, double pixel_sigma, double depth_sigma, common::Random* random) {
  const common::PinholeCamera k = TestIntrinsics();
  const double u = k.fx_px * p.x() / p.z() + k.cx_px + random->Normal() * pixel_sigma;
  const double v = k.fy_px * p.y() / p.z() + k.cy_px + random->Normal() * pixel_sigma;
  const double z = p.z() + random->Normal() * depth_sigma;
  return {(u - k.cx_px) / k.fx_px * z, (v - k.cy_px) / k.fy_px * z, z};
}

TEST(ShoulderFilterTest, FollowsAConstantVelocityShoulderThroughTheNoise) {
  const Track track;
  common::Random random(11);
  // Noise below what the filter assumes (3 px, 1.5 cm + 0.4 cm / m^2 z^2 = 3.4 cm at 2.2 m):
  // every measurement is an inlier.
  const double pixel_sigma = 2.0, depth_sigma = 0.02;
  ShoulderFilter filter(ShoulderFilterOptions{}, TestIntrinsics());
  filter.Start(0.0, Measured(track.At(0.0), pixel_sigma, depth_sigma, &random));
  const double dt = 1.0 / 30.0;
  double filter_sq = 0.0, raw_sq = 0.0;
  Eigen::Vector3d velocity_sum = Eigen::Vector3d::Zero();
  int late = 0, rejected = 0;
  for (int frame = 1; frame <= 120; ++frame) {
    const double t = frame * dt;
    const Eigen::Vector3d m = Measured(track.At(t), pixel_sigma, depth_sigma, &random);
    if (!filter.Update(t, m)) ++rejected;
    EXPECT_DOUBLE_EQ(filter.time_s(), t);
    if (frame > 60) {  // the last two of four seconds
      filter_sq += (filter.position_m() - track.At(t)).squaredNorm();
      raw_sq += (m - track.At(t)).squaredNorm();
      velocity_sum += filter.velocity_mps();
      ++late;
    }
  }
  EXPECT_EQ(rejected, 0);
  const double filter_rms = std::sqrt(filter_sq / late), raw_rms = std::sqrt(raw_sq / late);
  const Eigen::Vector3d mean_velocity = velocity_sum / late;
  // The raw measurements are 2.4 cm off (the depth noise, and 2 px at 2 m sideways); the
  // filter, averaging over its constant-velocity model, is well below that, and below the
  // depth noise itself (measured: 1.4 cm). Its 4 m/s^2 acceleration noise lets it follow a
  // shoulder that changes direction, so it averages over a few frames only: not far below.
  EXPECT_LT(filter_rms, 0.75 * raw_rms) << filter_rms << " vs " << raw_rms;
  EXPECT_LT(filter_rms, depth_sigma) << filter_rms;
  // Its velocity is the track's: on average over two seconds (measured: 2 mm/s off), and in
  // the last frame, which is one noisy estimate (measured: 9 cm/s off).
  EXPECT_LT((mean_velocity - track.v).norm(), 0.03) << mean_velocity.transpose();
  EXPECT_LT((filter.velocity_mps() - track.v).norm(), 0.2) << filter.velocity_mps().transpose();
}

ShoulderFilter Converged(const Track& track, double* t_out) {
  common::Random random(5);
  ShoulderFilter filter(ShoulderFilterOptions{}, TestIntrinsics());
  filter.Start(0.0, track.At(0.0));
  double t = 0.0;
  for (int frame = 1; frame <= 60; ++frame) {
    t = frame / 30.0;
    filter.Update(t, Measured(track.At(t), 2.0, 0.02, &random));
  }
  *t_out = t;
  return filter;
}

TEST(ShoulderFilterTest, AFarOutlierFailsTheGateAndOnlyPredicts) {
  const Track track;
  double t = 0.0;
  ShoulderFilter filter = Converged(track, &t);
  ShoulderFilter predicted = filter;
  const double next = t + 1.0 / 30.0;
  predicted.Predict(next);
  // A hand 40 cm beside the shoulder, and one 50 cm in front of it.
  for (const Eigen::Vector3d& jump : {Eigen::Vector3d(0.4, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, -0.5)}) {
    ShoulderFilter f = filter;
    const Eigen::Vector3d outlier = track.At(next) + jump;
    EXPECT_GT(predicted.Mahalanobis2(outlier), ShoulderFilterOptions{}.gate_chi2);
    EXPECT_FALSE(f.Update(next, outlier));
    // Exactly the prediction: same state, same covariance, same time.
    EXPECT_EQ(f.position_m(), predicted.position_m());
    EXPECT_EQ(f.velocity_mps(), predicted.velocity_mps());
    EXPECT_TRUE(f.covariance() == predicted.covariance());
    EXPECT_EQ(f.time_s(), next);
  }
  // The true position passes and moves the state.
  ShoulderFilter f = filter;
  EXPECT_LT(predicted.Mahalanobis2(track.At(next)), ShoulderFilterOptions{}.gate_chi2);
  EXPECT_TRUE(f.Update(next, track.At(next)));
  EXPECT_NE(f.position_m(), predicted.position_m());
  // A tighter gate turns the same inlier-sized miss into an outlier.
  ShoulderFilterOptions tight;
  tight.gate_chi2 = 1e-6;
  ShoulderFilter g(tight, TestIntrinsics());
  g.Start(0.0, track.At(0.0));
  EXPECT_FALSE(g.Update(1.0 / 30.0, track.At(0.0) + Eigen::Vector3d(0.01, 0.0, 0.0)));
}

TEST(ShoulderFilterTest, PredictGrowsTheCovarianceAsTheConstantVelocityModelSays) {
  const ShoulderFilterOptions o;
  ShoulderFilter filter(o, TestIntrinsics());
  filter.Start(2.0, {0.1, -0.2, 2.0});
  const ShoulderFilter::Matrix6d P0 = filter.covariance();
  const double dt = 0.1;
  filter.Predict(2.0 + dt);
  const ShoulderFilter::Matrix6d P1 = filter.covariance();
  // The position's and the velocity's uncertainties grow in every direction (their blocks'
  // differences are positive definite), and so does the whole state's uncertainty volume:
  // det F = 1, so det(F P F^T + Q) > det P. (P1 - P0 itself is indefinite: the shear F moves
  // the velocity's uncertainty into the position's.)
  for (const int block : {0, 3}) {
    const Eigen::Matrix3d grown = P1.block<3, 3>(block, block) - P0.block<3, 3>(block, block);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(grown);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << block;
  }
  EXPECT_GT(P1.determinant(), P0.determinant());
  EXPECT_GT(P1.trace(), P0.trace());
  // And the prediction of a prediction keeps growing it.
  ShoulderFilter later = filter;
  later.Predict(2.0 + 2.0 * dt);
  const double later_position_trace = later.covariance().topLeftCorner<3, 3>().trace();
  const double position_trace = P1.topLeftCorner<3, 3>().trace();
  EXPECT_GT(later_position_trace, position_trace);
  // In closed form, per axis (Start's covariance is diagonal): x = x + v dt with white
  // acceleration a: var(x) + dt^2 var(v) + a^2 dt^4 / 4, var(v) + a^2 dt^2, cov = dt var(v)
  // + a^2 dt^3 / 2.
  const double q = o.acceleration_sigma_mps2 * o.acceleration_sigma_mps2;
  for (int i = 0; i < 3; ++i) {
    const double pp = P0(i, i), vv = P0(i + 3, i + 3);
    EXPECT_NEAR(P1(i, i), pp + dt * dt * vv + q * std::pow(dt, 4) / 4.0, 1e-15);
    EXPECT_NEAR(P1(i + 3, i + 3), vv + q * dt * dt, 1e-15);
    EXPECT_NEAR(P1(i, i + 3), dt * vv + q * std::pow(dt, 3) / 2.0, 1e-15);
    EXPECT_NEAR(P1(i + 3, i), P1(i, i + 3), 1e-15);
  }
  // At rest after Start, the position stays.
  EXPECT_EQ(filter.position_m(), Eigen::Vector3d(0.1, -0.2, 2.0));
  EXPECT_DOUBLE_EQ(filter.time_s(), 2.0 + dt);
  // Time does not run backwards: an earlier time is no prediction.
  filter.Predict(1.0);
  EXPECT_TRUE(filter.covariance() == P1);
  EXPECT_DOUBLE_EQ(filter.time_s(), 2.0 + dt);

  // A moving track's prediction moves it by its velocity.
  const Track track;
  double t = 0.0;
  ShoulderFilter moving = Converged(track, &t);
  const Eigen::Vector3d x = moving.position_m(), v = moving.velocity_mps();
  moving.Predict(t + 0.5);
  EXPECT_LT((moving.position_m() - (x + 0.5 * v)).norm(), 1e-12);
  EXPECT_EQ(moving.velocity_mps(), v);
}

// The width every later pair is held to: nothing until the seed pairs are in, then their
// median, so that one wrong pair among them (0.28 m, a user turning as they walk in, against
// 0.45 m) does not set it; then a running mean.
TEST(ShoulderWidthTest, TheMedianOfTheFirstPairsThenARunningMean) {
  ShoulderWidth width(5, 0.1);
  EXPECT_EQ(width.width_m(), 0.0);
  for (const double w : {0.28, 0.45, 0.46, 0.44}) {
    width.Add(w);
    EXPECT_EQ(width.width_m(), 0.0) << "not before 5 pairs";
  }
  width.Add(0.45);
  EXPECT_DOUBLE_EQ(width.width_m(), 0.45);
  width.Add(0.55);
  EXPECT_DOUBLE_EQ(width.width_m(), 0.45 + 0.1 * (0.55 - 0.45));
  // One seed pair: the first width is the width, as before the seed.
  ShoulderWidth one(1, 0.1);
  one.Add(0.28);
  EXPECT_DOUBLE_EQ(one.width_m(), 0.28);
}

TEST(ShoulderFilterOptionsTest, DefaultsAreValidAndBadValuesAreNamed) {
  std::string error;
  EXPECT_TRUE(ShoulderFilterOptions{}.IsValid(&error)) << error;
  ShoulderFilterOptions o;
  o.gate_chi2 = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("gate_chi2"), std::string::npos) << error;
  o = {};
  o.acceleration_sigma_mps2 = -1.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("acceleration_sigma_mps2"), std::string::npos) << error;
}

}  // namespace
}  // namespace posebench::torso_rgbd
